#pragma once
// The current time in the toolbar (minutes, seconds and milliseconds on the motion clock), which
// also takes a typed time: "83.5", "1:23.5" or "1:23.500", then Return, moves the cursor there.
// Escape (or leaving the field) shows the cursor's time again.
#include <optional>

#include <QLineEdit>

namespace kp::ui {

class TimeCursor;

class TimeReadout : public QLineEdit {
  Q_OBJECT
public:
  explicit TimeReadout(TimeCursor* cursor, QWidget* parent = nullptr);

  static QString format(double seconds);                    // "1:23.500"
  static std::optional<double> parse(const QString& text);  // nullopt when not a time

protected:
  void focusOutEvent(QFocusEvent* event) override;
  void changeEvent(QEvent* event) override;

private:
  void showTime(double seconds);
  void commit();
  void retranslate();
  TimeCursor* cursor_;
};

}  // namespace kp::ui
