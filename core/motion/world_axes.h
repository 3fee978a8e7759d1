#pragma once
// Conversion of file coordinates to the clip's world: metres, Z up, right-handed.
#include <cstddef>
#include <vector>

namespace kp {

// Scales by units_to_metres and turns the file's up axis into +Z, keeping the frame
// right-handed: a Y-up file rotates +90 degrees about x, (x, y, z) -> (x, -z, y); an X-up file
// (old Phoenix systems) permutes cyclically, (x, y, z) -> (y, z, x). NaN stays NaN.
inline void to_world_axes(std::vector<float>& xyz, char up_axis, double units_to_metres) {
  const float s = float(units_to_metres);
  float* p = xyz.data();
  const std::size_t n = xyz.size() / 3;
  if (up_axis == 'y') {
    for (std::size_t i = 0; i < n; ++i, p += 3) {
      const float x = p[0], y = p[1], z = p[2];
      p[0] = x * s;
      p[1] = -z * s;
      p[2] = y * s;
    }
  } else if (up_axis == 'x') {
    for (std::size_t i = 0; i < n; ++i, p += 3) {
      const float x = p[0], y = p[1], z = p[2];
      p[0] = y * s;
      p[1] = z * s;
      p[2] = x * s;
    }
  } else if (s != 1.0f) {
    for (std::size_t i = 0; i < n * 3; ++i) p[i] *= s;
  }
}

}  // namespace kp
