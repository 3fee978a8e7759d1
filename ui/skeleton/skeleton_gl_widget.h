#pragma once
// The 3D surface of the view: draws the scene at a time through the orbit camera and turns mouse
// gestures into camera moves (drag: orbit round the up axis; middle or Shift+drag: pan; wheel:
// zoom). The scene and camera belong to the SkeletonView around it.
//
// A plain raster widget that renders with OpenGL into a framebuffer object of its own context and
// shows the frame as an image. Not a QOpenGLWidget on purpose: one QOpenGLWidget makes Qt compose
// the whole top-level window through OpenGL on every repaint of any widget in it, which under a
// software renderer (Mesa llvmpipe) cost the timeline two thirds of its frame rate (bench_ui).
// Here the window stays raster and OpenGL runs only when the 3D picture itself changes; the price
// is one read-back of the view's pixels per 3D frame.
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QPoint>
#include <QWidget>

#include "skeleton/marker_labels.h"
#include "skeleton/orbit_camera.h"
#include "skeleton/skeleton_renderer.h"
#include "skeleton/skeleton_scene.h"

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace kp::ui {

class SkeletonGlWidget : public QWidget {
  Q_OBJECT
public:
  // `context` is created already (SkeletonView tried it); frames have `samples` per pixel. Builds
  // the shaders now, before the window shows, so that no visible frame waits for them; when that
  // fails, openGLFailed() follows from the event loop.
  SkeletonGlWidget(SkeletonScene* scene, OrbitCamera* camera,
                   std::unique_ptr<QOpenGLContext> context, int samples, QWidget* parent = nullptr);
  ~SkeletonGlWidget() override;

  void setTime(double time_s);
  double time() const { return time_s_; }
  // The clip changed: rebuild the floor grid before the next frame.
  void sceneChanged();
  // Draw again (the camera moved). The frame is rendered in an event of its own, not inside
  // the window's paint, so neither waits for the other on the UI thread.
  void redraw();
  // Frames that reached the widget: rendered and then painted (a frame rendered and replaced
  // before any paint showed it does not count; nor does one only grabbed).
  long long framesDrawn() const { return frames_drawn_; }
  // The frame as the widget shows it, rendered now when out of date; null without OpenGL. Without
  // the labels written over it (marker_labels.h), which grab() includes.
  QImage grabFramebuffer();

  // Every marker's label (true) or only the hovered one's; rings round `points` (clip points).
  void setLabelsShown(bool shown);
  bool labelsShown() const { return labels_shown_; }
  void setHighlighted(std::vector<int> points);
  // The marker under the mouse, if any.
  std::optional<int> hoveredMarker() const { return hovered_; }
  // What is written over the frame now.
  MarkerOverlay overlay();

signals:
  // OpenGL turned out unusable (no context, older than 3.3, or the shaders did not build).
  void openGLFailed(const QString& reason);
  // The user turned, panned or zoomed the camera.
  void cameraMoved();

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  // The context's offscreen surface and the renderer; false when OpenGL fails.
  bool initializeGl();
  // Draws one throw-away frame so that the first real one does not pay for compiling shaders.
  void warmUp();
  void renderFrame();
  void fail(const QString& reason);
  static QString noOpenGL();

  SkeletonScene* scene_;
  OrbitCamera* camera_;
  std::unique_ptr<QOpenGLContext> context_;
  int samples_ = 0;
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLFramebufferObject> fbo_;
  std::unique_ptr<QOpenGLFramebufferObject> resolved_;  // with multisampling only
  SkeletonRenderer renderer_;
  FrameGeometry frame_;
  QImage image_;  // the last frame, as shown
  double time_s_ = 0.0;
  bool ready_ = false;
  bool failed_ = false;
  bool stale_ = true;
  bool render_queued_ = false;
  bool grid_stale_ = true;
  long long frames_drawn_ = 0;
  qint64 painted_frame_ = 0;  // cacheKey() of the image last painted
  enum class Drag { None, Orbit, Pan } drag_ = Drag::None;
  bool labels_shown_ = false;
  std::optional<int> hovered_;
  std::vector<int> highlighted_;
  QPoint last_mouse_;
};

}  // namespace kp::ui
