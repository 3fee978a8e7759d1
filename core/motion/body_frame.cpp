#include "motion/body_frame.h"

#include <cmath>

#include <Eigen/Geometry>

namespace kp {

std::vector<BodyFrame> body_frames(const MotionClip& clip, const BodyModel& body) {
  return body_frames(LandmarkTracks::from_clip(clip, body));
}

std::vector<BodyFrame> body_frames(const LandmarkTracks& tracks) {
  std::vector<BodyFrame> frames(std::size_t(tracks.frame_count));
  for (int l = 0; l < kLandmarkCount; ++l)
    if (is_body_frame_landmark(Landmark(l)) && !tracks.has(Landmark(l))) return frames;
  for (int f = 0; f < tracks.frame_count; ++f) {
    const Eigen::Vector3f& waist = tracks[Landmark::Waist][std::size_t(f)];
    const Eigen::Vector3f& left = tracks[Landmark::LeftShoulder][std::size_t(f)];
    const Eigen::Vector3f& right = tracks[Landmark::RightShoulder][std::size_t(f)];
    const Eigen::Vector3f& head = tracks[Landmark::Head][std::size_t(f)];
    Eigen::Vector3f x = left - right;
    Eigen::Vector3f z = head - waist;
    if (!x.allFinite() || !z.allFinite() || !waist.allFinite()) continue;
    const float xn = x.norm();
    if (xn < 1e-6f) continue;
    x /= xn;
    z -= z.dot(x) * x;
    const float zn = z.norm();
    if (zn < 1e-6f) continue;
    z /= zn;
    BodyFrame& b = frames[std::size_t(f)];
    b.origin = waist;
    b.axes.col(0) = x;
    b.axes.col(1) = x.cross(z);
    b.axes.col(2) = z;
  }
  return frames;
}

std::vector<float> speed_of(const std::vector<Eigen::Vector3f>& path, double frame_rate) {
  const int n = int(path.size());
  std::vector<float> speed(path.size(), NAN);
  const float rate = float(frame_rate);
  auto ok = [&](int i) { return i >= 0 && i < n && !std::isnan(path[std::size_t(i)].x()); };
  for (int i = 0; i < n; ++i) {
    if (!ok(i)) continue;
    const bool before = ok(i - 1), after = ok(i + 1);
    if (before && after)
      speed[std::size_t(i)] =
          (path[std::size_t(i + 1)] - path[std::size_t(i - 1)]).norm() * rate * 0.5f;
    else if (after)
      speed[std::size_t(i)] = (path[std::size_t(i + 1)] - path[std::size_t(i)]).norm() * rate;
    else if (before)
      speed[std::size_t(i)] = (path[std::size_t(i)] - path[std::size_t(i - 1)]).norm() * rate;
  }
  return speed;
}

}  // namespace kp
