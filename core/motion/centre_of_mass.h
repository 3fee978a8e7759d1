#pragma once
// Whole-body centre of mass from the body model's landmarks.
#include <vector>

#include <Eigen/Core>

#include "motion/body_model.h"
#include "motion/landmark_tracks.h"
#include "motion/motion_clip.h"

namespace kp {

// True when the body model has the joints the segment model needs (both elbows and knees).
bool has_segment_model(const BodyModel& body);

// Per frame, in the clip's coordinates; NaN where a landmark it needs is in a gap, and throughout
// for a partial body (any required landmark missing).
// With the segment model: the mass-weighted mean of 14 segment centres (de Leva 1996). Otherwise
// the sparse fallback described in centre_of_mass.cpp.
std::vector<Eigen::Vector3f> centre_of_mass(const MotionClip& clip, const BodyModel& body);
std::vector<Eigen::Vector3f> centre_of_mass(const LandmarkTracks& tracks);

}  // namespace kp
