#include "skeleton/key_pose_thumbnail.h"

#include <QPainter>
#include <QPolygonF>

#include "annotation/key_pose_status_style.h"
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
  if (!status) return QColor(150, 150, 150);  // a reference key pose
  const StatusRgb c = key_pose_status_style(*status).colour;
  return QColor(c.r, c.g, c.b);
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

// The status's mark (core/annotation/key_pose_status_style.h: the timeline lane and the PDF sheet
// draw the same) on a white badge. Drawn as paths, so it never depends on the fonts installed.
void KeyPoseThumbnail::paintSymbol(QPainter& painter, const QRectF& badge) const {
  const KeyPoseStatusStyle& style = key_pose_status_style(*status_);
  const QColor colour(style.colour.r, style.colour.g, style.colour.b);
  const QColor fill(style.fill.r, style.fill.g, style.fill.b);
  painter.save();
  painter.setPen(QPen(colour, 1));
  painter.setBrush(Qt::white);
  painter.drawEllipse(badge);
  const QPointF c = badge.center();
  const qreal r = badge.width() * 0.27;
  painter.setPen(QPen(colour, 2, Qt::SolidLine, Qt::RoundCap, Qt::MiterJoin));
  painter.setBrush(fill);
  switch (style.shape) {
    case StatusMarkShape::Ring:
    case StatusMarkShape::Disc:
      painter.drawEllipse(c, r, r);
      break;
    case StatusMarkShape::Diamond:
      painter.drawPolygon(QPolygonF({c + QPointF(0, -r * 1.2), c + QPointF(r * 1.2, 0),
                                     c + QPointF(0, r * 1.2), c + QPointF(-r * 1.2, 0)}));
      break;
    case StatusMarkShape::Square:
      painter.drawRect(QRectF(c - QPointF(r * 0.9, r * 0.9), QSizeF(r * 1.8, r * 1.8)));
      break;
    case StatusMarkShape::Cross:
      painter.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
      painter.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
      break;
  }
  painter.restore();
}

}  // namespace kp::ui
