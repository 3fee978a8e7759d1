#include "motion/packed_points.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kp {

namespace {

constexpr uint16_t kGap = 65535;
constexpr float kLevels = 65534.0f;

}  // namespace

PackedPoints::PackedPoints(const std::vector<float>& xyz, int frames, int points)
    : frames_(std::max(frames, 0)), points_(std::max(points, 0)) {
  if (xyz.size() != std::size_t(frames_) * std::size_t(points_) * 3)
    throw std::invalid_argument("PackedPoints: the positions do not fill frames x points");
  if (frames_ == 0 || points_ == 0) {
    frames_ = 0;
    return;
  }
  auto store = std::make_shared<Store>();
  std::vector<Coding>& codings = store->codings;
  std::vector<uint16_t>& codes = store->codes;
  std::vector<float>& raw = store->raw;
  const std::size_t stride = std::size_t(points_) * 3;
  const int blocks = (frames_ + kBlockFrames - 1) / kBlockFrames;
  codings.resize(std::size_t(blocks) * stride);
  codes.resize(codings.size() * kBlockFrames);
  // A block at a time, frame by frame, all coordinates of a frame in one loop (contiguous: the
  // compiler vectorises it).
  std::vector<float> lo(stride), hi(stride), inverse(stride);
  for (int b = 0; b < blocks; ++b) {
    const int f0 = b * kBlockFrames, n = std::min(kBlockFrames, frames_ - f0);
    const float* block = xyz.data() + std::size_t(f0) * stride;
    std::fill(lo.begin(), lo.end(), std::numeric_limits<float>::infinity());
    std::fill(hi.begin(), hi.end(), -std::numeric_limits<float>::infinity());
    // min and max pass over NaN (every comparison with it is false).
    for (int i = 0; i < n; ++i) {
      const float* row = block + std::size_t(i) * stride;
      for (std::size_t c = 0; c < stride; ++c) {
        lo[c] = row[c] < lo[c] ? row[c] : lo[c];
        hi[c] = hi[c] < row[c] ? row[c] : hi[c];
      }
    }
    Coding* coding = codings.data() + std::size_t(b) * stride;
    for (std::size_t c = 0; c < stride; ++c) {
      Coding& k = coding[c];
      const bool all_gaps = lo[c] > hi[c];
      const bool finite = std::isfinite(lo[c]) && std::isfinite(hi[c]);
      const float step = finite ? (hi[c] - lo[c]) / kLevels : 0.0f;
      inverse[c] = step > 0.0f ? 1.0f / step : 0.0f;
      k.base = finite ? lo[c] : 0.0f;
      k.step = step;
      if (all_gaps || (finite && step <= kMaxStepM)) continue;
      // Infinities, or a range too wide: this coordinate's block is kept as floats.
      if (raw.size() > std::numeric_limits<uint32_t>::max() - kBlockFrames)
        throw std::length_error("PackedPoints: too many coordinates kept as floats");
      k.step = std::numeric_limits<float>::quiet_NaN();
      k.raw_at = uint32_t(raw.size());
      for (int i = 0; i < n; ++i) raw.push_back(block[std::size_t(i) * stride + c]);
      k.base = 0.0f, inverse[c] = 0.0f;  // its codes are not read
    }
    // Written coordinate-major within the block (its codes, 15 KB for 39 markers, stay in the
    // cache), so that a reader of a few points touches only their codes.
    uint16_t* code = codes.data() + std::size_t(b) * stride * kBlockFrames;
    for (int i = 0; i < n; ++i) {
      const float* row = block + std::size_t(i) * stride;
      for (std::size_t c = 0; c < stride; ++c) {
        // (x - base) / step is in [0, 65534] for a value (+ 0.5 and truncation round it), NaN
        // for a gap.
        const float q =
            std::min(kLevels, std::max(0.0f, (row[c] - coding[c].base) * inverse[c]) + 0.5f);
        code[c * kBlockFrames + std::size_t(i)] = row[c] == row[c] ? uint16_t(q) : kGap;
      }
    }
  }
  raw.shrink_to_fit();
  store_ = std::move(store);
}

std::size_t PackedPoints::bytes() const {
  if (!store_) return 0;
  return store_->codings.size() * sizeof(Coding) + store_->codes.size() * sizeof(uint16_t) +
         store_->raw.size() * sizeof(float);
}

float PackedPoints::value(int frame, int point, int axis) const {
  const Store& s = *store_;
  const std::size_t at = slot(frame / kBlockFrames, std::size_t(point) * 3 + std::size_t(axis));
  const std::size_t i = std::size_t(frame % kBlockFrames);
  const Coding& k = s.codings[at];
  if (std::isnan(k.step)) return s.raw[k.raw_at + i];
  const uint16_t code = s.codes[at * kBlockFrames + i];
  return code == kGap ? std::numeric_limits<float>::quiet_NaN() : k.base + k.step * float(code);
}

void PackedPoints::read(int first_frame, int frames, int first_point, int points,
                        float* out) const {
  if (first_frame < 0 || frames < 0 || first_frame + frames > frames_ || first_point < 0 ||
      points < 0 || first_point + points > points_)
    throw std::out_of_range("PackedPoints::read: frames or points outside the clip");
  if (frames == 0 || points == 0) return;
  const Store& s = *store_;
  const std::size_t width = std::size_t(points) * 3;
  const std::size_t c0 = std::size_t(first_point) * 3;
  const int end = first_frame + frames;
  for (int f = first_frame; f < end;) {  // a block at a time: one coding per coordinate
    const int b = f / kBlockFrames, n = std::min(end, (b + 1) * kBlockFrames) - f;
    const std::size_t at = slot(b, c0);
    const Coding* coding = s.codings.data() + at;
    float* to = out + std::size_t(f - first_frame) * width;
    for (std::size_t c = 0; c < width; ++c) {
      const Coding& k = coding[c];
      float* o = to + c;
      if (std::isnan(k.step)) {
        const float* r = s.raw.data() + k.raw_at + std::size_t(f - b * kBlockFrames);
        for (int i = 0; i < n; ++i) o[std::size_t(i) * width] = r[i];
        continue;
      }
      const uint16_t* q =
          s.codes.data() + (at + c) * kBlockFrames + std::size_t(f - b * kBlockFrames);
      for (int i = 0; i < n; ++i) {
        const uint16_t code = q[i];
        o[std::size_t(i) * width] =
            code == kGap ? std::numeric_limits<float>::quiet_NaN() : k.base + k.step * float(code);
      }
    }
    f += n;
  }
}

}  // namespace kp
