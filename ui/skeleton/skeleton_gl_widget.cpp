#include "skeleton/skeleton_gl_widget.h"

#include <QCoreApplication>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QOpenGLVersionFunctionsFactory>
#include <QPainter>
#include <QTimer>
#include <QWheelEvent>

#include "skeleton/skeleton_style.h"

namespace kp::ui {

SkeletonGlWidget::SkeletonGlWidget(SkeletonScene* scene, OrbitCamera* camera,
                                   std::unique_ptr<QOpenGLContext> context, int samples,
                                   QWidget* parent)
    : QWidget(parent),
      scene_(scene),
      camera_(camera),
      context_(std::move(context)),
      samples_(samples) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  setMouseTracking(true);  // a marker's label while the mouse is over it
  // Every pixel comes from the frame: nothing to erase first.
  setAttribute(Qt::WA_OpaquePaintEvent);
  initializeGl();
}

SkeletonGlWidget::~SkeletonGlWidget() {
  if (context_ && surface_ && context_->makeCurrent(surface_.get())) {
    renderer_.release();
    fbo_.reset();
    resolved_.reset();
    context_->doneCurrent();
  }
}

void SkeletonGlWidget::setTime(double time_s) {
  if (time_s == time_s_) return;
  time_s_ = time_s;
  redraw();
}

void SkeletonGlWidget::sceneChanged() {
  grid_stale_ = true;
  redraw();
}

void SkeletonGlWidget::redraw() {
  stale_ = true;
  if (render_queued_) return;
  render_queued_ = true;
  QTimer::singleShot(0, this, [this] {
    render_queued_ = false;
    if (!stale_ || !isVisible() || failed_) return;  // a hidden view renders when next painted
    renderFrame();
    if (!stale_) update();  // never again and again when OpenGL fails
  });
}

void SkeletonGlWidget::fail(const QString& reason) {
  failed_ = true;
  // Not from inside a paint event: the view replaces this widget in response.
  QTimer::singleShot(0, this, [this, reason] { emit openGLFailed(reason); });
}

QString SkeletonGlWidget::noOpenGL() {
  // The view's own words for it (and their translation): the same problem, said once.
  return QCoreApplication::translate("kp::ui::SkeletonView",
                                     "OpenGL is not available on this display.");
}

bool SkeletonGlWidget::initializeGl() {
  if (ready_) return true;
  if (failed_) return false;
  if (!context_ || !context_->isValid()) {
    fail(noOpenGL());
    return false;
  }
  surface_ = std::make_unique<QOffscreenSurface>();
  surface_->setFormat(context_->format());
  surface_->create();
  if (!surface_->isValid() || !context_->makeCurrent(surface_.get())) {
    fail(noOpenGL());
    return false;
  }
  const QSurfaceFormat got = context_->format();
  QString problem;
  auto* gl = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(context_.get());
  if (got.version() < qMakePair(3, 3) || !gl || !gl->initializeOpenGLFunctions())
    problem = tr("OpenGL %1.%2 only; the 3D view needs OpenGL 3.3.")
                  .arg(got.majorVersion())
                  .arg(got.minorVersion());
  else
    problem = renderer_.initialize(gl, float(devicePixelRatioF()));
  if (problem.isEmpty()) warmUp();
  context_->doneCurrent();
  if (!problem.isEmpty()) {
    fail(problem);
    return false;
  }
  ready_ = true;
  grid_stale_ = true;
  return true;
}

void SkeletonGlWidget::warmUp() {
  // A software renderer (llvmpipe) compiles each shader's machine code at its first draw, about
  // 15 ms: one frame with every kind of stroke, drawn now into a small framebuffer of the same
  // format, keeps that out of the first frame the window shows.
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setSamples(samples_);
  QOpenGLFramebufferObject target(QSize(32, 32), format);
  target.bind();
  FrameGeometry frame;
  const Rgba c = skeleton_colours::kBackground;
  for (int i = 0; i < 6; ++i)
    frame.vertices.push_back({0.1f * float(i), 0.0f, 1.0f, c.r, c.g, c.b, 1.0f, 8.0f,
                              float(i == 5 ? int(PointShape::GlyphL) : 0), 0.0f, 0.0f, 0.0f});
  frame.bones = {0, 2};
  frame.trails = {2, 2};
  frame.markers = {4, 1};
  frame.labels = {5, 1};
  renderer_.setFloorGrid(scene_->floorGrid());
  const OrbitCamera camera;
  renderer_.draw(frame, camera.projection(1.0f) * camera.view(), target.size());
  context_->functions()->glFinish();
  target.release();
}

