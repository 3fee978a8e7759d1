#pragma once
// Sub-frame position of a local maximum: one frame of D(t) is 5.8 ms at 44.1 kHz and 8 ms at
// 32 kHz, more than the few milliseconds the key pose rule can afford.
#include <cstddef>
#include <vector>

namespace kp {

// Offset in (-0.5, 0.5) frames of the vertex of the parabola through (k-1, k, k+1); 0 when k is
// at an edge or the three points do not form a maximum.
inline double parabolic_offset(double y0, double y1, double y2) {
  const double denom = y0 - 2.0 * y1 + y2;
  if (!(denom < 0.0)) return 0.0;
  double delta = 0.5 * (y0 - y2) / denom;
  if (delta > 0.5) delta = 0.5;
  if (delta < -0.5) delta = -0.5;
  return delta;
}

template <typename T>
double refined_peak(const std::vector<T>& v, std::size_t k) {
  if (k == 0 || k + 1 >= v.size()) return double(k);
  return double(k) + parabolic_offset(double(v[k - 1]), double(v[k]), double(v[k + 1]));
}

}  // namespace kp
