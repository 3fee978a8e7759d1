#pragma once
// The body model's landmarks as trajectories (one position per frame), computed once so that the
// centre of mass, the body frame and the speeds do not average marker groups again and again.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "motion/body_model.h"
#include "motion/motion_clip.h"

namespace kp {

struct LandmarkTracks {
  int frame_count = 0;
  // Empty for a landmark the body model does not have; NaN where one of its points is a gap.
  std::array<std::vector<Eigen::Vector3f>, kLandmarkCount> track;

  const std::vector<Eigen::Vector3f>& operator[](Landmark l) const { return track[std::size_t(l)]; }
  bool has(Landmark l) const { return !track[std::size_t(l)].empty(); }

  static LandmarkTracks from_clip(const MotionClip& clip, const BodyModel& body);
  // From point-major data: points[(point * frames + frame) * 3 + axis].
  static LandmarkTracks from_point_major(const float* points, int frames, const BodyModel& body);
};

}  // namespace kp
