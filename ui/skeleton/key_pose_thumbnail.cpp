#include "skeleton/key_pose_thumbnail.h"

#include <QPainter>
#include <QPainterPath>

#include "skeleton/pose_thumbnail_cache.h"
#include "skeleton/skeleton_style.h"

namespace kp::ui {

namespace {
constexpr int kWidth = 104, kHeight = 150, kFrame = 4, kTextHeight = 18, kBadge = 20;
}

KeyPoseThumbnail::KeyPoseThumbnail(double time_s, std::optional<KeyPoseStatus> status,
                                   PoseThumbnailCache* figures, QWidget* parent)
    : QAbstractButton(parent), time_s_(time_s), status_(status), figures_(figures) {
  setFocusPolicy(Qt::StrongFocus);
  setCursor(Qt::PointingHandCursor);
  describe();
}

void KeyPoseThumbnail::setKeyPose(double time_s, std::optional<KeyPoseStatus> status) {
  if (time_s == time_s_ && status == status_) return;
  time_s_ = time_s;
  status_ = status;
  describe();
  update();
}

void KeyPoseThumbnail::describe() {
  const QString when = tr("%1 s").arg(time_s_, 0, 'f', 2);
  setAccessibleName(status_ ? tr("Key pose at %1, %2").arg(when, statusName(*status_))
                            : tr("Reference key pose at %1").arg(when));
  setToolTip(accessibleName() + QLatin1Char('\n') + tr("Click to move the cursor here"));
}

void KeyPoseThumbnail::setCurrent(bool current) {
  if (current == current_) return;
  current_ = current;
  update();
}

QSize KeyPoseThumbnail::sizeHint() const {
  return {kWidth, kHeight};
}

QColor KeyPoseThumbnail::statusColour(std::optional<KeyPoseStatus> status) {
  if (!status) return QColor(150, 150, 150);
  switch (*status) {
    case KeyPoseStatus::Detected:
      return QColor(235, 170, 40);  // amber: still to review
    case KeyPoseStatus::Accepted:
      return QColor(50, 130, 240);  // blue
    case KeyPoseStatus::Moved:
      return QColor(170, 90, 235);  // violet
    case KeyPoseStatus::Rejected:
      return QColor(95, 95, 100);  // dark grey
    case KeyPoseStatus::Added:
      return QColor(40, 200, 220);  // cyan
  }
  return {};
}

QString KeyPoseThumbnail::statusName(KeyPoseStatus status) {
  switch (status) {
    case KeyPoseStatus::Detected:
      return tr("detected, not reviewed");
    case KeyPoseStatus::Accepted:
      return tr("accepted");
    case KeyPoseStatus::Moved:
      return tr("moved");
    case KeyPoseStatus::Rejected:
      return tr("rejected");
    case KeyPoseStatus::Added:
      return tr("added");
  }
  return {};
}

void KeyPoseThumbnail::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QRectF all = rect();
  const QColor frame = statusColour(status_);
  painter.fillRect(all, frame);
  const QRectF inner = all.adjusted(kFrame, kFrame, -kFrame, -kFrame);
  QColor background = skeleton_colours::kBackground.toQColor();
  if (current_ || isDown()) background = background.lighter(190);
  painter.fillRect(inner, background);
  if (hasFocus()) {
    painter.setPen(QPen(palette().highlight().color(), 1, Qt::DashLine));
    painter.drawRect(inner.adjusted(1, 1, -2, -2));
  }

  const QRectF figure_area = inner.adjusted(2, 2, -2, -kTextHeight);
  if (figures_ && figures_->hasFigure()) {
    const QRect area = figure_area.toAlignedRect();
    painter.drawPixmap(area.topLeft(), figures_->figure(time_s_, area.size(), devicePixelRatioF(),
                                                        status_ == KeyPoseStatus::Rejected));
  }

  painter.setPen(skeleton_colours::kCentre.toQColor());
  painter.drawText(QRectF(inner.left(), inner.bottom() - kTextHeight, inner.width(), kTextHeight),
                   Qt::AlignCenter, tr("%1 s").arg(time_s_, 0, 'f', 2));
  if (status_) paintSymbol(painter, QRectF(inner.right() - kBadge, inner.top(), kBadge, kBadge));
}

void KeyPoseThumbnail::paintSymbol(QPainter& painter, const QRectF& badge) const {
  painter.save();
  painter.setPen(Qt::NoPen);
  painter.setBrush(statusColour(status_));
  painter.drawEllipse(badge);
  // Drawn as paths rather than characters, so they never depend on the fonts installed.
  const QPointF c = badge.center();
  const qreal r = badge.width() * 0.28;
  QPainterPath path;
  switch (*status_) {
    case KeyPoseStatus::Detected: {
      QFont font = painter.font();
      font.setBold(true);
      font.setPixelSize(int(badge.height() * 0.75));
      path.addText(0, 0, font, QStringLiteral("?"));
      path.translate(c - path.boundingRect().center());
      painter.setBrush(Qt::black);
      painter.drawPath(path);
      painter.restore();
      return;
    }
    case KeyPoseStatus::Accepted:
      path.moveTo(c + QPointF(-r, 0));
      path.lineTo(c + QPointF(-r / 3, r * 0.8));
      path.lineTo(c + QPointF(r, -r * 0.8));
      break;
    case KeyPoseStatus::Moved:  // a double-headed arrow
      path.moveTo(c + QPointF(-r, 0));
      path.lineTo(c + QPointF(r, 0));
      for (qreal s : {-1.0, 1.0}) {
        path.moveTo(c + QPointF(s * r * 0.4, -r * 0.6));
        path.lineTo(c + QPointF(s * r, 0));
        path.lineTo(c + QPointF(s * r * 0.4, r * 0.6));
      }
      break;
    case KeyPoseStatus::Rejected:
      path.moveTo(c + QPointF(-r, -r));
      path.lineTo(c + QPointF(r, r));
      path.moveTo(c + QPointF(-r, r));
      path.lineTo(c + QPointF(r, -r));
      break;
    case KeyPoseStatus::Added:
      path.moveTo(c + QPointF(-r, 0));
      path.lineTo(c + QPointF(r, 0));
      path.moveTo(c + QPointF(0, -r));
      path.lineTo(c + QPointF(0, r));
      break;
  }
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(Qt::white, 2.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter.drawPath(path);
  painter.restore();
}

}  // namespace kp::ui
