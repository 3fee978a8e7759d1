#include "main_window.h"

#include <QLabel>

namespace kp::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Keypose Studio"));
  auto* label = new QLabel(tr("Open music and motion to find the key poses."), this);
  label->setAlignment(Qt::AlignCenter);
  setCentralWidget(label);
  resize(1400, 900);
}

}  // namespace kp::ui
