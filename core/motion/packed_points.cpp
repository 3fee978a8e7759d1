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
  const int blocks = (frames_ + kBlockFrames - 1) / kBlockFrames;
  codings_.resize(std::size_t(blocks) * std::size_t(points_) * 3);
  codes_.resize(codings_.size() * kBlockFrames);
  const std::size_t stride = std::size_t(points_) * 3;
  for (int b = 0; b < blocks; ++b) {
    const int f0 = b * kBlockFrames, n = std::min(kBlockFrames, frames_ - f0);
    for (std::size_t c = 0; c < stride; ++c) {
      const float* v = xyz.data() + std::size_t(f0) * stride + c;
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      bool finite = true;
      for (int i = 0; i < n; ++i) {
        const float x = v[std::size_t(i) * stride];
        if (std::isnan(x)) continue;
        finite = finite && std::isfinite(x);
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
      Coding& k = codings_[std::size_t(b) * stride + c];
      uint16_t* code = codes_.data() + (std::size_t(b) * stride + c) * kBlockFrames;
      const float step = finite && lo <= hi ? (hi - lo) / kLevels : 0.0f;
      if (!finite || !(step <= kMaxStepM)) {  // infinities, or a range too wide: floats
        if (raw_.size() > std::numeric_limits<uint32_t>::max() - kBlockFrames)
          throw std::length_error("PackedPoints: too many coordinates kept as floats");
        k.step = std::numeric_limits<float>::quiet_NaN();
        k.raw_at = uint32_t(raw_.size());
        for (int i = 0; i < n; ++i) raw_.push_back(v[std::size_t(i) * stride]);
        raw_.resize(raw_.size() + std::size_t(kBlockFrames - n));
        continue;
      }
      k.base = lo <= hi ? lo : 0.0f;
      k.step = step;
      const float inverse = step > 0.0f ? 1.0f / step : 0.0f;
      for (int i = 0; i < n; ++i) {
        const float x = v[std::size_t(i) * stride];
        code[i] = std::isnan(x)
                      ? kGap
                      : uint16_t(std::min(kLevels, std::nearbyint((x - k.base) * inverse)));
      }
    }
  }
  raw_.shrink_to_fit();
}

std::size_t PackedPoints::bytes() const {
  return codings_.size() * sizeof(Coding) + codes_.size() * sizeof(uint16_t) +
         raw_.size() * sizeof(float);
}

float PackedPoints::value(int frame, int point, int axis) const {
  const int b = frame / kBlockFrames, i = frame % kBlockFrames;
  const std::size_t s = slot(b, point, axis);
  const Coding& k = codings_[s];
  if (std::isnan(k.step)) return raw_[k.raw_at + std::size_t(i)];
  const uint16_t code = codes_[s * kBlockFrames + std::size_t(i)];
  return code == kGap ? std::numeric_limits<float>::quiet_NaN() : k.base + k.step * float(code);
}

void PackedPoints::read(int first_frame, int frames, int first_point, int points,
                        float* out) const {
  if (first_frame < 0 || frames < 0 || first_frame + frames > frames_ || first_point < 0 ||
      points < 0 || first_point + points > points_)
    throw std::out_of_range("PackedPoints::read: frames or points outside the clip");
  const std::size_t row = std::size_t(points) * 3;
  for (int f = first_frame; f < first_frame + frames;) {
    const int b = f / kBlockFrames, i0 = f % kBlockFrames;
    const int n = std::min(kBlockFrames - i0, first_frame + frames - f);
    float* to = out + std::size_t(f - first_frame) * row;
    for (int p = 0; p < points; ++p)
      for (int a = 0; a < 3; ++a) {
        const std::size_t s = slot(b, first_point + p, a);
        const Coding& k = codings_[s];
        float* o = to + std::size_t(p) * 3 + std::size_t(a);
        if (std::isnan(k.step)) {
          const float* r = raw_.data() + k.raw_at + std::size_t(i0);
          for (int i = 0; i < n; ++i) o[std::size_t(i) * row] = r[i];
          continue;
        }
        const uint16_t* c = codes_.data() + s * kBlockFrames + std::size_t(i0);
        for (int i = 0; i < n; ++i)
          o[std::size_t(i) * row] = c[i] == kGap ? std::numeric_limits<float>::quiet_NaN()
                                                 : k.base + k.step * float(c[i]);
      }
    f += n;
  }
}

}  // namespace kp
