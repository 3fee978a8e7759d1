#include "skeleton/skeleton_view.h"

#include <QAction>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QStackedLayout>
#include <QToolBar>
#include <QVBoxLayout>

#include "skeleton/skeleton_gl_widget.h"
#include "time_cursor.h"

namespace kp::ui {

namespace {

// Mesa's llvmpipe/softpipe, SwiftShader, Microsoft's GDI renderer: OpenGL drawn by the CPU.
bool software_renderer(QOpenGLContext& context) {
  QOffscreenSurface surface;
  surface.setFormat(context.format());
  surface.create();
  if (!context.makeCurrent(&surface)) return false;
  const auto* name = reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
  const QString renderer = QString::fromLatin1(name ? name : "").toLower();
  context.doneCurrent();
  for (const char* soft : {"llvmpipe", "softpipe", "swrast", "swiftshader", "gdi generic"})
    if (renderer.contains(QLatin1String(soft))) return true;
  return false;
}

}  // namespace

SkeletonView::SkeletonView(QWidget* parent) : QWidget(parent) {
  setAccessibleName(tr("3D skeleton view"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* bar = new QToolBar(this);
  bar->setAccessibleName(tr("3D view camera"));
  bar->setIconSize(QSize(16, 16));
  layout->addWidget(bar);
  actions_ = {addCameraAction(tr("Front"), tr("Look at the dancer from the front"),
                              QKeySequence(Qt::Key_1), &SkeletonView::showFront),
              addCameraAction(tr("Side"), tr("Look at the dancer from their left side"),
                              QKeySequence(Qt::Key_2), &SkeletonView::showSide),
              addCameraAction(tr("Top"), tr("Look down on the dancer from above"),
                              QKeySequence(Qt::Key_3), &SkeletonView::showTop),
              addCameraAction(tr("Frame all"), tr("Fit the whole dance into the view"),
                              QKeySequence(Qt::Key_F), &SkeletonView::frameAll)};
  bar->addActions(actions_);
  labels_action_ = new QAction(tr("Labels"), this);
  labels_action_->setCheckable(true);
  labels_action_->setShortcut(QKeySequence(Qt::Key_L));
  labels_action_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  labels_action_->setToolTip(
      tr("Write every marker's label beside it (L); otherwise only the "
         "label of the marker under the mouse"));
  connect(labels_action_, &QAction::toggled, this, [this](bool on) {
    if (gl_) gl_->setLabelsShown(on);
  });
  addAction(labels_action_);
  bar->addAction(labels_action_);

  stack_ = new QStackedLayout;
  layout->addLayout(stack_, 1);
  message_ = new QLabel(this);
  message_->setAlignment(Qt::AlignCenter);
  message_->setWordWrap(true);
  message_->setAccessibleName(tr("3D view unavailable"));
  stack_->addWidget(message_);

  // Try a context of the kind the view needs before making the GL surface, so the reason can be
  // shown in its place from the start (a platform without OpenGL has no context at all).
  auto context = std::make_unique<QOpenGLContext>();
  context->setFormat(requestedFormat());
  const QString problem = context->create() ? formatProblem(context->format())
                                            : tr("OpenGL is not available on this display.");
  if (!problem.isEmpty()) {
    fallBack(problem);
    return;
  }
  // Multisampling doubles the cost of a frame on a software rasteriser (bench_skeleton: 22 ms
  // instead of 10 ms of CPU per frame on llvmpipe), which would cost playback its 60 frames/s.
  const int samples = software_renderer(*context) ? 0 : requestedFormat().samples();
  gl_ = new SkeletonGlWidget(&scene_, &camera_, std::move(context), samples, this);
  gl_->setAccessibleName(tr("3D skeleton"));
  gl_->setAccessibleDescription(
      tr("Drag to turn round the dancer, middle-drag or Shift+drag to pan, wheel to zoom."));
  stack_->addWidget(gl_);
  stack_->setCurrentWidget(gl_);
  connect(gl_, &SkeletonGlWidget::openGLFailed, this, &SkeletonView::fallBack);
  connect(gl_, &SkeletonGlWidget::cameraMoved, this, [this] { auto_frame_ = false; });
}

SkeletonView::~SkeletonView() = default;

QAction* SkeletonView::addCameraAction(const QString& text, const QString& tip,
                                       const QKeySequence& key, void (SkeletonView::*slot)()) {
  auto* action = new QAction(text, this);
  action->setShortcut(key);
  // Only while the view has focus: the workspace's single-letter review keys stay its own.
  action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  action->setToolTip(tr("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
  action->setStatusTip(tip);
  connect(action, &QAction::triggered, this, slot);
  addAction(action);
  return action;
}

QSurfaceFormat SkeletonView::requestedFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  return format;
}

QString SkeletonView::formatProblem(const QSurfaceFormat& obtained) {
  if (obtained.renderableType() == QSurfaceFormat::OpenGLES)
    return tr("Only OpenGL ES is available; the 3D view needs OpenGL 3.3.");
  if (obtained.version() < qMakePair(3, 3))
    return tr("OpenGL %1.%2 only; the 3D view needs OpenGL 3.3.")
        .arg(obtained.majorVersion())
        .arg(obtained.minorVersion());
  return {};
}

void SkeletonView::fallBack(const QString& reason) {
  problem_ = reason;
  message_->setText(tr("The 3D view is off: %1").arg(reason));
  stack_->setCurrentWidget(message_);
  if (gl_) {
    gl_->hide();
    gl_->deleteLater();  // not now: this may run from inside one of its own calls
    gl_ = nullptr;
  }
  for (QAction* action : actions_) action->setEnabled(false);
  if (labels_action_) labels_action_->setEnabled(false);
}

void SkeletonView::setClip(std::shared_ptr<const MotionClip> clip, const BodyModel& body) {
  scene_.setClip(std::move(clip), body);
  showFront();
  if (gl_) gl_->sceneChanged();
}

void SkeletonView::setCentreOfMass(std::vector<Eigen::Vector3f> com) {
  scene_.setCentreOfMass(std::move(com));
  if (gl_) gl_->redraw();
}

void SkeletonView::setTimeCursor(TimeCursor* cursor) {
  if (cursor_) disconnect(cursor_, nullptr, this, nullptr);
  cursor_ = cursor;
  if (!cursor) return;
  connect(cursor, &TimeCursor::timeChanged, this, &SkeletonView::setTime);
  setTime(cursor->time());
}

void SkeletonView::setTime(double time_s) {
  time_s_ = time_s;
  if (gl_) gl_->setTime(time_s);
}

void SkeletonView::showPreset(CameraPreset preset) {
  camera_.setPreset(preset, scene_.facingAt(time_s_));
  frameAll();
}

void SkeletonView::showFront() {
  showPreset(CameraPreset::Front);
}
void SkeletonView::showSide() {
  showPreset(CameraPreset::Side);
}
void SkeletonView::showTop() {
  showPreset(CameraPreset::Top);
}

void SkeletonView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (auto_frame_) frameAll();
}

void SkeletonView::frameAll() {
  auto_frame_ = true;
  const QSize s = gl_ ? gl_->size() : size();
  camera_.frame(scene_.bounds(), float(s.width()) / float(std::max(1, s.height())));
  if (gl_) gl_->redraw();
}

void SkeletonView::setHighlighted(std::vector<int> points) {
  if (gl_) gl_->setHighlighted(std::move(points));
}

MarkerOverlay SkeletonView::overlay() const {
  return gl_ ? gl_->overlay() : MarkerOverlay{};
}

QImage SkeletonView::grabView() {
  if (gl_) return gl_->grabFramebuffer();
  return grab().toImage();
}

long long SkeletonView::framesDrawn() const {
  return gl_ ? gl_->framesDrawn() : 0;
}

}  // namespace kp::ui
