#include "audio/beat_period_refinement.h"

#include <algorithm>
#include <cmath>

namespace kp {

std::vector<double> period_from_beats(const std::vector<double>& beats,
                                      const std::vector<double>& guide) {
  std::vector<double> out = guide;
  const std::size_t n = beats.size();
  if (n < 4 || guide.empty()) return out;
  const long T = long(guide.size());
  // The local period at each beat: the median of the (up to) three intervals around it.
  std::vector<double> local(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    double d[3] = {0.0, 0.0, 0.0};
    int m = 0;
    for (std::size_t i = (k >= 2 ? k - 1 : 1); i <= std::min(n - 1, k + 2) && m < 3; ++i)
      d[m++] = beats[i] - beats[i - 1];
    std::sort(d, d + m);
    local[k] = d[m / 2];
  }
  // Between two beats, linear from one's period to the next's.
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const long a = std::clamp(std::lround(beats[k]), 0L, T - 1);
    const long b = std::clamp(std::lround(beats[k + 1]), 0L, T - 1);
    for (long t = a; t <= b; ++t) {
      const double u = b > a ? double(t - a) / double(b - a) : 0.0;
      const double p = local[k] * (1.0 - u) + local[k + 1] * u;
      const double g = guide[std::size_t(t)];
      if (std::abs(p - g) < 0.25 * g) out[std::size_t(t)] = p;
    }
  }
  return out;
}

}  // namespace kp
