#pragma once
// The paper's body-centred frame (section 4.1) and speeds.
#include <vector>

#include <Eigen/Core>

#include "motion/body_model.h"
#include "motion/landmark_tracks.h"
#include "motion/motion_processing.h"

namespace kp {

// Per frame: origin at the waist; x from the right to the left shoulder; z from the waist towards
// the head, made orthogonal to x; y = x cross z, which points forward for an upright body facing
// its front. (With x to the left, z up and y forward the frame is left-handed, as the paper
// defines it; speeds are lengths and do not depend on handedness.) Invalid where a landmark is in
// a gap or the shoulders coincide.
std::vector<BodyFrame> body_frames(const MotionClip& clip, const BodyModel& body);
std::vector<BodyFrame> body_frames(const LandmarkTracks& tracks);

// The landmarks body_frames reads: the waist, both shoulders and the head.
inline bool is_body_frame_landmark(Landmark l) {
  return l == Landmark::Waist || l == Landmark::LeftShoulder || l == Landmark::RightShoulder ||
         l == Landmark::Head;
}

// Speed |dp/dt| in units per second by centred differences (one-sided next to a gap or an end);
// NaN where the point or both neighbours are NaN.
std::vector<float> speed_of(const std::vector<Eigen::Vector3f>& path, double frame_rate);

}  // namespace kp
