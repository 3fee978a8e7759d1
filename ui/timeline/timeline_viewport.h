#pragma once
// The time range every lane of the timeline shows (seconds, motion clock): one model, so the
// lanes zoom and pan together. A view setting, not an annotation edit: it has no undo history.
#include <QObject>

namespace kp::ui {

class TimelineViewport : public QObject {
  Q_OBJECT
public:
  explicit TimelineViewport(QObject* parent = nullptr);

  double start() const { return start_; }
  double end() const { return end_; }
  double span() const { return end_ - start_; }
  double duration() const { return duration_; }
  static constexpr double kMinimumSpan = 0.25;  // seconds: a few frames at most rates

public slots:
  void setDuration(double seconds);  // keeps the range inside [0, duration]
  void setRange(double start, double end);
  // factor > 1 zooms in, keeping `anchor` (seconds) at the same place on screen.
  void zoom(double factor, double anchor);
  void zoomIn();  // around the middle
  void zoomOut();
  void pan(double seconds);
  void panByFraction(double fraction);  // of the visible span
  void zoomToFit();
  // Scrolls (a page at a time) so that `seconds` is visible; used while playing.
  void follow(double seconds);

signals:
  void rangeChanged(double start, double end);

private:
  double start_ = 0.0;
  double end_ = 10.0;
  double duration_ = 0.0;
};

}  // namespace kp::ui
