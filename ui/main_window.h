#pragma once
#include <QMainWindow>

namespace kp::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace kp::ui
