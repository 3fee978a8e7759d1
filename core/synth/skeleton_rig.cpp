#include "synth/skeleton_rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace kp::synth {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr int J(RigJoint j) {
  return int(j);
}

Matrix3d heading_rotation(double heading) {
  return Eigen::AngleAxisd(heading, Vector3d::UnitZ()).toRotationMatrix();
}

Matrix3d frame_of(const Vector3d& a, const Vector3d& b) {
  Matrix3d f;
  f.col(0) = a;
  f.col(1) = b;
  f.col(2) = a.cross(b);
  return f;
}

// Rest frames (bone axis, flexion axis) of the limbs in the T-pose: arms along +-x, legs down.
const Matrix3d& rest_frame(int limb) {  // 0 left arm, 1 right arm, 2 leg
  static const std::array<Matrix3d, 3> frames = {frame_of(Vector3d::UnitX(), -Vector3d::UnitZ()),
                                                 frame_of(-Vector3d::UnitX(), Vector3d::UnitZ()),
                                                 frame_of(-Vector3d::UnitZ(), Vector3d::UnitX())};
  return frames[limb];
}

struct LimbSolution {
  Vector3d middle, end;
  Matrix3d upper, lower;  // (bone axis, flexion axis, their cross product) as columns
  bool clamped = false;
};

// Two-bone inverse kinematics by the law of cosines; the middle joint (elbow, knee) bends
// towards `pole`.
LimbSolution solve_limb(const Vector3d& root, const Vector3d& target, double l1, double l2,
                        const Vector3d& pole, const Vector3d& fallback_pole) {
  LimbSolution s;
  Vector3d d = target - root;
  double dist = d.norm();
  const Vector3d u = dist > 1e-9 ? Vector3d(d / dist) : Vector3d(-Vector3d::UnitZ());
  const double max_d = (l1 + l2) * 0.9995, min_d = std::abs(l1 - l2) + 1e-3;
  s.clamped = dist > max_d;
  dist = std::clamp(dist, min_d, max_d);
  Vector3d p = pole - pole.dot(u) * u;
  if (p.norm() < 0.2) {  // target almost along the pole: lean towards the fallback, smoothly
    const Vector3d q = fallback_pole - fallback_pole.dot(u) * u;
    p += q * (0.2 - p.norm()) / 0.2;
  }
  p.normalize();
  const double cos_a = std::clamp((l1 * l1 + dist * dist - l2 * l2) / (2.0 * l1 * dist), -1.0, 1.0);
  const double sin_a = std::sqrt(1.0 - cos_a * cos_a);
  s.middle = root + l1 * (cos_a * u + sin_a * p);
  s.end = root + dist * u;
  const Vector3d n = u.cross(p).normalized();
  s.upper = frame_of((s.middle - root) / l1, n);
  s.lower = frame_of((s.end - s.middle) / l2, n);
  return s;
}

// Z-up metres to BVH's Y-up centimetres: (x, y, z) -> (x, z, -y).
const Matrix3d& to_bvh_axes() {
  static const Matrix3d c = (Matrix3d() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();
  return c;
}

// R = Rz(a) Rx(b) Ry(c): the ZXY order of the channels, in degrees.
Vector3d zxy_degrees(const Matrix3d& r) {
  const double b = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
  const double c = std::atan2(-r(2, 0), r(2, 2));
  const double a = std::atan2(-r(0, 1), r(1, 1));
  return Vector3d(a, b, c) * (180.0 / std::numbers::pi);
}

double unwrap_degrees(double value, double previous) {
  return value + 360.0 * std::round((previous - value) / 360.0);
}

}  // namespace

const std::array<const char*, kRigJointCount>& SkeletonRig::joint_names() {
  static const std::array<const char*, kRigJointCount> names = {
      "Hips",     "LeftUpLeg",    "LeftLeg",      "LeftFoot",    "LeftToeBase", "RightUpLeg",
      "RightLeg", "RightFoot",    "RightToeBase", "Spine",       "Spine1",      "Neck",
      "Head",     "LeftShoulder", "LeftArm",      "LeftForeArm", "LeftHand",    "RightShoulder",
      "RightArm", "RightForeArm", "RightHand"};
  return names;
}

