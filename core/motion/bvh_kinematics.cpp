// Forward kinematics for a BvhDocument: each joint's local transform is its translation (the
// OFFSET, or the position channels when the joint has them: game pipelines such as Bandai Namco's
// give every joint position channels holding its local translation) followed by its rotation
// channels composed in file order, which differs between joints in real files.
#include <cmath>
#include <stdexcept>

#include "motion/bvh_document.h"
#include "motion/large_buffer.h"
#include "motion/parallel_chunks.h"
#include "motion/world_axes.h"

namespace kp {

namespace {

struct JointChannels {
  int position[3] = {-1, -1, -1};  // value index of X/Y/Zposition within a frame
  int rotation_index[3] = {-1, -1, -1};
  int rotation_axis[3] = {0, 0, 0};
  int rotation_count = 0;
};

// m = m * R_axis(degrees), touching only the two columns the elementary rotation mixes.
void rotate_columns(Eigen::Matrix3d& m, int axis, double degrees) {
  const double r = degrees * (M_PI / 180.0);
  const double c = std::cos(r), s = std::sin(r);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // x: (y, z), y: (z, x), z: (x, y)
  const Eigen::Vector3d a = m.col(i), b = m.col(j);
  m.col(i) = c * a + s * b;
  m.col(j) = c * b - s * a;
}

}  // namespace

MotionClip bvh_to_clip(const BvhDocument& doc, const BvhToClipOptions& options) {
  for (std::size_t j = 0; j < doc.joints.size(); ++j)
    if (doc.joints[j].parent >= int(j) || doc.joints[j].parent < -1)
      throw std::invalid_argument("bvh_to_clip: joint \"" + doc.joints[j].name +
                                  "\" does not come after its parent");
  if (doc.values.size() != std::size_t(doc.frame_count) * std::size_t(doc.channel_count()))
    throw std::invalid_argument("bvh_to_clip: the value count does not match frames x channels");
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
  resize_large(clip.xyz, std::size_t(doc.frame_count) * points * 3);
  // Frames are independent: each worker poses its own range of them.
  for_each_chunk(doc.frame_count, long(joints) * 40, [&](int first, int last, int) {
    std::vector<Eigen::Matrix3d> rotation(static_cast<std::size_t>(joints));
    std::vector<Eigen::Vector3d> position(static_cast<std::size_t>(joints));
    for (int f = first; f < last; ++f) {
      const double* v = doc.values.data() + std::size_t(f) * channels;
      float* out = clip.xyz.data() + std::size_t(f) * points * 3;
      for (int j = 0; j < joints; ++j) {
        const BvhJoint& joint = doc.joints[std::size_t(j)];
        const JointChannels& l = layout[std::size_t(j)];
        Eigen::Vector3d t = joint.offset;
        for (int a = 0; a < 3; ++a)
          if (l.position[a] >= 0) t[a] = v[l.position[a]];
        // Global rotation = parent's, then this joint's channels in file order: each step is a
        // right-multiplication by one elementary rotation.
        Eigen::Matrix3d r =
            joint.parent < 0 ? Eigen::Matrix3d::Identity() : rotation[std::size_t(joint.parent)];
        if (joint.parent < 0) {
          position[std::size_t(j)] = t;
        } else {
          const std::size_t p = std::size_t(joint.parent);
          position[std::size_t(j)] = position[p] + rotation[p] * t;
        }
        for (int k = 0; k < l.rotation_count; ++k)
          rotate_columns(r, l.rotation_axis[k], v[l.rotation_index[k]]);
        rotation[std::size_t(j)] = r;
        for (int a = 0; a < 3; ++a) out[j * 3 + a] = float(position[std::size_t(j)][a]);
        const int e = end_point[std::size_t(j)];
        if (e >= 0) {
          const Eigen::Vector3d tip =
              position[std::size_t(j)] + rotation[std::size_t(j)] * joint.end_site;
          for (int a = 0; a < 3; ++a) out[e * 3 + a] = float(tip[a]);
        }
      }
    }
  });
  to_world_axes(clip.xyz, options.up_axis, options.units_to_metres);
  return clip;
}

}  // namespace kp
