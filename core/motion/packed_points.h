#pragma once
// A clip's positions held in half the memory of floats, once the clip is complete
// (MotionClip::pack). An hour of 39 markers at 120 fps is 202 MB of float xyz; packed it is about
// 110 MB.
//
// The frames go in blocks of kBlockFrames. In a block, each coordinate of each point (one axis of
// one point's trajectory) is kept as 16-bit steps above the block's minimum, the step being the
// block's range / 65534 (code 65535 is a gap). A step of at most kMaxStepM is used: over a block
// of 64 frames that is a range of up to 3.3 m, which a marker covers in a fraction of a second
// only by flying (a swapped label, a ghost); such a coordinate's block is kept as floats. So no
// value moves by more than kMaxStepM / 2 (1/40 mm), a small fraction of an optical system's own
// error (about 0.15 mm for a Vicon system standing still: Merriaux et al., "A Study of Vicon
// System Positioning Performance", Sensors 17(7), 1591, 2017).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace kp {

class PackedPoints {
public:
  static constexpr int kBlockFrames = 64;
  static constexpr float kMaxStepM = 5e-5f;

  PackedPoints() = default;
  // Packs frame-major xyz (xyz[(frame * points + point) * 3 + axis], metres, NaN for a gap).
  PackedPoints(const std::vector<float>& xyz, int frames, int points);

  int frame_count() const { return frames_; }
  int point_count() const { return points_; }
  bool empty() const { return !store_; }  // also once moved from
  // Bytes held (for the benchmarks and the tests).
  std::size_t bytes() const;

  // One coordinate (axis 0-2) of one point at one frame; NaN in a gap.
  float value(int frame, int point, int axis) const;
  // Frames [first_frame, first_frame + frames) of points [first_point, first_point + points),
  // frame-major into out (frames * points * 3 floats).
  void read(int first_frame, int frames, int first_point, int points, float* out) const;

private:
  // How one coordinate of one point is kept in one block: value = base + step * code, or, when
  // step is NaN, as floats at Store::raw[raw_at + frame in the block].
  struct Coding {
    float base = 0.0f;
    float step = 0.0f;
    uint32_t raw_at = 0;
  };

  struct Store {
    std::vector<Coding> codings;  // per block, point and axis
    std::vector<uint16_t> codes;  // kBlockFrames per coding, in frame order (unused where raw)
    std::vector<float> raw;       // the frames of a block of each coding kept as floats
  };

  // The index of a block's coding of coordinate `c` (point * 3 + axis); its codes start at
  // kBlockFrames times that.
  std::size_t slot(int block, std::size_t c) const {
    return std::size_t(block) * std::size_t(points_) * 3 + c;
  }

  int frames_ = 0;
  int points_ = 0;
  // Never changed once packed, so copies of a clip share it (a clip copied to add its events
  // before writing, motion/c3d_writer.h, costs no second copy of the capture).
  std::shared_ptr<const Store> store_;
};

}  // namespace kp