const std::array<const char*, kPlugInGaitMarkerCount>& SkeletonRig::marker_names() {
  static const std::array<const char*, kPlugInGaitMarkerCount> names = {
      "LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN", "RBAK", "LSHO",
      "LUPA", "LELB", "LFRM", "LWRA", "LWRB", "LFIN", "RSHO", "RUPA", "RELB", "RFRM",
      "RWRA", "RWRB", "RFIN", "LASI", "RASI", "LPSI", "RPSI", "LTHI", "LKNE", "LTIB",
      "LANK", "LHEE", "LTOE", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE"};
  return names;
}

SkeletonRig::SkeletonRig() : SkeletonRig(BodyProportions{}) {}

SkeletonRig::SkeletonRig(const BodyProportions& body) : proportions_(body) {
  // A dancer about 1.65 m tall (at scale 1); lengths in metres.
  const double leg = body.legs, arm = body.arms, torso = body.torso;
  thigh_ *= leg;
  shank_ *= leg;
  ankle_height_ *= leg;
  upper_arm_ *= arm;
  forearm_ *= arm;
  const auto set = [&](RigJoint j, RigJoint p, Vector3d o) {
    parent_[J(j)] = J(p);
    offset_[J(j)] = o;
  };
  parent_[J(RigJoint::Hips)] = -1;
  offset_[J(RigJoint::Hips)] = Vector3d::Zero();
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const int k = side * 4;
    set(RigJoint(J(RigJoint::LeftUpLeg) + k), RigJoint::Hips, {0.09 * s * torso, 0.0, -0.07 * leg});
    set(RigJoint(J(RigJoint::LeftLeg) + k), RigJoint(J(RigJoint::LeftUpLeg) + k), {0, 0, -thigh_});
    set(RigJoint(J(RigJoint::LeftFoot) + k), RigJoint(J(RigJoint::LeftLeg) + k), {0, 0, -shank_});
    set(RigJoint(J(RigJoint::LeftToeBase) + k), RigJoint(J(RigJoint::LeftFoot) + k),
        {0, 0.13 * leg, -0.06 * leg});
    set(RigJoint(J(RigJoint::LeftShoulder) + k), RigJoint::Spine1,
        {0.03 * s * torso, 0.0, 0.17 * torso});
    set(RigJoint(J(RigJoint::LeftArm) + k), RigJoint(J(RigJoint::LeftShoulder) + k),
        {0.15 * s * torso, 0, 0});
    set(RigJoint(J(RigJoint::LeftForeArm) + k), RigJoint(J(RigJoint::LeftArm) + k),
        {upper_arm_ * s, 0, 0});
    set(RigJoint(J(RigJoint::LeftHand) + k), RigJoint(J(RigJoint::LeftForeArm) + k),
        {forearm_ * s, 0, 0});
  }
  set(RigJoint::Spine, RigJoint::Hips, {0, 0, 0.10 * torso});
  set(RigJoint::Spine1, RigJoint::Spine, {0, 0, 0.16 * torso});
  set(RigJoint::Neck, RigJoint::Spine1, {0, 0, 0.22 * torso});
  set(RigJoint::Head, RigJoint::Neck, {0, 0, 0.09 * torso});
}

Vector3d SkeletonRig::shoulder_in_body(Side side) const {
  const int k = int(side) * 4;
  return offset_[J(RigJoint::Spine)] + offset_[J(RigJoint::Spine1)] +
         offset_[J(RigJoint::LeftShoulder) + k] + offset_[J(RigJoint::LeftArm) + k];
}

Vector3d SkeletonRig::hip_in_body(Side side) const {
  return offset_[J(RigJoint::LeftUpLeg) + int(side) * 4];
}

double SkeletonRig::standing_hip_height() const {
  return ankle_height_ + thigh_ + shank_ - offset_[J(RigJoint::LeftUpLeg)].z();
}

