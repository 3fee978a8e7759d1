#include "skeleton/pose_thumbnail_painter.h"

#include <algorithm>

#include "skeleton/pose_sampler.h"
#include "skeleton/skeleton_style.h"

namespace kp::ui {

OrbitCamera thumbnail_camera(const std::vector<Eigen::Vector3f>& pose, const SkeletonFigure& figure,
                             float aspect) {
  OrbitCamera camera;
  camera.setPreset(CameraPreset::Front, pose_facing(pose, figure));
  camera.frame(pose_bounds(pose), aspect);
  return camera;
}

void paint_pose(QPainter& painter, const QRectF& rect, const std::vector<Eigen::Vector3f>& pose,
                const SkeletonFigure& figure, const OrbitCamera& camera, double opacity) {
  if (pose.size() < std::size_t(figure.figurePointCount()) || rect.width() < 2 || rect.height() < 2)
    return;
  const int w = int(rect.width()), h = int(rect.height());
  const auto at = [&](const Eigen::Vector3f& p) -> std::optional<QPointF> {
    const auto s = camera.project(p, w, h);
    if (!s) return std::nullopt;
    return QPointF(rect.left() + (*s)(0), rect.top() + (*s)(1));
  };
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setOpacity(opacity);
  painter.setClipRect(rect);

  // The floor under the feet, so that a jump or a crouch reads as one.
  Bounds b = pose_bounds(pose);
  if (!b.empty()) {
    const Eigen::Vector3f c = b.centre();
    const Eigen::Vector3f across = 0.6f * camera.screenRight();
    const auto l = at({c.x() - across.x(), c.y() - across.y(), 0.0f});
    const auto r = at({c.x() + across.x(), c.y() + across.y(), 0.0f});
    if (l && r) {
      painter.setPen(QPen(skeleton_colours::kGridAxis.toQColor(), 1.5));
      painter.drawLine(*l, *r);
    }
  }
  const qreal width = std::max(1.5, rect.height() / 60.0);
  for (const FigureSegment& s : figure.segments) {
    const auto a = at(pose[s.a]), c = at(pose[s.b]);
    if (!a || !c) continue;
    painter.setPen(QPen(side_colour(s.side).toQColor(), width, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(*a, *c);
  }
  const qreal mark = std::max(3.0, rect.height() / 22.0);
  for (Landmark l : {Landmark::Head, Landmark::LeftHand, Landmark::RightHand, Landmark::LeftFoot,
                     Landmark::RightFoot}) {
    const auto p = at(pose[figure.landmarkIndex(l)]);
    if (!p) continue;
    const BodySide side = landmark_side(l);
    const QColor colour = side_colour(side).toQColor();
    painter.setPen(QPen(colour.darker(220), 1.0));
    painter.setBrush(colour);
    const QRectF box(p->x() - mark / 2, p->y() - mark / 2, mark, mark);
    if (side == BodySide::Right)
      painter.drawRect(box);
    else
      painter.drawEllipse(
          l == Landmark::Head ? box.adjusted(-mark / 3, -mark / 3, mark / 3, mark / 3) : box);
  }
  painter.restore();
}

}  // namespace kp::ui
