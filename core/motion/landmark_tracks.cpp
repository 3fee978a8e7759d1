#include "motion/landmark_tracks.h"

namespace kp {

LandmarkTracks LandmarkTracks::from_clip(const MotionClip& clip, const BodyModel& body) {
  LandmarkTracks t;
  t.frame_count = clip.frame_count;
  for (int l = 0; l < kLandmarkCount; ++l) {
    if (!body.has(Landmark(l))) continue;
    std::vector<Eigen::Vector3f>& out = t.track[std::size_t(l)];
    out.resize(std::size_t(clip.frame_count));
    for (int f = 0; f < clip.frame_count; ++f)
      out[std::size_t(f)] = body.landmark_position(clip, f, Landmark(l));
  }
  return t;
}

LandmarkTracks LandmarkTracks::from_point_major(const float* points, int frames,
                                                const BodyModel& body) {
  LandmarkTracks t;
  t.frame_count = frames;
  for (int l = 0; l < kLandmarkCount; ++l) {
    const std::vector<int>& ids = body[Landmark(l)];
    if (ids.empty()) continue;
    std::vector<Eigen::Vector3f>& out = t.track[std::size_t(l)];
    out.assign(std::size_t(frames), Eigen::Vector3f::Zero());
    for (int id : ids) {
      const float* p = points + std::size_t(id) * std::size_t(frames) * 3;
      for (int f = 0; f < frames; ++f, p += 3)
        out[std::size_t(f)] += Eigen::Vector3f(p[0], p[1], p[2]);
    }
    const float scale = 1.0f / float(ids.size());
    for (Eigen::Vector3f& v : out) v *= scale;
  }
  return t;
}

}  // namespace kp
