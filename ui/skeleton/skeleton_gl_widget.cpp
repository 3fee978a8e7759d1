#include "skeleton/skeleton_gl_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLVersionFunctionsFactory>
#include <QTimer>
#include <QWheelEvent>

#include "skeleton/skeleton_style.h"

namespace kp::ui {

SkeletonGlWidget::SkeletonGlWidget(SkeletonScene* scene, OrbitCamera* camera, QWidget* parent)
    : QOpenGLWidget(parent), scene_(scene), camera_(camera) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
}

SkeletonGlWidget::~SkeletonGlWidget() {
  makeCurrent();
  releaseGl();
  doneCurrent();
}

void SkeletonGlWidget::setTime(double time_s) {
  if (time_s == time_s_) return;
  time_s_ = time_s;
  update();
}

void SkeletonGlWidget::sceneChanged() {
  grid_stale_ = true;
  update();
}

void SkeletonGlWidget::contextGoingAway() {
  makeCurrent();
  releaseGl();
  doneCurrent();
}

void SkeletonGlWidget::releaseGl() {
  renderer_.release();
  ready_ = false;
}

void SkeletonGlWidget::initializeGL() {
  // The context is re-created when the widget moves to another window: start again cleanly.
  releaseGl();
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SkeletonGlWidget::contextGoingAway,
          Qt::UniqueConnection);
  const QSurfaceFormat got = context()->format();
  QString problem;
  auto* gl = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(context());
  if (got.version() < qMakePair(3, 3) || !gl || !gl->initializeOpenGLFunctions())
    problem = tr("OpenGL %1.%2 only; the 3D view needs OpenGL 3.3.")
                  .arg(got.majorVersion())
                  .arg(got.minorVersion());
  else
    problem = renderer_.initialize(gl, float(devicePixelRatioF()));
  if (!problem.isEmpty()) {
    // Not from inside initializeGL: the view replaces this widget in response.
    QTimer::singleShot(0, this, [this, problem] { emit openGLFailed(problem); });
    return;
  }
  ready_ = true;
  grid_stale_ = true;
}

void SkeletonGlWidget::paintGL() {
  auto* gl = context()->functions();
  const Rgba bg = skeleton_colours::kBackground;
  gl->glClearColor(bg.r, bg.g, bg.b, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!ready_) return;
  if (grid_stale_) {
    renderer_.setFloorGrid(scene_->floorGrid());
    grid_stale_ = false;
  }
  scene_->build(time_s_, frame_);
  const QSize viewport = size() * devicePixelRatioF();
  const float aspect = float(viewport.width()) / float(std::max(1, viewport.height()));
  renderer_.draw(frame_, camera_->projection(aspect) * camera_->view(), viewport);
  ++frames_drawn_;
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

void SkeletonGlWidget::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return;
  const QPoint now = event->position().toPoint();
  const QPoint delta = now - last_mouse_;
  last_mouse_ = now;
  if (drag_ == Drag::Orbit)
    camera_->orbit(float(delta.x()), float(delta.y()));
  else
    camera_->pan(float(delta.x()), float(delta.y()), height());
  emit cameraMoved();
  update();
}

void SkeletonGlWidget::mouseReleaseEvent(QMouseEvent* event) {
  drag_ = Drag::None;
  event->accept();
}

void SkeletonGlWidget::wheelEvent(QWheelEvent* event) {
  camera_->zoom(float(event->angleDelta().y()) / 120.0f);  // one notch = 120
  emit cameraMoved();
  update();
  event->accept();
}

}  // namespace kp::ui
