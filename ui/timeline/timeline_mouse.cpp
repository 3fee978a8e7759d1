#include "timeline/timeline_mouse.h"

#include <cmath>

#include <QMouseEvent>
#include <QWheelEvent>
#include <qcustomplot.h>

#include "time_cursor.h"
#include "timeline/keypose_lane.h"
#include "timeline/keypose_review_binding.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"

namespace kp::ui {

TimelineMouse::TimelineMouse(TimelineWidget* timeline) : QObject(timeline), timeline_(timeline) {
  QCustomPlot* plot = timeline_->plot();
  connect(plot, &QCustomPlot::mousePress, this, &TimelineMouse::press);
  connect(plot, &QCustomPlot::mouseMove, this, &TimelineMouse::move);
  connect(plot, &QCustomPlot::mouseRelease, this, &TimelineMouse::release);
  connect(plot, &QCustomPlot::mouseWheel, this, &TimelineMouse::wheel);
}

double TimelineMouse::secondsPerPixel() const {
  const int width = std::max(1, timeline_->keyPoseLane()->rect()->width());
  return timeline_->viewport()->span() / width;
}

void TimelineMouse::press(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  last_ = pos;
  const double t = timeline_->timeAt(pos.x());
  if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
    mode_ = Mode::Pan;
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  const bool in_key_lane = timeline_->laneRectAt(pos) == timeline_->keyPoseLane()->rect();
  if (in_key_lane && binding_) {
    const int id = binding_->keyPoseNear(t, kGrabPixels * secondsPerPixel());
    if (id && binding_->beginDrag(id)) {
      mode_ = Mode::DragKeyPose;
      return;
    }
  }
  if (event->modifiers() & Qt::ShiftModifier) {
    mode_ = Mode::Select;
    select_from_ = t;
    timeline_->setSelection(std::pair{t, t});
    return;
  }
  mode_ = Mode::Seek;
  timeline_->cursor()->setTime(t);
}

void TimelineMouse::move(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  const double t = timeline_->timeAt(pos.x());
  switch (mode_) {
    case Mode::Seek:
      timeline_->cursor()->setTime(t);
      break;
    case Mode::DragKeyPose: {
      const bool free_move = event->modifiers() & Qt::ShiftModifier;
      const double placed = binding_->dragTo(t, kGrabPixels * secondsPerPixel(), free_move);
      timeline_->cursor()->setTime(placed);  // the skeleton shows the pose being placed
      timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
      break;
    }
    case Mode::Select:
      timeline_->setSelection(std::pair{select_from_, t});
      break;
    case Mode::Pan:
      timeline_->viewport()->pan(-(pos.x() - last_.x()) * secondsPerPixel());
      break;
    case Mode::None:
      break;
  }
  last_ = pos;
}

void TimelineMouse::release(QMouseEvent* event) {
  if (mode_ == Mode::DragKeyPose) {
    binding_->endDrag();
    timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
  } else if (mode_ == Mode::Select) {
    const double t = timeline_->timeAt(event->position().toPoint().x());
    // A click without movement clears the selection.
    if (std::abs(t - select_from_) < 2 * secondsPerPixel()) timeline_->setSelection(std::nullopt);
  }
  mode_ = Mode::None;
}

void TimelineMouse::wheel(QWheelEvent* event) {
  const QPoint delta = event->angleDelta();
  TimelineViewport* view = timeline_->viewport();
  const bool pan = (event->modifiers() & Qt::ShiftModifier) || std::abs(delta.x()) > std::abs(delta.y());
  if (pan) {
    const int d = std::abs(delta.x()) > std::abs(delta.y()) ? delta.x() : delta.y();
    view->panByFraction(-d / 120.0 * 0.1);
  } else {
    const double anchor = timeline_->timeAt(int(event->position().x()));
    view->zoom(std::pow(1.25, delta.y() / 120.0), anchor);
  }
  event->accept();
}

}  // namespace kp::ui
