#pragma once
// The one time cursor every view shares (docs/architecture.md, UI conventions). Seconds on the
// motion clock. Views get it passed in; nothing reaches it globally.
#include <QObject>

namespace kp::ui {

class TimeCursor : public QObject {
  Q_OBJECT
public:
  explicit TimeCursor(QObject* parent = nullptr) : QObject(parent) {}

  double time() const { return time_; }
  double duration() const { return duration_; }

public slots:
  // Clamped to [0, duration] once a duration is known.
  void setTime(double seconds) {
    if (duration_ > 0) seconds = qBound(0.0, seconds, duration_);
    if (seconds == time_) return;
    time_ = seconds;
    emit timeChanged(time_);
  }
  void setDuration(double seconds) {
    duration_ = seconds;
    emit durationChanged(duration_);
  }

signals:
  void timeChanged(double seconds);
  void durationChanged(double seconds);

private:
  double time_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace kp::ui
