#include "audio/attack_refinement.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kp {

void refine_to_attacks(const SampleSource& audio, double before_s, double after_s,
                       std::vector<double>& times_s) {
  const double rate = audio.sample_rate();
  const long count = audio.frame_count();
  if (!(rate > 0.0) || count < 4) return;
  // 4 ms: long enough that a low note's own waveform does not look like a series of attacks,
  // short enough that the ratio peaks sharply where the new sound begins (measured on plucked
  // notes at 22.05 kHz: mean error 0.4 ms with 4 ms, 0.6 ms with 2 or 6 ms).
  const long L = std::max(4L, std::lround(0.004 * rate));
  const long before = std::max(1L, std::lround(before_s * rate));
  const long after = std::max(1L, std::lround(after_s * rate));
  std::vector<float> x;  // samples [lo - 1, hi] around the time at hand
  long x_first = 0;
  auto hf = [&](long i) {  // first difference: an attack is broadband, a sustained note is not
    if (i <= 0 || i >= count) return 0.0;
    const double a = x[std::size_t(i - x_first)], b = x[std::size_t(i - 1 - x_first)];
    return (a - b) * (a - b);
  };
  std::vector<double> e;
  for (double& t : times_s) {
    const long c = std::lround(t * rate);
    const long lo = c - before - L, hi = c + after + L;
    if (hi <= 0 || lo >= count) continue;
    x_first = lo - 1;
    audio.read(x_first, hi - x_first + 1, x);
    // Prefix sums of hf over [lo, hi].
    e.assign(std::size_t(hi - lo + 2), 0.0);
    for (long i = lo; i <= hi; ++i) e[std::size_t(i - lo + 1)] = e[std::size_t(i - lo)] + hf(i);
    const double floor = 1e-12 + 1e-9 * e.back() / double(hi - lo + 1);
    double best = 4.0;  // the ratio (no log: it is monotonic, and this loop runs per sample)
    long arg = -1;
    for (long n = c - before; n <= c + after; ++n) {
      const double before = e[std::size_t(n - lo)] - e[std::size_t(n - L - lo)];
      const double after = e[std::size_t(n + L - lo)] - e[std::size_t(n - lo)];
      const double r = (after + floor) / (before + floor);
      if (r >= best) best = r, arg = n;  // the last of a plateau: a click is where it starts
    }
    if (arg >= 0) t = double(arg) / rate;
  }
}

}  // namespace kp
