#pragma once
// Sampling a clip at a time, never at a UI frame counter (docs/architecture.md: the skeleton
// samples the motion at the cursor's time): linear interpolation between the two frames around the
// time. Outputs go into caller-owned vectors that are reused, so drawing a frame allocates nothing.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "motion/motion_clip.h"
#include "skeleton/orbit_camera.h"
#include "skeleton/skeleton_figure.h"

namespace kp::ui {

// The two frames around a time and the weight of the second; times outside the clip clamp to
// its first or last frame.
struct FrameBlend {
  int frame0 = 0, frame1 = 0;
  float alpha = 0.0f;
};
FrameBlend frame_blend(const MotionClip& clip, double time_s);

// Every figure point (clip points, then landmarks) at time_s; NaN where the point is in a gap.
// A point missing on one side of the time is taken from the other frame only while that frame
// is the nearer one, so a gap shows as a gap rather than as a frozen marker.
void sample_pose(const MotionClip& clip, const SkeletonFigure& figure, double time_s,
                 std::vector<Eigen::Vector3f>& out);

// One point of a per-frame series (e.g. the centre of mass) at time_s, same rules.
Eigen::Vector3f sample_series(const std::vector<Eigen::Vector3f>& per_frame, const MotionClip& clip,
                              double time_s);

struct TrailSample {
  Eigen::Vector3f position;
  float dt = 0.0f;  // seconds from the cursor (negative = past)
};
// A landmark's path over [time_s - half_window_s, time_s + half_window_s]: every frame inside,
// plus the exact position at time_s. Reuses out.
void sample_trail(const MotionClip& clip, const SkeletonFigure& figure, Landmark landmark,
                  double time_s, double half_window_s, std::vector<TrailSample>& out);

// Which way the dancer faces in a pose: horizontal, unit, (left - right shoulder) x up (hips
// when the shoulders are missing). Nothing when neither pair is known.
std::optional<Eigen::Vector3f> pose_facing(const std::vector<Eigen::Vector3f>& pose,
                                           const SkeletonFigure& figure);

// The space the dancer uses over the whole clip, robust to a few stray (ghost) markers: the 1st to
// 99th percentile of every axis over a few hundred evenly spaced frames.
Bounds clip_bounds(const MotionClip& clip);

// The box around one pose's points.
Bounds pose_bounds(const std::vector<Eigen::Vector3f>& pose);

}  // namespace kp::ui
