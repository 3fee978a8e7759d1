#include "timeline/timeline_viewport.h"

#include <algorithm>

namespace kp::ui {

TimelineViewport::TimelineViewport(QObject* parent) : QObject(parent) {}

void TimelineViewport::setDuration(double seconds) {
  duration_ = std::max(0.0, seconds);
  setRange(start_, end_);
}

void TimelineViewport::setRange(double start, double end) {
  if (end < start) std::swap(start, end);
  double span = std::max(end - start, kMinimumSpan);
  if (duration_ > 0) {
    span = std::min(span, std::max(duration_, kMinimumSpan));
    start = std::clamp(start, 0.0, std::max(0.0, duration_ - span));
  } else {
    start = std::max(0.0, start);
  }
  end = start + span;
  if (start == start_ && end == end_) return;
  start_ = start;
  end_ = end;
  emit rangeChanged(start_, end_);
}

void TimelineViewport::zoom(double factor, double anchor) {
  if (factor <= 0) return;
  const double new_span = span() / factor;
  const double fraction = span() > 0 ? (anchor - start_) / span() : 0.5;
  const double start = anchor - fraction * new_span;
  setRange(start, start + new_span);
}

void TimelineViewport::zoomIn() {
  zoom(1.5, start_ + span() / 2);
}
void TimelineViewport::zoomOut() {
  zoom(1 / 1.5, start_ + span() / 2);
}

void TimelineViewport::pan(double seconds) {
  setRange(start_ + seconds, end_ + seconds);
}

void TimelineViewport::panByFraction(double fraction) {
  pan(fraction * span());
}

void TimelineViewport::zoomToFit() {
  if (duration_ > 0) setRange(0.0, duration_);
}

void TimelineViewport::follow(double seconds) {
  if (seconds >= start_ && seconds <= end_) return;
  const double s = span();
  // A page turn leaves a little of the previous page in view, as audio editors do.
  const double start = seconds > end_ ? seconds - 0.05 * s : seconds - 0.95 * s;
  setRange(start, start + s);
}

}  // namespace kp::ui
