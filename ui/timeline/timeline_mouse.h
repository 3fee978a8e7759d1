#pragma once
// What the mouse does on the timeline (Sonic Visualiser / audio-editor habits):
//  - left click or drag: seek (the shared cursor follows the pointer);
//  - left drag on a key pose in the key pose lane: move it (snapping; Shift moves freely);
//  - Shift + left drag elsewhere: select a time range (View > Zoom to selection);
//  - middle or right drag: pan; wheel: zoom round the pointer; Shift + wheel (or a horizontal
//    wheel): pan.
#include <QObject>
#include <QPoint>

class QMouseEvent;
class QWheelEvent;

namespace kp::ui {

class KeyPoseReviewBinding;
class TimelineWidget;

class TimelineMouse : public QObject {
  Q_OBJECT
public:
  explicit TimelineMouse(TimelineWidget* timeline);
  void setReviewBinding(KeyPoseReviewBinding* binding) { binding_ = binding; }

  static constexpr int kGrabPixels = 7;  // how near a key pose the pointer must be to grab it

private:
  enum class Mode { None, Seek, DragKeyPose, Select, Pan };
  void press(QMouseEvent* event);
  void move(QMouseEvent* event);
  void release(QMouseEvent* event);
  void wheel(QWheelEvent* event);
  double secondsPerPixel() const;

  TimelineWidget* timeline_;
  KeyPoseReviewBinding* binding_ = nullptr;
  Mode mode_ = Mode::None;
  QPoint last_;
  double select_from_ = 0.0;
};

}  // namespace kp::ui
