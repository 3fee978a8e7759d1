// Cubic Hermite interpolation across each short gap. The end tangents come from the samples next
// to the gap: PCHIP uses the Fritsch-Carlson weighted harmonic mean of the secants (Fritsch &
// Carlson 1980, "Monotone piecewise cubic interpolation"), which keeps the fill monotone where the
// data is; the plain cubic uses the centred finite difference.
#include "motion/gap_filling.h"

#include <cmath>

namespace kp {

namespace {

// Tangent at the gap's edge from the outer secant (one frame) and the secant across the gap
// (h frames), per unit frame.
float edge_tangent(float outer, float across, float h, GapFillMethod method) {
  if (method == GapFillMethod::Cubic) return (outer * h + across) / (h + 1.0f);
  if (outer * across <= 0.0f) return 0.0f;
  const float w1 = 2.0f * h + 1.0f, w2 = h + 2.0f;  // Fritsch-Carlson weights for spacings 1, h
  return (w1 + w2) / (w1 / outer + w2 / across);
}

void fill_one(float* xyz, int frames, int a, int b, GapFillMethod method) {
  // a: last valid frame before the gap, b: first valid frame after it.
  const float h = float(b - a);
  const bool before = a > 0 && !std::isnan(xyz[(a - 1) * 3]);
  const bool after = b + 1 < frames && !std::isnan(xyz[(b + 1) * 3]);
  for (int axis = 0; axis < 3; ++axis) {
    const float p0 = xyz[a * 3 + axis], p1 = xyz[b * 3 + axis];
    const float across = (p1 - p0) / h;
    const float m0 =
        before ? edge_tangent(p0 - xyz[(a - 1) * 3 + axis], across, h, method) : across;
    const float m1 = after ? edge_tangent(xyz[(b + 1) * 3 + axis] - p1, across, h, method) : across;
    for (int f = a + 1; f < b; ++f) {
      const float t = float(f - a) / h, t2 = t * t, t3 = t2 * t;
      const float h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
      const float h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
      xyz[f * 3 + axis] = h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1;
    }
  }
}

}  // namespace

GapCounts fill_gaps(float* xyz, int frames, int max_gap_frames, GapFillMethod method,
                    uint8_t* long_gap) {
  GapCounts counts;
  int f = 0;
  while (f < frames) {
    if (!std::isnan(xyz[f * 3]) && !std::isnan(xyz[f * 3 + 1]) && !std::isnan(xyz[f * 3 + 2])) {
      ++f;
      continue;
    }
    const int start = f;
    while (f < frames &&
           (std::isnan(xyz[f * 3]) || std::isnan(xyz[f * 3 + 1]) || std::isnan(xyz[f * 3 + 2]))) {
      xyz[f * 3] = xyz[f * 3 + 1] = xyz[f * 3 + 2] = NAN;
      ++f;
    }
    const int length = f - start;
    if (start > 0 && f < frames && length <= max_gap_frames) {
      fill_one(xyz, frames, start - 1, f, method);
      ++counts.filled;
    } else {
      for (int g = start; g < f; ++g) long_gap[g] = 1;
      ++counts.left_open;
    }
  }
  return counts;
}

}  // namespace kp
