// Forward kinematics for a BvhDocument: each joint's local transform is its translation (the
// OFFSET, or the position channels when the joint has them: game pipelines such as Bandai Namco's
// give every joint position channels holding its local translation) followed by its rotation
// channels composed in file order, which differs between joints in real files.
#include <cmath>

#include "motion/bvh_document.h"
#include "motion/world_axes.h"

namespace kp {

namespace {

struct JointChannels {
  int position[3] = {-1, -1, -1};  // value index of X/Y/Zposition within a frame
  int rotation_index[3] = {-1, -1, -1};
  int rotation_axis[3] = {0, 0, 0};
  int rotation_count = 0;
};

Eigen::Matrix3d axis_rotation(int axis, double degrees) {
  const double r = degrees * (M_PI / 180.0);
  const double c = std::cos(r), s = std::sin(r);
  Eigen::Matrix3d m;
  switch (axis) {
    case 0: m << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case 1: m << c, 0, s, 0, 1, 0, -s, 0, c; break;
    default: m << c, -s, 0, s, c, 0, 0, 0, 1; break;
  }
  return m;
}

}  // namespace

MotionClip bvh_to_clip(const BvhDocument& doc, const BvhToClipOptions& options) {
  MotionClip clip;
  clip.frame_rate = doc.frame_time > 0 ? 1.0 / doc.frame_time : 0.0;
  clip.frame_count = doc.frame_count;
  const int joints = int(doc.joints.size());
  std::vector<JointChannels> layout(static_cast<std::size_t>(joints));
  std::vector<int> end_point(std::size_t(joints), -1);
  int next = 0;
  for (int j = 0; j < joints; ++j) {
    const BvhJoint& joint = doc.joints[std::size_t(j)];
    clip.point_names.push_back(joint.name);
    clip.parent.push_back(joint.parent);
    JointChannels& l = layout[std::size_t(j)];
    for (BvhChannel c : joint.channels) {
      const int k = int(c);
      if (k < 3) {
        l.position[k] = next;
      } else if (l.rotation_count < 3) {
        l.rotation_index[l.rotation_count] = next;
        l.rotation_axis[l.rotation_count++] = k - 3;
      }
      ++next;
    }
  }
  if (options.include_end_sites)
    for (int j = 0; j < joints; ++j)
      if (doc.joints[std::size_t(j)].has_end_site) {
        end_point[std::size_t(j)] = clip.point_count();
        clip.point_names.push_back(doc.joints[std::size_t(j)].name + "_End");
        clip.parent.push_back(j);
      }
  const std::size_t points = clip.point_names.size();
  const std::size_t channels = std::size_t(next);
  clip.xyz.assign(std::size_t(doc.frame_count) * points * 3, 0.0f);
  std::vector<Eigen::Matrix3d> rotation(static_cast<std::size_t>(joints));
  std::vector<Eigen::Vector3d> position(static_cast<std::size_t>(joints));
  for (int f = 0; f < doc.frame_count; ++f) {
    const double* v = doc.values.data() + std::size_t(f) * channels;
    float* out = clip.xyz.data() + std::size_t(f) * points * 3;
    for (int j = 0; j < joints; ++j) {
      const BvhJoint& joint = doc.joints[std::size_t(j)];
      const JointChannels& l = layout[std::size_t(j)];
      Eigen::Vector3d t = joint.offset;
      for (int a = 0; a < 3; ++a)
        if (l.position[a] >= 0) t[a] = v[l.position[a]];
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      for (int k = 0; k < l.rotation_count; ++k)
        r = r * axis_rotation(l.rotation_axis[k], v[l.rotation_index[k]]);
      if (joint.parent < 0) {
        position[std::size_t(j)] = t;
        rotation[std::size_t(j)] = r;
      } else {
        const std::size_t p = std::size_t(joint.parent);
        position[std::size_t(j)] = position[p] + rotation[p] * t;
        rotation[std::size_t(j)] = rotation[p] * r;
      }
      for (int a = 0; a < 3; ++a) out[j * 3 + a] = float(position[std::size_t(j)][a]);
      const int e = end_point[std::size_t(j)];
      if (e >= 0) {
        const Eigen::Vector3d tip = position[std::size_t(j)] + rotation[std::size_t(j)] * joint.end_site;
        for (int a = 0; a < 3; ++a) out[e * 3 + a] = float(tip[a]);
      }
    }
  }
  to_world_axes(clip.xyz, options.up_axis, options.units_to_metres);
  return clip;
}

}  // namespace kp