void SkeletonGlWidget::renderFrame() {
  if (!initializeGl() || !context_->makeCurrent(surface_.get())) return;
  const QSize viewport = (size() * devicePixelRatioF()).expandedTo(QSize(1, 1));
  if (!fbo_ || fbo_->size() != viewport) {
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
    format.setSamples(samples_);
    fbo_ = std::make_unique<QOpenGLFramebufferObject>(viewport, format);
    // A multisampled frame is resolved into a plain one before it is read (kept, not made for
    // every frame as QOpenGLFramebufferObject::toImage would).
    resolved_.reset();
    if (samples_ > 0) resolved_ = std::make_unique<QOpenGLFramebufferObject>(viewport);
  }
  fbo_->bind();
  auto* gl = context_->functions();
  const Rgba bg = skeleton_colours::kBackground;
  gl->glClearColor(bg.r, bg.g, bg.b, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (grid_stale_) {
    renderer_.setFloorGrid(scene_->floorGrid());
    grid_stale_ = false;
  }
  scene_->build(time_s_, frame_);
  const float aspect = float(viewport.width()) / float(std::max(1, viewport.height()));
  renderer_.draw(frame_, camera_->projection(aspect) * camera_->view(), viewport);
  // Shown opaque, as a QOpenGLWidget shows its frame: translucent strokes blended over the
  // background leave alpha below 1 that must not let the widget behind shine through.
  if (resolved_) {
    const QRect all(QPoint(0, 0), viewport);
    QOpenGLFramebufferObject::blitFramebuffer(resolved_.get(), all, fbo_.get(), all);
  }
  image_ = (resolved_ ? resolved_ : fbo_)->toImage(true);
  image_.reinterpretAsFormat(QImage::Format_RGB32);
  image_.setDevicePixelRatio(devicePixelRatioF());
  fbo_->release();
  context_->doneCurrent();
  stale_ = false;
}

QImage SkeletonGlWidget::grabFramebuffer() {
  if (stale_ || image_.isNull() || image_.size() != size() * devicePixelRatioF()) renderFrame();
  return ready_ ? image_ : QImage();
}

void SkeletonGlWidget::paintEvent(QPaintEvent*) {
  // Out of date (new size, first show): the last frame now, the new one in a moment.
  if (stale_ || image_.size() != size() * devicePixelRatioF()) redraw();
  QPainter painter(this);
  const Rgba bg = skeleton_colours::kBackground;
  if (image_.size() != size() * devicePixelRatioF())
    painter.fillRect(rect(), QColor::fromRgbF(bg.r, bg.g, bg.b));
  if (image_.isNull()) return;
  painter.drawImage(QPoint(0, 0), image_);
  overlay().paint(painter);
  if (image_.cacheKey() != painted_frame_) {
    painted_frame_ = image_.cacheKey();
    ++frames_drawn_;
  }
}

void SkeletonGlWidget::mousePressEvent(QMouseEvent* event) {
  const bool pan = event->button() == Qt::MiddleButton ||
                   (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
  if (pan)
    drag_ = Drag::Pan;
  else if (event->button() == Qt::LeftButton)
    drag_ = Drag::Orbit;
  last_mouse_ = event->position().toPoint();
  event->accept();
}

void SkeletonGlWidget::setLabelsShown(bool shown) {
  labels_shown_ = shown;
  update();
}

void SkeletonGlWidget::setHighlighted(std::vector<int> points) {
  highlighted_ = std::move(points);
  update();
}

MarkerOverlay SkeletonGlWidget::overlay() {
  return marker_overlay(*scene_, *camera_, time_s_, width(), height(), labels_shown_, hovered_,
                        highlighted_);
}

void SkeletonGlWidget::leaveEvent(QEvent* event) {
  if (hovered_) {
    hovered_.reset();
    update();
  }
  QWidget::leaveEvent(event);
}

void SkeletonGlWidget::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) {
    // Hovering: the label of the marker under the mouse.
    const auto at = marker_at(*scene_, *camera_, time_s_, event->position(), width(), height());
    if (at != hovered_) {
      hovered_ = at;
      update();
    }
    return;
  }
  const QPoint now = event->position().toPoint();
  const QPoint delta = now - last_mouse_;
  last_mouse_ = now;
  if (drag_ == Drag::Orbit)
    camera_->orbit(float(delta.x()), float(delta.y()));
  else
    camera_->pan(float(delta.x()), float(delta.y()), height());
  emit cameraMoved();
  redraw();
}

void SkeletonGlWidget::mouseReleaseEvent(QMouseEvent* event) {
  drag_ = Drag::None;
  event->accept();
}

void SkeletonGlWidget::wheelEvent(QWheelEvent* event) {
  camera_->zoom(float(event->angleDelta().y()) / 120.0f);  // one notch = 120
  emit cameraMoved();
  redraw();
  event->accept();
}

}  // namespace kp::ui
