#include "skeleton/skeleton_scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "skeleton/skeleton_style.h"

namespace kp::ui {

namespace {

constexpr float kMarkerSize = 9.0f;
constexpr float kJointSize = 7.0f;
constexpr float kLabelSize = 20.0f;
constexpr float kComSize = 16.0f;
constexpr float kLabelOffset = 14.0f;

SceneVertex vertex(const Eigen::Vector3f& p, Rgba c, float size = 0,
                   PointShape shape = PointShape::Disc, float ox = 0, float oy = 0) {
  return {p.x(), p.y(), p.z(), c.r, c.g, c.b, c.a, size, float(int(shape)), ox, oy, 0.0f};
}

PointShape marker_shape(BodySide side) {
  return side == BodySide::Right ? PointShape::Square : PointShape::Disc;
}

}  // namespace

void SkeletonScene::setClip(std::shared_ptr<const MotionClip> clip, const BodyModel& body) {
  clip_ = std::move(clip);
  figure_ = clip_ ? SkeletonFigure::build(*clip_, body) : SkeletonFigure{};
  bounds_ = clip_ ? clip_bounds(*clip_) : Bounds{};
  com_.clear();
  pose_time_ = NAN;
}

void SkeletonScene::setCentreOfMass(std::vector<Eigen::Vector3f> com) {
  com_ = std::move(com);
}

const std::vector<Eigen::Vector3f>& SkeletonScene::poseAt(double time_s) {
  if (!clip_) {
    pose_.clear();
  } else if (time_s != pose_time_) {
    sample_pose(*clip_, figure_, time_s, pose_);
    pose_time_ = time_s;
  }
  return pose_;
}

std::optional<Eigen::Vector3f> SkeletonScene::facingAt(double time_s) {
  if (!clip_) return std::nullopt;
  return pose_facing(poseAt(time_s), figure_);
}

void SkeletonScene::build(double time_s, FrameGeometry& out) {
  out.vertices.clear();
  out.markers = out.labels = out.bones = out.trails = out.com_drop = {};
  if (!clip_) return;
  const std::vector<Eigen::Vector3f>& pose = poseAt(time_s);
  std::vector<SceneVertex>& v = out.vertices;
  const auto begin = [&v] { return int(v.size()); };

  // Markers (or joints): every clip point that is known now.
  out.markers.first = begin();
  const float size = figure_.from_hierarchy ? kJointSize : kMarkerSize;
  for (int p = 0; p < figure_.point_count; ++p)
    if (pose[p].allFinite() && !figure_.hidden[p])
      v.push_back(
          vertex(pose[p], side_colour(figure_.side[p]), size, marker_shape(figure_.side[p])));
  if (!com_.empty()) {
    const Eigen::Vector3f com = sample_series(com_, *clip_, time_s);
    if (com.allFinite()) {
      v.push_back(vertex(com, skeleton_colours::kCentreOfMass, kComSize, PointShape::Diamond));
      v.push_back(vertex({com.x(), com.y(), 0.0f}, skeleton_colours::kCentreOfMass, kComSize,
                         PointShape::Ring));
    }
  }
  out.markers.count = begin() - out.markers.first;

  // L and R beside the hands and feet, up and outwards so they do not cover the marker.
  out.labels.first = begin();
  const std::pair<Landmark, PointShape> labelled[] = {{Landmark::LeftHand, PointShape::GlyphL},
                                                      {Landmark::RightHand, PointShape::GlyphR},
                                                      {Landmark::LeftFoot, PointShape::GlyphL},
                                                      {Landmark::RightFoot, PointShape::GlyphR}};
  for (auto [landmark, glyph] : labelled) {
    const Eigen::Vector3f& p = pose[figure_.landmarkIndex(landmark)];
    if (!p.allFinite()) continue;
    const float ox = glyph == PointShape::GlyphL ? kLabelOffset : -kLabelOffset;
    v.push_back(
        vertex(p, side_colour(landmark_side(landmark)), kLabelSize, glyph, ox, kLabelOffset));
  }
  out.labels.count = begin() - out.labels.first;

  out.bones.first = begin();
  for (const FigureSegment& s : figure_.segments) {
    if (!pose[s.a].allFinite() || !pose[s.b].allFinite()) continue;
    v.push_back(vertex(pose[s.a], side_colour(s.side)));
    v.push_back(vertex(pose[s.b], side_colour(s.side)));
  }
  out.bones.count = begin() - out.bones.first;

  // Trails fade with distance from the cursor; the future is fainter than the past.
  out.trails.first = begin();
  for (Landmark l :
       {Landmark::LeftHand, Landmark::RightHand, Landmark::LeftFoot, Landmark::RightFoot}) {
    sample_trail(*clip_, figure_, l, time_s, kTrailHalfWindow, trail_);
    Rgba c = side_colour(landmark_side(l));
    for (std::size_t i = 1; i < trail_.size(); ++i) {
      const TrailSample &a = trail_[i - 1], &b = trail_[i];
      if (!a.position.allFinite() || !b.position.allFinite()) continue;
      for (const TrailSample* s : {&a, &b}) {
        const float fade = 1.0f - std::min(1.0f, std::abs(s->dt) / float(kTrailHalfWindow));
        c.a = (s->dt <= 0 ? 0.9f : 0.45f) * fade;
        v.push_back(vertex(s->position, c));
      }
    }
  }
  out.trails.count = begin() - out.trails.first;

  out.com_drop.first = begin();
  if (out.markers.count > 0 && !com_.empty()) {
    const Eigen::Vector3f com = sample_series(com_, *clip_, time_s);
    if (com.allFinite()) {
      Rgba c = skeleton_colours::kCentreOfMass;
      c.a = 0.6f;
      v.push_back(vertex(com, c));
      v.push_back(vertex({com.x(), com.y(), 0.0f}, c));
    }
  }
  out.com_drop.count = begin() - out.com_drop.first;
}

std::vector<SceneVertex> SkeletonScene::floorGrid() const {
  // Centred under the dancer's space, on whole metres so that the lines stay put between clips.
  Eigen::Vector3f centre = bounds_.empty() ? Eigen::Vector3f::Zero() : bounds_.centre();
  const float half = std::clamp(std::ceil(bounds_.radius() + 1.5f), 3.0f, 50.0f);
  const float cx = std::round(centre.x()), cy = std::round(centre.y());
  std::vector<SceneVertex> grid;
  const int lines = int(2.0f * half / 0.5f);
  for (int i = 0; i <= lines; ++i) {
    const float d = -half + 0.5f * float(i);
    const Rgba c = std::abs(d) < 1e-4f ? skeleton_colours::kGridAxis : skeleton_colours::kGrid;
    grid.push_back(vertex({cx + d, cy - half, 0.0f}, c));
    grid.push_back(vertex({cx + d, cy + half, 0.0f}, c));
    grid.push_back(vertex({cx - half, cy + d, 0.0f}, c));
    grid.push_back(vertex({cx + half, cy + d, 0.0f}, c));
  }
  return grid;
}

}  // namespace kp::ui
