#include "skeleton/marker_labels.h"

#include <algorithm>

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPainter>
#include <QStringList>

namespace kp::ui {

namespace {

QString label_of(const MotionClip& clip, int p) {
  return QString::fromStdString(clip.point_names[std::size_t(p)]);
}

}  // namespace

std::optional<int> marker_at(SkeletonScene& scene, const OrbitCamera& camera, double time_s,
                             QPointF mouse, int width, int height, double radius) {
  const MotionClip* clip = scene.clip();
  if (!clip) return std::nullopt;
  const std::vector<Eigen::Vector3f>& pose = scene.poseAt(time_s);
  std::optional<int> best;
  double best_d2 = radius * radius;
  for (int p = 0; p < clip->point_count() && p < int(pose.size()); ++p) {
    if (!pose[std::size_t(p)].allFinite()) continue;
    const auto s = camera.project(pose[std::size_t(p)], width, height);
    if (!s) continue;
    const double dx = s->x() - mouse.x(), dy = s->y() - mouse.y();
    if (dx * dx + dy * dy <= best_d2) best_d2 = dx * dx + dy * dy, best = p;
  }
  return best;
}

MarkerOverlay marker_overlay(SkeletonScene& scene, const OrbitCamera& camera, double time_s,
                             int width, int height, bool all, std::optional<int> hovered,
                             const std::vector<int>& highlighted) {
  MarkerOverlay o;
  const MotionClip* clip = scene.clip();
  if (!clip) return o;
  const std::vector<Eigen::Vector3f>& pose = scene.poseAt(time_s);
  o.marker_count = clip->point_count();
  for (int p = 0; p < clip->point_count() && p < int(pose.size()); ++p) {
    if (!pose[std::size_t(p)].allFinite()) {
      o.in_gap.push_back(label_of(*clip, p));
      continue;
    }
    if (!all && hovered != p) continue;
    if (const auto s = camera.project(pose[std::size_t(p)], width, height))
      o.labels.push_back({p, QPointF(s->x(), s->y()), label_of(*clip, p)});
  }
  // The hovered marker's label first: it is drawn whatever it would cover (paint() skips labels
  // that overlap one already drawn).
  std::stable_partition(o.labels.begin(), o.labels.end(),
                        [&](const MarkerLabel& l) { return hovered && l.point == *hovered; });
  for (int p : highlighted) {
    if (p < 0 || p >= int(pose.size()) || !pose[std::size_t(p)].allFinite()) continue;
    if (const auto s = camera.project(pose[std::size_t(p)], width, height))
      o.highlights.emplace_back(s->x(), s->y());
  }
  return o;
}

void MarkerOverlay::paint(QPainter& painter) const {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(255, 200, 0), 2.0));
  painter.setBrush(Qt::NoBrush);
  for (const QPointF& h : highlights) painter.drawEllipse(h, 9.0, 9.0);
  QFont font = painter.font();
  font.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
  painter.setFont(font);
  const QFontMetrics metrics(font);
  // A label that would cover one already drawn is left out (markers close together on screen):
  // the one under the mouse comes first in `labels`, so it always shows; turning the view or
  // zooming in brings the others back.
  std::vector<QRectF> drawn;
  for (const MarkerLabel& l : labels) {
    const QPointF at = l.position + QPointF(7, -5);
    const QRectF box = QRectF(metrics.boundingRect(l.text)).translated(at).adjusted(-2, -1, 2, 1);
    if (std::any_of(drawn.begin(), drawn.end(), [&](const QRectF& d) { return d.intersects(box); }))
      continue;
    drawn.push_back(box);
    painter.fillRect(box, QColor(20, 20, 20, 170));
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(at, l.text);
  }
  if (!in_gap.empty()) {
    QStringList names;
    for (int i = 0; i < int(in_gap.size()) && i < 6; ++i) names << in_gap[std::size_t(i)];
    if (in_gap.size() > 6) names << QStringLiteral("…");
    const QString text =
        QCoreApplication::translate("kp::ui::MarkerOverlay", "%1 of %2 markers in a gap: %3")
            .arg(in_gap.size())
            .arg(marker_count)
            .arg(names.join(QStringLiteral(", ")));
    const QPointF at(8, 8 + metrics.ascent());
    painter.fillRect(QRectF(metrics.boundingRect(text)).translated(at).adjusted(-3, -2, 3, 2),
                     QColor(20, 20, 20, 170));
    painter.setPen(QColor(255, 170, 120));
    painter.drawText(at, text);
  }
  painter.restore();
}

}  // namespace kp::ui
