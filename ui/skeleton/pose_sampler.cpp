#include "skeleton/pose_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

namespace kp::ui {

namespace {

const Eigen::Vector3f kMissing = Eigen::Vector3f::Constant(NAN);

// a at frame0, b at frame1: both known -> interpolated; one known -> used while it is the nearer.
Eigen::Vector3f blend(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float alpha) {
  const bool has_a = a.allFinite(), has_b = b.allFinite();
  if (has_a && has_b) return a + alpha * (b - a);
  if (has_a && alpha < 0.5f) return a;
  if (has_b && alpha >= 0.5f) return b;
  return kMissing;
}

Eigen::Vector3f mean_of(const std::vector<int>& points, const std::vector<Eigen::Vector3f>& pose) {
  if (points.empty()) return kMissing;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int p : points) sum += pose[p];  // NaN propagates: a landmark is missing with any point
  return sum / float(points.size());
}

Eigen::Vector3f landmark_at_frame(const MotionClip& clip, const std::vector<int>& points,
                                  int frame) {
  if (points.empty()) return kMissing;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int p : points) sum += clip.position(frame, p);
  return sum / float(points.size());
}

}  // namespace

FrameBlend frame_blend(const MotionClip& clip, double time_s) {
  FrameBlend b;
  if (clip.frame_count <= 0 || clip.frame_rate <= 0) return b;
  const double f = (time_s - clip.start_time_s) * clip.frame_rate;
  const int last = clip.frame_count - 1;
  if (!(f > 0.0)) return b;  // also NaN
  if (f >= last) {
    b.frame0 = b.frame1 = last;
    return b;
  }
  b.frame0 = int(f);
  b.frame1 = b.frame0 + 1;
  b.alpha = float(f - b.frame0);
  return b;
}

void sample_pose(const MotionClip& clip, const SkeletonFigure& figure, double time_s,
                 std::vector<Eigen::Vector3f>& out) {
  out.resize(std::size_t(figure.figurePointCount()));
  const int n = std::min(clip.point_count(), figure.point_count);
  if (clip.frame_count <= 0 || !clip.has_positions()) {
    std::fill(out.begin(), out.end(), kMissing);
    return;
  }
  const FrameBlend fb = frame_blend(clip, time_s);
  for (int p = 0; p < n; ++p)
    out[p] = blend(clip.position(fb.frame0, p), clip.position(fb.frame1, p), fb.alpha);
  for (int p = n; p < figure.point_count; ++p) out[p] = kMissing;
  for (int l = 0; l < kLandmarkCount; ++l)
    out[figure.point_count + l] = mean_of(figure.landmarks[l], out);
}

Eigen::Vector3f sample_series(const std::vector<Eigen::Vector3f>& per_frame, const MotionClip& clip,
                              double time_s) {
  if (per_frame.empty()) return kMissing;
  const FrameBlend fb = frame_blend(clip, time_s);
  const int last = int(per_frame.size()) - 1;
  return blend(per_frame[std::min(fb.frame0, last)], per_frame[std::min(fb.frame1, last)],
               fb.alpha);
}

void sample_trail(const MotionClip& clip, const SkeletonFigure& figure, Landmark landmark,
                  double time_s, double half_window_s, std::vector<TrailSample>& out) {
  out.clear();
  const std::vector<int>& points = figure.landmarks[int(landmark)];
  if (points.empty() || clip.frame_count <= 0 || clip.frame_rate <= 0) return;
  const double rate = clip.frame_rate;
  const int first =
      std::max(0, int(std::ceil((time_s - half_window_s - clip.start_time_s) * rate)));
  const int last = std::min(clip.frame_count - 1,
                            int(std::floor((time_s + half_window_s - clip.start_time_s) * rate)));
  const FrameBlend now = frame_blend(clip, time_s);
  const auto push_now = [&] {  // the cursor's own position, between two frames
    const Eigen::Vector3f a = landmark_at_frame(clip, points, now.frame0);
    const Eigen::Vector3f b = landmark_at_frame(clip, points, now.frame1);
    out.push_back({blend(a, b, now.alpha), 0.0f});
  };
  bool now_done = false;
  for (int f = first; f <= last; ++f) {
    const double t = clip.frame_time(f);
    if (!now_done && t > time_s) {
      push_now();
      now_done = true;
    }
    out.push_back({landmark_at_frame(clip, points, f), float(t - time_s)});
  }
  if (!now_done && first <= last) push_now();
}

std::optional<Eigen::Vector3f> pose_facing(const std::vector<Eigen::Vector3f>& pose,
                                           const SkeletonFigure& figure) {
  const std::pair<Landmark, Landmark> pairs[] = {{Landmark::LeftShoulder, Landmark::RightShoulder},
                                                 {Landmark::LeftHip, Landmark::RightHip}};
  for (auto [left, right] : pairs) {
    if (std::size_t(figure.landmarkIndex(right)) >= pose.size()) return std::nullopt;
    const Eigen::Vector3f across =
        pose[figure.landmarkIndex(left)] - pose[figure.landmarkIndex(right)];
    if (!across.allFinite()) continue;
    Eigen::Vector3f forward = across.cross(Eigen::Vector3f::UnitZ());
    forward.z() = 0.0f;
    if (forward.norm() > 1e-4f) return forward.normalized();
  }
  return std::nullopt;
}

Bounds clip_bounds(const MotionClip& clip) {
  Bounds bounds;
  const int n = clip.point_count();
  if (clip.frame_count <= 0 || n == 0 || !clip.has_positions()) return bounds;
  const int step = std::max(1, clip.frame_count / 300);
  std::array<std::vector<float>, 3> axes;
  for (int f = 0; f < clip.frame_count; f += step)
    for (int p = 0; p < n; ++p) {
      const Eigen::Vector3f x = clip.position(f, p);
      if (!x.allFinite()) continue;
      for (int a = 0; a < 3; ++a) axes[a].push_back(x(a));
    }
  if (axes[0].empty()) return bounds;
  for (int a = 0; a < 3; ++a) {
    std::vector<float>& v = axes[a];
    const std::size_t lo = v.size() / 100, hi = v.size() - 1 - v.size() / 100;
    std::nth_element(v.begin(), v.begin() + lo, v.end());
    bounds.min(a) = v[lo];
    std::nth_element(v.begin(), v.begin() + hi, v.end());
    bounds.max(a) = v[hi];
  }
  return bounds;
}

Bounds pose_bounds(const std::vector<Eigen::Vector3f>& pose) {
  Bounds bounds;
  for (const Eigen::Vector3f& p : pose) bounds.add(p);
  return bounds;
}

}  // namespace kp::ui
