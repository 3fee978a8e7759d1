#pragma once
// A motion clip: frames x named points, in metres, in a Z-up right-handed world (readers convert).
// Time in seconds is frame / frame_rate + start_time_s; frames appear only at file boundaries.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motion/packed_points.h"

namespace kp {

// The longest capture the program takes, and the farthest from zero its first frame may lie: two
// days. A header whose frame count and rate say more has the rate wrong (a C3D at 0.000001 Hz),
// and the beat grids, timelines and exports of such a span would not fit in memory.
inline constexpr double kMaxCaptureSeconds = 48.0 * 3600.0;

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
  // The readers and generators write them here; a clip that is complete is packed (pack()): xyz
  // is then empty and `packed` holds the positions. Read them through position(), valid() and
  // read_frames(), which serve either form.
  std::vector<float> xyz;
  PackedPoints packed;
  std::vector<MotionEvent> events;

  int point_count() const { return int(point_names.size()); }
  double duration_s() const { return frame_rate > 0 ? frame_count / frame_rate : 0.0; }
  // Within kMaxCaptureSeconds in length and in where it starts (false for NaN too).
  bool within_capture_limits() const {
    return duration_s() <= kMaxCaptureSeconds && std::abs(start_time_s) <= kMaxCaptureSeconds;
  }
  double frame_time(int frame) const { return start_time_s + frame / frame_rate; }
  // Whether every frame has its positions (in one form or the other).
  bool has_positions() const {
    if (!packed.empty())
      return packed.frame_count() == frame_count && packed.point_count() == point_count();
    return xyz.size() == std::size_t(std::max(frame_count, 0)) * point_names.size() * 3;
  }
  Eigen::Vector3f position(int frame, int point) const {
    if (!packed.empty())
      return {packed.value(frame, point, 0), packed.value(frame, point, 1),
              packed.value(frame, point, 2)};
    const float* p = &xyz[(std::size_t(frame) * point_names.size() + point) * 3];
    return {p[0], p[1], p[2]};
  }
  bool valid(int frame, int point) const {
    if (!packed.empty()) return !std::isnan(packed.value(frame, point, 0));
    return !std::isnan(xyz[(std::size_t(frame) * point_names.size() + point) * 3]);
  }
  // Frames [first_frame, first_frame + frames) of points [first_point, first_point + points),
  // frame-major into out (frames * points * 3 floats).
  void read_frames(int first_frame, int frames, int first_point, int points, float* out) const {
    if (!packed.empty()) return packed.read(first_frame, frames, first_point, points, out);
    if (first_frame < 0 || frames < 0 || first_frame + frames > frame_count || first_point < 0 ||
        points < 0 || first_point + points > point_count() || !has_positions())
      throw std::out_of_range("MotionClip::read_frames: frames or points outside the clip");
    const std::size_t row = point_names.size() * 3;
    for (int f = 0; f < frames; ++f) {
      const float* from = xyz.data() + std::size_t(first_frame + f) * row + first_point * 3;
      std::copy(from, from + points * 3, out + std::size_t(f) * points * 3);
    }
  }
  // Everything but the positions and the events (frame_count stays: set it with new positions).
  MotionClip without_positions() const {
    MotionClip d;
    d.source_path = source_path;
    d.frame_rate = frame_rate;
    d.start_time_s = start_time_s;
    d.frame_count = frame_count;
    d.first_frame = first_frame;
    d.point_names = point_names;
    d.parent = parent;
    return d;
  }
  // Moves the positions from xyz into the packed form (packed_points.h: half the memory, within
  // 1/40 mm). Once a clip is complete; a clip already packed stays as it is.
  void pack() {
    if (!packed.empty() || xyz.empty()) return;
    packed = PackedPoints(xyz, frame_count, point_count());
    xyz = std::vector<float>();  // frees the floats (assigning {} would keep them)
  }
  // Back to floats in xyz, to be edited (a test making a gap in a loaded clip).
  void unpack() {
    if (packed.empty()) return;
    xyz.resize(std::size_t(packed.frame_count()) * std::size_t(packed.point_count()) * 3);
    packed.read(0, packed.frame_count(), 0, packed.point_count(), xyz.data());
    packed = PackedPoints();
  }
  int find_point(const std::string& name) const {
    for (int i = 0; i < point_count(); ++i)
      if (point_names[i] == name) return i;
    return -1;
  }
};

}  // namespace kp
