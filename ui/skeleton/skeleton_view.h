#pragma once
// The 3D view of the dancer at the shared cursor's time: bones or a stick figure, markers, the
// floor, the centre of mass and its shadow, short hand and foot trails; left red, right green,
// with shapes and L/R labels too. Camera: orbit round the fixed up axis, pan, zoom, frame all,
// front/side/top (actions with shortcuts, also on the view's own tool bar).
//
// Needs OpenGL 3.3 core; without it the view says so in place of the 3D surface.
#include <QImage>
#include <QList>
#include <QPointer>
#include <QSurfaceFormat>
#include <QWidget>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "skeleton/marker_labels.h"
#include "skeleton/orbit_camera.h"
#include "skeleton/skeleton_scene.h"

class QAction;
class QLabel;
class QStackedLayout;

namespace kp::ui {

class SkeletonGlWidget;
class TimeCursor;

class SkeletonView : public QWidget {
  Q_OBJECT
public:
  explicit SkeletonView(QWidget* parent = nullptr);
  ~SkeletonView() override;

  // The clip to draw (null = none); the camera frames it from the front.
  void setClip(std::shared_ptr<const MotionClip> clip, const BodyModel& body);
  // The centre of mass per clip frame (e.g. ProcessedMotion::com); call after setClip.
  void setCentreOfMass(std::vector<Eigen::Vector3f> com);
  // Follows the cursor (null = stop following). The view never moves the cursor itself.
  void setTimeCursor(TimeCursor* cursor);

  double time() const { return time_s_; }
  OrbitCamera& camera() { return camera_; }
  // Front, side, top, frame all: for the workspace's View menu as well.
  QList<QAction*> cameraActions() const { return actions_; }
  // Marker labels on (every marker) or off (only the one under the mouse); checkable.
  QAction* labelsAction() const { return labels_action_; }
  // Rings round these clip points (the mapping dialog's selection); empty = none.
  void setHighlighted(std::vector<int> points);
  // What is written over the 3D picture now (labels, rings, markers in a gap).
  MarkerOverlay overlay() const;

  // Empty while the 3D surface works; else the reason shown in its place.
  QString openGLProblem() const { return problem_; }
  // What the view shows now (the rendered frame, or the message).
  QImage grabView();
  long long framesDrawn() const;

  // What the view asks for: OpenGL 3.3 core, depth, 4x multisampling (none on a software
  // renderer such as llvmpipe, where it would halve the frame rate).
  static QSurfaceFormat requestedFormat();
  // Why a context with this format cannot draw the view; empty when it can.
  static QString formatProblem(const QSurfaceFormat& obtained);

public slots:
  void setTime(double time_s);
  void showFront();
  void showSide();
  void showTop();
  void frameAll();

protected:
  void resizeEvent(QResizeEvent* event) override;

private:
  void showPreset(CameraPreset preset);
  void fallBack(const QString& reason);
  QAction* addCameraAction(const QString& text, const QString& tip, const QKeySequence& key,
                           void (SkeletonView::*slot)());

  SkeletonScene scene_;
  OrbitCamera camera_;
  double time_s_ = 0.0;
  QPointer<TimeCursor> cursor_;
  QList<QAction*> actions_;
  QAction* labels_action_ = nullptr;
  QStackedLayout* stack_ = nullptr;
  SkeletonGlWidget* gl_ = nullptr;  // null when OpenGL is unavailable
  QLabel* message_ = nullptr;
  QString problem_;
  bool auto_frame_ = true;  // reframe on resize until the user moves the camera
};

}  // namespace kp::ui