RigFrame SkeletonRig::solve(const RigPose& pose) const {
  RigFrame f;
  const Matrix3d torso = heading_rotation(pose.heading);
  f.position[J(RigJoint::Hips)] = pose.pelvis;
  for (RigJoint j :
       {RigJoint::Hips, RigJoint::Spine, RigJoint::Spine1, RigJoint::Neck, RigJoint::Head,
        RigJoint::LeftShoulder, RigJoint::RightShoulder, RigJoint::LeftArm, RigJoint::RightArm,
        RigJoint::LeftUpLeg, RigJoint::RightUpLeg}) {
    if (j != RigJoint::Hips) f.position[J(j)] = f.position[parent_[J(j)]] + torso * offset_[J(j)];
    f.rotation[J(j)] = torso;
  }
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const int k = side * 4;
    // Arm: the elbow points outwards, back and down.
    const Vector3d shoulder = f.position[J(RigJoint::LeftArm) + k];
    const Vector3d wrist = pose.pelvis + torso * pose.wrist[side];
    const LimbSolution arm =
        solve_limb(shoulder, wrist, upper_arm_, forearm_, torso * Vector3d(0.5 * s, -0.4, -0.75),
                   torso * Vector3d(0.0, -1.0, 0.0));
    f.unreachable_targets += arm.clamped;
    f.position[J(RigJoint::LeftForeArm) + k] = arm.middle;
    f.position[J(RigJoint::LeftHand) + k] = arm.end;
    f.rotation[J(RigJoint::LeftArm) + k] = arm.upper * rest_frame(side).transpose();
    f.rotation[J(RigJoint::LeftForeArm) + k] = arm.lower * rest_frame(side).transpose();
    f.rotation[J(RigJoint::LeftHand) + k] = f.rotation[J(RigJoint::LeftForeArm) + k];
    f.arm_frames[side * 2] = arm.upper;
    f.arm_frames[side * 2 + 1] = arm.lower;
    // Leg: the knee points where the foot points (slightly outwards).
    const Matrix3d foot = heading_rotation(pose.foot_heading[side]);
    const Vector3d hip = f.position[J(RigJoint::LeftUpLeg) + k];
    const LimbSolution leg =
        solve_limb(hip, pose.ankle[side], thigh_, shank_, foot * Vector3d(0.15 * s, 1.0, 0.0),
                   torso * Vector3d(0.0, 1.0, 0.0));
    f.unreachable_targets += leg.clamped;
    f.position[J(RigJoint::LeftLeg) + k] = leg.middle;
    f.position[J(RigJoint::LeftFoot) + k] = leg.end;
    f.rotation[J(RigJoint::LeftUpLeg) + k] = leg.upper * rest_frame(2).transpose();
    f.rotation[J(RigJoint::LeftLeg) + k] = leg.lower * rest_frame(2).transpose();
    f.rotation[J(RigJoint::LeftFoot) + k] = foot;
    f.rotation[J(RigJoint::LeftToeBase) + k] = foot;
    f.position[J(RigJoint::LeftToeBase) + k] =
        leg.end + foot * offset_[J(RigJoint::LeftToeBase) + k];
    f.leg_frames[side * 2] = leg.upper;
    f.leg_frames[side * 2 + 1] = leg.lower;
  }
  return f;
}

void SkeletonRig::place_markers(const RigFrame& f, const RigPose& pose, float* xyz) const {
  const Matrix3d torso = heading_rotation(pose.heading);
  int m = 0;
  const auto put = [&](const Vector3d& p) {
    xyz[m * 3 + 0] = float(p.x());
    xyz[m * 3 + 1] = float(p.y());
    xyz[m * 3 + 2] = float(p.z());
    ++m;
  };
  const auto body = [&](RigJoint j, double x, double y, double z) {
    put(f.at(j) + torso * Vector3d(x, y, z));
  };
  body(RigJoint::Head, 0.07, 0.09, 0.08);      // LFHD
  body(RigJoint::Head, -0.07, 0.09, 0.08);     // RFHD
  body(RigJoint::Head, 0.07, -0.08, 0.10);     // LBHD
  body(RigJoint::Head, -0.07, -0.08, 0.10);    // RBHD
  body(RigJoint::Neck, 0.0, -0.07, 0.0);       // C7
  body(RigJoint::Spine1, 0.0, -0.11, 0.0);     // T10
  body(RigJoint::Neck, 0.0, 0.07, -0.05);      // CLAV
  body(RigJoint::Spine1, 0.0, 0.12, 0.05);     // STRN
  body(RigJoint::Spine1, -0.09, -0.11, 0.10);  // RBAK
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const int k = side * 4;
    const Vector3d sh = f.position[J(RigJoint::LeftArm) + k];
    const Vector3d el = f.position[J(RigJoint::LeftForeArm) + k];
    const Vector3d wr = f.position[J(RigJoint::LeftHand) + k];
    const Matrix3d& up = f.arm_frames[side * 2];
    const Matrix3d& lo = f.arm_frames[side * 2 + 1];
    // The lateral side of the arm lies along -s times the flexion axis (see solve_limb's pole).
    put(sh + torso * Vector3d(0, 0, 0.05));       // SHO
    put(0.5 * (sh + el) - s * 0.05 * up.col(1));  // UPA
    put(el - s * 0.04 * up.col(1));               // ELB
    put(0.5 * (el + wr) - s * 0.04 * lo.col(1));  // FRM
    put(wr + 0.03 * lo.col(2));                   // WRA
    put(wr - 0.03 * lo.col(2));                   // WRB
    put(wr + 0.07 * lo.col(0));                   // FIN
  }
  body(RigJoint::Hips, 0.12, 0.10, 0.02);    // LASI
  body(RigJoint::Hips, -0.12, 0.10, 0.02);   // RASI
  body(RigJoint::Hips, 0.05, -0.12, 0.04);   // LPSI
  body(RigJoint::Hips, -0.05, -0.12, 0.04);  // RPSI
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const int k = side * 4;
    const Vector3d hip = f.position[J(RigJoint::LeftUpLeg) + k];
    const Vector3d knee = f.position[J(RigJoint::LeftLeg) + k];
    const Vector3d ankle = f.position[J(RigJoint::LeftFoot) + k];
    const Matrix3d foot = heading_rotation(pose.foot_heading[side]);
    const Matrix3d& th = f.leg_frames[side * 2];
    const Matrix3d& sk = f.leg_frames[side * 2 + 1];
    put(0.5 * (hip + knee) + s * 0.07 * th.col(1));    // THI
    put(knee + s * 0.05 * th.col(1));                  // KNE
    put(0.5 * (knee + ankle) + s * 0.05 * sk.col(1));  // TIB
    put(ankle + foot * Vector3d(0.035 * s, 0, 0));     // ANK
    put(ankle + foot * Vector3d(0, -0.06, -0.04));     // HEE
    put(ankle + foot * Vector3d(0, 0.14, -0.05));      // TOE
  }
}

