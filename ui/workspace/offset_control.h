#pragma once
// The offset between the two clocks (audio time = motion time + offset), in milliseconds: typed
// into a spin box, or nudged by ±10 ms with the buttons (and the [ and ] keys) while listening.
#include <QWidget>

class QDoubleSpinBox;
class QToolButton;
class QLabel;

namespace kp::ui {

class OffsetControl : public QWidget {
  Q_OBJECT
public:
  explicit OffsetControl(QWidget* parent = nullptr);
  double offset() const;  // seconds

public slots:
  void setOffset(double seconds);  // does not emit offsetEdited
  void nudge(double delta_s);      // emits offsetEdited

signals:
  void offsetEdited(double seconds);  // by the user

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  QLabel* label_;
  QDoubleSpinBox* spin_;
  QToolButton* earlier_;
  QToolButton* later_;
};

}  // namespace kp::ui
