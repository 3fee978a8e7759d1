#include "timeline/timeline_mouse.h"

#include <cmath>

#include <qcustomplot.h>
#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QToolTip>
#include <QWheelEvent>

#include "time_cursor.h"
#include "timeline/beat_edit_binding.h"
#include "timeline/key_pose_lane.h"
#include "timeline/key_pose_review_binding.h"
#include "timeline/lane_text_fit.h"
#include "timeline/threshold_drag.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"

namespace kp::ui {

TimelineMouse::TimelineMouse(TimelineWidget* timeline) : QObject(timeline), timeline_(timeline) {
  QCustomPlot* plot = timeline_->plot();
  plot->setMouseTracking(true);  // hover shapes
  connect(plot, &QCustomPlot::mousePress, this, &TimelineMouse::press);
  connect(plot, &QCustomPlot::mouseMove, this, &TimelineMouse::move);
  connect(plot, &QCustomPlot::mouseRelease, this, &TimelineMouse::release);
  connect(plot, &QCustomPlot::mouseWheel, this, &TimelineMouse::wheel);
}

double TimelineMouse::secondsPerPixel() const {
  const int width = std::max(1, timeline_->keyPoseLane()->rect()->width());
  return timeline_->viewport()->span() / width;
}

bool TimelineMouse::inBeatLane(const QPoint& pos) const {
  QCPAxisRect* rect = timeline_->laneRectAt(pos);
  if (!rect) return false;
  for (QCPAxisRect* beat_rect : timeline_->beatLaneRects())
    if (rect == beat_rect) return true;
  return false;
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
      startDrag(Mode::DragKeyPose);
      return;
    }
  }
  if (beat_binding_ && inBeatLane(pos)) {
    const int id = beat_binding_->beatNear(t, kLineGrabPixels * secondsPerPixel());
    if (id && beat_binding_->beginDrag(id)) {
      startDrag(Mode::DragBeat);
      timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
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
  // On a threshold line, a click still seeks; only a vertical drag moves the line (see move()).
  pending_line_ = timeline_->thresholdDrag()->lineAt(pos, kLineGrabPixels);
  if (pending_line_) {
    mode_ = Mode::PendingThreshold;
    press_ = pos;
  }
}

void TimelineMouse::move(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  const double t = timeline_->timeAt(pos.x());
  const bool free_move = event->modifiers() & Qt::ShiftModifier;
  switch (mode_) {
    case Mode::Seek:
      timeline_->cursor()->setTime(t);
      break;
    case Mode::DragKeyPose: {
      const double placed = binding_->dragTo(t, kGrabPixels * secondsPerPixel(), free_move);
      timeline_->cursor()->setTime(placed);  // the skeleton shows the pose being placed
      timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
      break;
    }
    case Mode::DragBeat: {
      const double tolerance = kLineGrabPixels * secondsPerPixel();
      // The cursor stays out of the way until the drop: it would hide the line and its guide.
      beat_binding_->dragTo(t, tolerance, free_move);
      timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
      break;
    }
    case Mode::PendingThreshold: {
      const QPoint d = pos - press_;
      ThresholdDrag* drag = timeline_->thresholdDrag();
      if (std::abs(d.y()) >= kDragStartPixels && std::abs(d.y()) >= std::abs(d.x()) &&
          drag->begin(drag->pulledApart(pending_line_, d.y()))) {
        startDrag(Mode::DragThreshold);
        timeline_->thresholdDrag()->dragTo(pos);
        timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
      } else if (std::abs(d.x()) >= kDragStartPixels) {
        mode_ = Mode::Seek;  // a horizontal drag from a line scrubs, as anywhere else
        timeline_->cursor()->setTime(t);
      }
      break;
    }
    case Mode::DragThreshold:
      timeline_->thresholdDrag()->dragTo(pos);
      timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
      break;
    case Mode::Select:
      timeline_->setSelection(std::pair{select_from_, t});
      break;
    case Mode::Pan:
      timeline_->viewport()->pan(-(pos.x() - last_.x()) * secondsPerPixel());
      break;
    case Mode::None:
      if (event->buttons() == Qt::NoButton) {
        showShape(shapeAt(pos));
        showLabelTip(event);
      }
      break;
  }
  last_ = pos;
}

void TimelineMouse::release(QMouseEvent* event) {
  switch (mode_) {
    case Mode::DragKeyPose:
      binding_->endDrag();
      break;
    case Mode::DragBeat: {
      // The cursor goes to the beat: the skeleton shows the pose there, and Shift+B deletes it.
      const double placed = beat_binding_->endDrag();
      if (std::isfinite(placed)) timeline_->cursor()->setTime(placed);
      break;
    }
    case Mode::DragThreshold:
      timeline_->thresholdDrag()->end();
      break;
    case Mode::Select: {
      const double t = timeline_->timeAt(event->position().toPoint().x());
      // A click without movement clears the selection.
      if (std::abs(t - select_from_) < 2 * secondsPerPixel()) timeline_->setSelection(std::nullopt);
      break;
    }
    default:
      break;
  }
  finishDrag();
  showShape(shapeAt(event->position().toPoint()));
}

bool TimelineMouse::cancelDrag() {
  switch (mode_) {
    case Mode::DragKeyPose:
      binding_->cancelDrag();
      break;
    case Mode::DragBeat:
      beat_binding_->cancelDrag();
      break;
    case Mode::DragThreshold:
      timeline_->thresholdDrag()->cancel();
      break;
    default:
      return false;
  }
  finishDrag();
  return true;
}

void TimelineMouse::startDrag(Mode mode) {
  mode_ = mode;
  // Esc must reach the drag before the window's Esc shortcut (Analysis > Cancel) takes it.
  qApp->installEventFilter(this);
  showShape(mode == Mode::DragThreshold ? Qt::SizeVerCursor : Qt::SizeHorCursor);
}

void TimelineMouse::finishDrag() {
  const bool was_drag =
      mode_ == Mode::DragKeyPose || mode_ == Mode::DragBeat || mode_ == Mode::DragThreshold;
  mode_ = Mode::None;
  if (!was_drag) return;
  qApp->removeEventFilter(this);
  timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
}

bool TimelineMouse::eventFilter(QObject* watched, QEvent* event) {
  const bool key = event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress;
  if (key && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    event->accept();  // a ShortcutOverride accepted: no shortcut; the key press comes next
    if (event->type() == QEvent::KeyPress) cancelDrag();
    return true;
  }
  return QObject::eventFilter(watched, event);
}

Qt::CursorShape TimelineMouse::shapeAt(const QPoint& pos) const {
  const double t = timeline_->timeAt(pos.x());
  QCPAxisRect* rect = timeline_->laneRectAt(pos);
  if (rect && rect == timeline_->keyPoseLane()->rect())
    return binding_ && binding_->keyPoseNear(t, kGrabPixels * secondsPerPixel()) ? Qt::SizeHorCursor
                                                                                 : Qt::ArrowCursor;
  if (inBeatLane(pos))
    return beat_binding_ && beat_binding_->beatNear(t, kLineGrabPixels * secondsPerPixel())
               ? Qt::SizeHorCursor
               : Qt::ArrowCursor;
  return timeline_->thresholdDrag()->lineAt(pos, kLineGrabPixels) ? Qt::SizeVerCursor
                                                                  : Qt::ArrowCursor;
}

void TimelineMouse::showLabelTip(QMouseEvent* event) {
  // Over a lane's label shortened to fit the lane: the whole label.
  const QPoint pos = event->position().toPoint();
  for (QCPAxisRect* rect : timeline_->plot()->axisRects()) {
    if (pos.x() >= rect->left() || !rect->outerRect().contains(pos)) continue;
    QCPAxis* axis = rect->axis(QCPAxis::atLeft);
    const QString full = LaneTextFit::fullLabel(axis);
    if (full != axis->label()) {
      QToolTip::showText(event->globalPosition().toPoint(), full, timeline_->plot());
      return;
    }
  }
  if (QToolTip::isVisible()) QToolTip::hideText();
}

void TimelineMouse::showShape(Qt::CursorShape shape) {
  if (shape == shape_) return;
  shape_ = shape;
  if (shape == Qt::ArrowCursor)
    timeline_->plot()->unsetCursor();
  else
    timeline_->plot()->setCursor(shape);
}

void TimelineMouse::wheel(QWheelEvent* event) {
  const QPoint delta = event->angleDelta();
  TimelineViewport* view = timeline_->viewport();
  const bool pan =
      (event->modifiers() & Qt::ShiftModifier) || std::abs(delta.x()) > std::abs(delta.y());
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
