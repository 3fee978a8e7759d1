#pragma once
// What the mouse does on the timeline (Sonic Visualiser / audio-editor habits):
//  - left click or drag: seek (the shared cursor follows the pointer);
//  - left drag on a key pose in the key pose lane: move it (snapping; Shift moves freely);
//  - left drag on a beat line in the spectrogram or onset lane: move the beat (snapping to onset
//    peaks and analysis frames; Shift moves freely);
//  - vertical left drag on a threshold line of a speed lane: change that threshold, live (a click
//    or a horizontal drag there still seeks);
//  - Esc during any of these drags: put it back as it was;
//  - Shift + left drag elsewhere: select a time range (View > Zoom to selection);
//  - middle or right drag: pan; wheel: zoom round the pointer; Shift + wheel (or a horizontal
//    wheel): pan.
// The pointer's shape says what a press would grab: a horizontal arrow over key poses and beat
// lines, a vertical one over threshold lines.
#include <QObject>
#include <QPoint>

#include "timeline/threshold_drag.h"

class QMouseEvent;
class QWheelEvent;

namespace kp::ui {

class BeatEditBinding;
class KeyPoseReviewBinding;
class TimelineWidget;

class TimelineMouse : public QObject {
  Q_OBJECT
public:
  explicit TimelineMouse(TimelineWidget* timeline);
  void setReviewBinding(KeyPoseReviewBinding* binding) { binding_ = binding; }
  void setBeatBinding(BeatEditBinding* binding) { beat_binding_ = binding; }

  static constexpr int kGrabPixels = 7;       // how near a key pose the pointer must be to grab it
  static constexpr int kLineGrabPixels = 5;   // how near a beat or threshold line
  static constexpr int kDragStartPixels = 3;  // how far a press on a line moves to become a drag

  // Cancels the drag in progress (as Esc does); false when there was none.
  bool cancelDrag();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  enum class Mode {
    None,
    Seek,
    DragKeyPose,
    DragBeat,
    PendingThreshold,
    DragThreshold,
    Select,
    Pan
  };
  void press(QMouseEvent* event);
  void move(QMouseEvent* event);
  void release(QMouseEvent* event);
  void wheel(QWheelEvent* event);
  double secondsPerPixel() const;
  void startDrag(Mode mode);
  void finishDrag();
  bool inBeatLane(const QPoint& pos) const;
  // The pointer's shape for what lies under pos.
  Qt::CursorShape shapeAt(const QPoint& pos) const;
  void showShape(Qt::CursorShape shape);
  void showLabelTip(QMouseEvent* event);

  TimelineWidget* timeline_;
  KeyPoseReviewBinding* binding_ = nullptr;
  BeatEditBinding* beat_binding_ = nullptr;
  Mode mode_ = Mode::None;
  QPoint last_;
  QPoint press_;
  ThresholdDrag::Line pending_line_;
  double select_from_ = 0.0;
  Qt::CursorShape shape_ = Qt::ArrowCursor;
};

}  // namespace kp::ui