Vector3d SkeletonRig::centre_of_mass(const RigFrame& f) const {
  // Mass fractions (de Leva 1996, female) and segment CoM positions as a fraction of the way from
  // the proximal joint (rounded from the same table; the hand and foot use their bone's middle).
  Vector3d sum = Vector3d::Zero();
  double mass = 0.0;
  const auto seg = [&](const Vector3d& prox, const Vector3d& dist, double m, double along) {
    sum += m * (prox + along * (dist - prox));
    mass += m;
  };
  const Vector3d head_top =
      f.at(RigJoint::Head) + f.rotation[J(RigJoint::Head)] * Vector3d(0, 0, 0.18);
  seg(f.at(RigJoint::Neck), head_top, 0.0668, 0.5);
  seg(f.at(RigJoint::Hips), f.at(RigJoint::Neck), 0.4257, 0.5);
  for (int side = 0; side < 2; ++side) {
    const int k = side * 4;
    const auto p = [&](RigJoint j) { return f.position[J(j) + k]; };
    const Vector3d hand_end = p(RigJoint::LeftHand) + 0.08 * f.arm_frames[side * 2 + 1].col(0);
    seg(p(RigJoint::LeftArm), p(RigJoint::LeftForeArm), 0.0255, 0.575);
    seg(p(RigJoint::LeftForeArm), p(RigJoint::LeftHand), 0.0138, 0.456);
    seg(p(RigJoint::LeftHand), hand_end, 0.0056, 0.5);
    seg(p(RigJoint::LeftUpLeg), p(RigJoint::LeftLeg), 0.1478, 0.361);
    seg(p(RigJoint::LeftLeg), p(RigJoint::LeftFoot), 0.0481, 0.442);
    seg(p(RigJoint::LeftFoot), p(RigJoint::LeftToeBase), 0.0129, 0.5);
  }
  return sum / mass;
}

BvhDocument SkeletonRig::bvh_hierarchy(double frame_rate) const {
  BvhDocument doc;
  doc.frame_time = 1.0 / frame_rate;
  const Matrix3d& c = to_bvh_axes();
  for (int j = 0; j < kRigJointCount; ++j) {
    BvhJoint joint;
    joint.name = joint_names()[j];
    joint.parent = parent_[j];
    joint.offset = 100.0 * (c * offset_[j]);
    if (j == J(RigJoint::Hips))
      joint.channels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition};
    for (BvhChannel ch : {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation})
      joint.channels.push_back(ch);
    const auto end_site = [&](Vector3d o) {
      joint.has_end_site = true;
      joint.end_site = 100.0 * (c * o);
    };
    if (j == J(RigJoint::LeftToeBase) || j == J(RigJoint::RightToeBase)) end_site({0, 0.05, 0});
    if (j == J(RigJoint::Head)) end_site({0, 0, 0.18});
    if (j == J(RigJoint::LeftHand)) end_site({0.08, 0, 0});
    if (j == J(RigJoint::RightHand)) end_site({-0.08, 0, 0});
    doc.joints.push_back(joint);
  }
  return doc;
}

void SkeletonRig::append_bvh_frame(const RigFrame& f, BvhDocument& doc) const {
  const Matrix3d& c = to_bvh_axes();
  const int channels = 3 + 3 * kRigJointCount;
  const std::size_t base = doc.values.size();
  const bool has_previous = doc.frame_count > 0;
  doc.values.resize(base + channels);
  double* v = doc.values.data() + base;
  const Vector3d root = 100.0 * (c * f.position[0]);
  v[0] = root.x();
  v[1] = root.y();
  v[2] = root.z();
  for (int j = 0; j < kRigJointCount; ++j) {
    const Matrix3d local = parent_[j] < 0
                               ? f.rotation[j]
                               : Matrix3d(f.rotation[parent_[j]].transpose() * f.rotation[j]);
    const Vector3d angles = zxy_degrees(c * local * c.transpose());
    for (int a = 0; a < 3; ++a) {
      const int ch = 3 + j * 3 + a;
      v[ch] = has_previous ? unwrap_degrees(angles[a], v[ch - channels]) : angles[a];
    }
  }
  ++doc.frame_count;
}

}  // namespace kp::synth
