#pragma once
// Hand-made clips with known poses for the skeleton tests: a T-pose as a joint hierarchy (with
// meaningless joint names, so the sides must come from the hierarchy) and as a marker set with
// Vicon-style names. The dancer faces -Y by default, so their left hand is at +X.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "motion/body_model.h"
#include "motion/motion_clip.h"

namespace kp::test {

struct TestDancer {
  std::shared_ptr<MotionClip> clip;
  BodyModel body;
};

struct TPoseJoint {
  const char* role;
  int parent;
  Eigen::Vector3f position;
};

inline const std::vector<TPoseJoint>& t_pose_joints() {
  static const std::vector<TPoseJoint> joints = {
      {"hips", -1, {0.0f, 0.0f, 1.0f}},       {"spine", 0, {0.0f, 0.0f, 1.3f}},
      {"neck", 1, {0.0f, 0.0f, 1.5f}},        {"head", 2, {0.0f, 0.0f, 1.7f}},
      {"l_shoulder", 1, {0.2f, 0.0f, 1.45f}}, {"l_elbow", 4, {0.5f, 0.0f, 1.45f}},
      {"l_hand", 5, {0.8f, 0.0f, 1.45f}},     {"r_shoulder", 1, {-0.2f, 0.0f, 1.45f}},
      {"r_elbow", 7, {-0.5f, 0.0f, 1.45f}},   {"r_hand", 8, {-0.8f, 0.0f, 1.45f}},
      {"l_hip", 0, {0.1f, 0.0f, 0.95f}},      {"l_knee", 10, {0.1f, 0.0f, 0.5f}},
      {"l_foot", 11, {0.1f, 0.0f, 0.05f}},    {"r_hip", 0, {-0.1f, 0.0f, 0.95f}},
      {"r_knee", 13, {-0.1f, 0.0f, 0.5f}},    {"r_foot", 14, {-0.1f, 0.0f, 0.05f}},
  };
  return joints;
}

// Joint indices of t_pose_joints() per landmark.
inline BodyModel t_pose_body(bool with_bones) {
  BodyModel body;
  const std::pair<Landmark, int> map[] = {
      {Landmark::LeftHand, 6},      {Landmark::RightHand, 9},  {Landmark::LeftFoot, 12},
      {Landmark::RightFoot, 15},    {Landmark::Waist, 0},      {Landmark::LeftShoulder, 4},
      {Landmark::RightShoulder, 7}, {Landmark::Head, 3},       {Landmark::LeftElbow, 5},
      {Landmark::RightElbow, 8},    {Landmark::LeftHip, 10},   {Landmark::RightHip, 13},
      {Landmark::LeftKnee, 11},     {Landmark::RightKnee, 14}, {Landmark::Neck, 2}};
  for (auto [l, j] : map) body.points[int(l)] = {j};
  if (with_bones) {
    body.landmark_bones = {{Landmark::Head, Landmark::Neck},
                           {Landmark::LeftShoulder, Landmark::RightShoulder},
                           {Landmark::LeftShoulder, Landmark::LeftElbow},
                           {Landmark::LeftElbow, Landmark::LeftHand},
                           {Landmark::RightShoulder, Landmark::RightElbow},
                           {Landmark::RightElbow, Landmark::RightHand},
                           {Landmark::Waist, Landmark::LeftHip},
                           {Landmark::Waist, Landmark::RightHip},
                           {Landmark::LeftHip, Landmark::LeftKnee},
                           {Landmark::LeftKnee, Landmark::LeftFoot},
                           {Landmark::RightHip, Landmark::RightKnee},
                           {Landmark::RightKnee, Landmark::RightFoot},
                           {Landmark::Neck, Landmark::Waist}};
  }
  return body;
}

// A still T-pose: frames x joints, turned by `turn` radians about +Z and moved by `offset`.
// hierarchy = true: joints with parents and names "j0".."j15"; false: a marker set with
// Vicon-like names ("LFIN", "RFIN", ...) and no parents.
inline TestDancer t_pose(bool hierarchy, int frames = 11, double rate = 10.0, float turn = 0.0f,
                         Eigen::Vector3f offset = Eigen::Vector3f::Zero()) {
  TestDancer d;
  d.clip = std::make_shared<MotionClip>();
  MotionClip& c = *d.clip;
  c.frame_rate = rate;
  c.frame_count = frames;
  const auto& joints = t_pose_joints();
  static const char* const kMarkerNames[] = {"SACR", "T10",  "C7",   "HEAD", "LSHO", "LELB",
                                             "LFIN", "RSHO", "RELB", "RFIN", "LASI", "LKNE",
                                             "LTOE", "RASI", "RKNE", "RTOE"};
  for (std::size_t j = 0; j < joints.size(); ++j) {
    char joint_name[24];  // not "j" + std::to_string(j): GCC 12 warns falsely (-Wrestrict) on it
    std::snprintf(joint_name, sizeof joint_name, "j%zu", j);
    c.point_names.emplace_back(hierarchy ? joint_name : kMarkerNames[j]);
    if (hierarchy) c.parent.push_back(joints[j].parent);
  }
  const Eigen::Matrix3f r = Eigen::AngleAxisf(turn, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  for (int f = 0; f < frames; ++f)
    for (const TPoseJoint& j : joints) {
      const Eigen::Vector3f p = r * j.position + offset;
      c.xyz.insert(c.xyz.end(), {p.x(), p.y(), p.z()});
    }
  d.body = t_pose_body(!hierarchy);
  return d;
}

}  // namespace kp::test
