#pragma once
// A motion clip: frames x named points, in metres, in a Z-up right-handed world (readers convert).
// Time in seconds is frame / frame_rate + start_time_s; frames appear only at file boundaries.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace kp {

struct MotionEvent {
  std::string label;    // e.g. "Foot Strike", "keypose"
  std::string context;  // e.g. "Left", "Right", "General"
  double time_s = 0.0;
};

struct MotionClip {
  std::string source_path;
  double frame_rate = 0.0;    // frames per second
  double start_time_s = 0.0;  // time of frame 0 (usually 0)
  int frame_count = 0;
  // The number the source file gives frame 0 (a C3D's first frame, header word 4 or
  // TRIAL:ACTUAL_START_FIELD); 1 when the file does not number its frames. A clip cut from frame
  // k has first_frame + k, so that a written C3D keeps the source's numbering.
  long long first_frame = 1;
  std::vector<std::string> point_names;  // markers or joints
  // Hierarchy for skeletons (BVH, ASF/AMC): parent point index, -1 for a root. Empty for marker
  // sets, whose stick figure comes from the body model instead.
  std::vector<int> parent;
  // Positions, frame-major: xyz[(frame * point_count() + point) * 3 + axis]. NaN marks a gap.
  std::vector<float> xyz;
  std::vector<MotionEvent> events;

  int point_count() const { return int(point_names.size()); }
  double duration_s() const { return frame_rate > 0 ? frame_count / frame_rate : 0.0; }
  double frame_time(int frame) const { return start_time_s + frame / frame_rate; }
  Eigen::Vector3f position(int frame, int point) const {
    const float* p = &xyz[(std::size_t(frame) * point_names.size() + point) * 3];
    return {p[0], p[1], p[2]};
  }
  bool valid(int frame, int point) const {
    return !std::isnan(xyz[(std::size_t(frame) * point_names.size() + point) * 3]);
  }
  int find_point(const std::string& name) const {
    for (int i = 0; i < point_count(); ++i)
      if (point_names[i] == name) return i;
    return -1;
  }
};

}  // namespace kp
