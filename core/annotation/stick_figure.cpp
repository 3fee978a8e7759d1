#include "annotation/stick_figure.h"

#include <algorithm>
#include <cmath>

namespace kp {
namespace {

StickFigure::Side side_of(Landmark l) {
  const std::string_view key = landmark_key(l);
  if (key.rfind("left_", 0) == 0) return StickFigure::Side::Left;
  if (key.rfind("right_", 0) == 0) return StickFigure::Side::Right;
  return StickFigure::Side::Centre;
}

bool finite(const Eigen::Vector3f& p) {
  return p.allFinite();
}

}  // namespace

std::optional<StickFigure> stick_figure_at(const MotionClip& clip, const BodyModel& body,
                                           int frame) {
  if (frame < 0 || frame >= clip.frame_count || clip.point_count() == 0) return std::nullopt;
  const Eigen::Vector3f waist = body.landmark_position(clip, frame, Landmark::Waist);
  if (!finite(waist)) return std::nullopt;
  Eigen::Vector3f across = body.landmark_position(clip, frame, Landmark::LeftShoulder) -
                           body.landmark_position(clip, frame, Landmark::RightShoulder);
  across.z() = 0;
  if (!finite(across) || across.norm() < 1e-4f) across = Eigen::Vector3f::UnitX();
  across.normalize();

  StickFigure f;
  bool first = true;
  for (const auto& [a, b] : body.landmark_bones) {
    const Eigen::Vector3f p = body.landmark_position(clip, frame, a);
    const Eigen::Vector3f q = body.landmark_position(clip, frame, b);
    if (!finite(p) || !finite(q)) continue;  // a gap: leave the bone out
    StickFigure::Bone bone{(p - waist).dot(across), p.z() - waist.z(), (q - waist).dot(across),
                           q.z() - waist.z(), StickFigure::Side::Centre};
    const StickFigure::Side sa = side_of(a), sb = side_of(b);
    bone.side = sa == sb ? sa : StickFigure::Side::Centre;
    for (const auto& [u, v] : {std::pair{bone.u1, bone.v1}, std::pair{bone.u2, bone.v2}}) {
      f.min_u = first ? u : std::min(f.min_u, u);
      f.max_u = first ? u : std::max(f.max_u, u);
      f.min_v = first ? v : std::min(f.min_v, v);
      f.max_v = first ? v : std::max(f.max_v, v);
      first = false;
    }
    f.bones.push_back(bone);
  }
  if (f.bones.empty()) return std::nullopt;
  return f;
}

}  // namespace kp
