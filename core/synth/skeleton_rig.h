#pragma once
// The synthetic dancer's body: a 21-joint skeleton (CMU/Mixamo-style names), the few numbers a
// dancer controls (pelvis, heading, wrist and ankle targets), analytic two-bone inverse
// kinematics for arms and legs, the 39 markers of Vicon's Plug-in Gait full-body set placed on
// the bones, and the BVH hierarchy of the same skeleton. World: metres, Z-up, the dancer facing +y
// at heading 0, left = +x (the paper's body-centred frame at heading 0).
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motion/bvh_document.h"

namespace kp::synth {

enum class RigJoint : int {
  Hips = 0,
  LeftUpLeg,
  LeftLeg,
  LeftFoot,
  LeftToeBase,
  RightUpLeg,
  RightLeg,
  RightFoot,
  RightToeBase,
  Spine,
  Spine1,
  Neck,
  Head,
  LeftShoulder,
  LeftArm,
  LeftForeArm,
  LeftHand,
  RightShoulder,
  RightArm,
  RightForeArm,
  RightHand,
};
inline constexpr int kRigJointCount = 21;
inline constexpr int kPlugInGaitMarkerCount = 39;

enum class Side : int { Left = 0, Right = 1 };

// What the choreography controls at one instant.
struct RigPose {
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();  // Hips joint, world
  double heading = 0.0;  // rad about +z; the pelvis and the (rigid) torso turn together
  // Wrist targets in the body frame (x left, y forward, z up) relative to the Hips joint.
  std::array<Eigen::Vector3d, 2> wrist{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> ankle{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // world
  std::array<double, 2> foot_heading{0.0, 0.0};  // rad about +z (feet stay flat)
};

// Global joint positions and orientations (rotation from the rest pose to the posed bone).
struct RigFrame {
  std::array<Eigen::Vector3d, kRigJointCount> position;
  std::array<Eigen::Matrix3d, kRigJointCount> rotation;
  // Limb frames used to place markers: bone axis a, flexion axis n (per upper limb segment).
  std::array<Eigen::Matrix3d, 4> arm_frames;  // left upper, left fore, right upper, right fore
  std::array<Eigen::Matrix3d, 4> leg_frames;  // left thigh, left shank, right thigh, right shank
  int unreachable_targets = 0;  // targets beyond a limb's reach (clamped; the plan avoids them)

  const Eigen::Vector3d& at(RigJoint j) const { return position[int(j)]; }
};

// Scales of a dancer's body against the default one (about 1.65 m tall): the legs (and the
// ankle height and hip depth), the arms, and the torso, neck and shoulders.
struct BodyProportions {
  double legs = 1.0, arms = 1.0, torso = 1.0;
};

class SkeletonRig {
public:
  SkeletonRig();
  explicit SkeletonRig(const BodyProportions& proportions);

  static const std::array<const char*, kRigJointCount>& joint_names();
  static const std::array<const char*, kPlugInGaitMarkerCount>& marker_names();
  int parent(RigJoint j) const { return parent_[int(j)]; }
  const Eigen::Vector3d& rest_offset(RigJoint j) const { return offset_[int(j)]; }

  // Fixed points of the rigid torso, relative to the Hips joint in the body frame.
  Eigen::Vector3d shoulder_in_body(Side side) const;  // the upper arm joint (LeftArm)
  Eigen::Vector3d hip_in_body(Side side) const;       // the thigh joint (LeftUpLeg)
  double arm_reach() const { return upper_arm_ + forearm_; }
  double leg_reach() const { return thigh_ + shank_; }
  double ankle_height() const { return ankle_height_; }  // ankle joint above the floor, flat foot
  double standing_hip_height() const;                    // Hips joint height with straight legs
  const BodyProportions& proportions() const { return proportions_; }

  RigFrame solve(const RigPose& pose) const;

  // Marker positions (39 x xyz) of a solved frame, in marker_names() order.
  void place_markers(const RigFrame& frame, const RigPose& pose, float* xyz) const;

  // The centre of mass of a frame from segment masses (de Leva 1996, "Adjustments to
  // Zatsiorsky-Seluyanov's segment inertia parameters", J. Biomech. 29(9), female table).
  Eigen::Vector3d centre_of_mass(const RigFrame& frame) const;

  // BVH of this skeleton (Y-up, centimetres; root Xposition Yposition Zposition Zrotation
  // Xrotation Yrotation, joints Zrotation Xrotation Yrotation), without frames.
  BvhDocument bvh_hierarchy(double frame_rate) const;
  // Appends one frame's channel values; each angle is unwrapped against the document's previous
  // frame so that Euler angles stay continuous instead of jumping at +-180 degrees.
  void append_bvh_frame(const RigFrame& frame, BvhDocument& doc) const;

private:
  std::array<int, kRigJointCount> parent_;
  std::array<Eigen::Vector3d, kRigJointCount> offset_;
  double thigh_ = 0.42, shank_ = 0.41, upper_arm_ = 0.29, forearm_ = 0.25;
  double ankle_height_ = 0.08;
  BodyProportions proportions_;
};

}  // namespace kp::synth
