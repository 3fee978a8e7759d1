#pragma once
// The OpenGL surface of the 3D view: draws the scene at a time through the orbit camera and turns
// mouse gestures into camera moves (drag: orbit round the up axis; middle or Shift+drag: pan;
// wheel: zoom). The scene and camera belong to the SkeletonView around it.
#include <QOpenGLWidget>
#include <QPoint>

#include "skeleton/orbit_camera.h"
#include "skeleton/skeleton_renderer.h"
#include "skeleton/skeleton_scene.h"

namespace kp::ui {

class SkeletonGlWidget : public QOpenGLWidget {
  Q_OBJECT
public:
  SkeletonGlWidget(SkeletonScene* scene, OrbitCamera* camera, QWidget* parent = nullptr);
  ~SkeletonGlWidget() override;

  void setTime(double time_s);
  double time() const { return time_s_; }
  // The clip changed: rebuild the floor grid before the next frame.
  void sceneChanged();
  long long framesDrawn() const { return frames_drawn_; }

signals:
  // The context turned out unusable (older than 3.3, or the shaders did not build).
  void openGLFailed(const QString& reason);
  // The user turned, panned or zoomed the camera.
  void cameraMoved();

protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

private:
  void releaseGl();
  void contextGoingAway();

  SkeletonScene* scene_;
  OrbitCamera* camera_;
  SkeletonRenderer renderer_;
  FrameGeometry frame_;
  double time_s_ = 0.0;
  bool ready_ = false;
  bool grid_stale_ = true;
  long long frames_drawn_ = 0;
  enum class Drag { None, Orbit, Pan } drag_ = Drag::None;
  QPoint last_mouse_;
};

}  // namespace kp::ui
