#pragma once
// A BVH file as it is: the hierarchy (joints, offsets, channel lists in file order, end sites),
// the frame time and the channel values. Kept separate from MotionClip so that BVH can be read,
// cut (per-primitive export) and written back without loss, and so that the synthesizer can build
// one. bvh_to_clip() runs forward kinematics to joint positions.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motion/motion_clip.h"

namespace kp {

enum class BvhChannel : uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

struct BvhJoint {
  std::string name;
  int parent = -1;  // index into BvhDocument::joints, -1 for a root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<BvhChannel> channels;  // in file order; rotations apply in this order
  bool has_end_site = false;
  Eigen::Vector3d end_site = Eigen::Vector3d::Zero();  // offset of the End Site, if any
};

struct BvhDocument {
  std::vector<BvhJoint> joints;  // parents come before their children (file order)
  double frame_time = 0.0;       // seconds per frame
  int frame_count = 0;
  std::vector<double> values;  // frame-major: values[frame * channel_count() + channel]

  int channel_count() const;
  int channel_offset(int joint) const;  // first channel of joint within a frame
};

// Parses a BVH file. Throws FileError naming the line and what is wrong.
BvhDocument read_bvh_document(const std::string& path);

// Writes doc (atomically). The second form writes frames [first_frame, first_frame + count).
void write_bvh_document(const std::string& path, const BvhDocument& doc);
void write_bvh_document(const std::string& path, const BvhDocument& doc, int first_frame,
                        int frame_count);

struct BvhToClipOptions {
  double units_to_metres = 1.0;
  char up_axis = 'y';              // the file's up axis; the clip is Z-up
  bool include_end_sites = false;  // add "<joint>_End" points for end sites
};

// Forward kinematics: global joint positions per frame, converted to metres and Z-up. Each
// joint's rotation channels compose in its own file order (R = R_c1 * R_c2 * R_c3).
MotionClip bvh_to_clip(const BvhDocument& doc, const BvhToClipOptions& options = {});

}  // namespace kp
