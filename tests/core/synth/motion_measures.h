#pragma once
// Measurements the synthesizer's tests make on a generated joint clip, independently of the
// generator's own bookkeeping: the paper's body-centred frame (origin at the waist, x from the
// right to the left shoulder, z towards the head), part speeds by central differences, and a
// centre of mass from segment midpoints.
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "motion/motion_clip.h"

namespace kp::synth::test {

inline Eigen::Vector3d point(const MotionClip& clip, int frame, const std::string& name) {
  const int p = clip.find_point(name);
  return clip.position(frame, p).cast<double>();
}

inline Eigen::Vector3d in_body_frame(const MotionClip& joints, int frame, const std::string& name) {
  const Eigen::Vector3d origin = point(joints, frame, "Hips");
  const Eigen::Vector3d x =
      (point(joints, frame, "LeftArm") - point(joints, frame, "RightArm")).normalized();
  Eigen::Vector3d z = point(joints, frame, "Neck") - origin;
  z = (z - z.dot(x) * x).normalized();
  const Eigen::Vector3d y = z.cross(x);
  const Eigen::Vector3d d = point(joints, frame, name) - origin;
  return {d.dot(x), d.dot(y), d.dot(z)};
}

inline int frame_at(const MotionClip& clip, double t) {
  const int f = int(std::lround((t - clip.start_time_s) * clip.frame_rate));
  return std::clamp(f, 1, clip.frame_count - 2);
}

// Hand speed in the body frame, m/s.
inline double body_speed(const MotionClip& joints, double t, const std::string& name) {
  const int f = frame_at(joints, t);
  return (in_body_frame(joints, f + 1, name) - in_body_frame(joints, f - 1, name)).norm() *
         joints.frame_rate / 2;
}

inline double world_speed(const MotionClip& clip, double t, const std::string& name) {
  const int f = frame_at(clip, t);
  return (point(clip, f + 1, name) - point(clip, f - 1, name)).norm() * clip.frame_rate / 2;
}

// Centre of mass: segment midpoints weighted by de Leva's (1996) mass fractions (rounded).
inline Eigen::Vector3d centre_of_mass(const MotionClip& j, int f) {
  const auto mid = [&](const char* a, const char* b) -> Eigen::Vector3d {
    return 0.5 * (point(j, f, a) + point(j, f, b));
  };
  Eigen::Vector3d c = 0.43 * mid("Hips", "Neck") + 0.07 * mid("Neck", "Head");
  for (const char* side : {"Left", "Right"}) {
    const std::string s = side;
    const auto n = [&](const char* part) { return s + part; };
    c += 0.026 * mid(n("Arm").c_str(), n("ForeArm").c_str());
    c += 0.020 * mid(n("ForeArm").c_str(), n("Hand").c_str());
    c += 0.148 * mid(n("UpLeg").c_str(), n("Leg").c_str());
    c += 0.048 * mid(n("Leg").c_str(), n("Foot").c_str());
    c += 0.013 * mid(n("Foot").c_str(), n("ToeBase").c_str());
  }
  return c;
}

inline double com_speed(const MotionClip& joints, double t) {
  const int f = frame_at(joints, t);
  return (centre_of_mass(joints, f + 1) - centre_of_mass(joints, f - 1)).norm() *
         joints.frame_rate / 2;
}

}  // namespace kp::synth::test
