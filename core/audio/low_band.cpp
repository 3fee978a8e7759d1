#include "audio/low_band.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kp {
namespace {

// One second-order section of a Butterworth low-pass (bilinear transform), direct form I.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  Biquad(double cutoff, double rate, double q) {
    const double k = std::tan(std::numbers::pi * cutoff / rate);
    const double norm = 1.0 / (1.0 + k / q + k * k);
    b0 = k * k * norm;
    b1 = 2.0 * b0;
    b2 = b0;
    a1 = 2.0 * (k * k - 1.0) * norm;
    a2 = (1.0 - k / q + k * k) * norm;
  }
  double operator()(double x) {
    const double y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1, x1 = x, y2 = y1, y1 = y;
    return y;
  }
};

}  // namespace

std::vector<float> low_band_rise(const AudioBuffer& audio, int hop, std::size_t frames,
                                 double cutoff_hz) {
  std::vector<float> rise(frames, 0.0f);
  constexpr int kBlock = 16;
  const double rate = audio.sample_rate / kBlock;
  if (frames == 0 || hop < 1 || !(audio.sample_rate > 0) || cutoff_hz >= 0.45 * rate) return rise;
  const std::size_t n = audio.samples.size() / kBlock;
  // Fourth-order Butterworth: two sections with Q = 0.5412 and 1.3066.
  Biquad s1(cutoff_hz, rate, 0.5411961), s2(cutoff_hz, rate, 1.3065630);
  std::vector<float> low(n);
  for (std::size_t i = 0; i < n; ++i) {
    float sum = 0.0f;
    const float* x = audio.samples.data() + i * kBlock;
    for (int j = 0; j < kBlock; ++j) sum += std::isfinite(x[j]) ? x[j] : 0.0f;
    low[i] = float(s2(s1(sum / kBlock)));
  }
  // The band's energy after each frame's centre (20-80 ms: a bass note rings on, while a
  // pluck's attack noise, which reaches the band too, is over within 10-20 ms) against before it
  // (60-10 ms), as an amplitude.
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + double(low[i]) * low[i];
  const auto mean_power = [&](long a, long b) {
    a = std::clamp(a, 0L, long(n)), b = std::clamp(b, 0L, long(n));
    return b > a ? (prefix[std::size_t(b)] - prefix[std::size_t(a)]) / double(b - a) : 0.0;
  };
  const auto at = [&](double s) { return long(std::lround(s * rate)); };
  for (std::size_t f = 0; f < frames; ++f) {
    const long c = long(f * std::size_t(hop) / kBlock);
    const double after = std::sqrt(mean_power(c + at(0.02), c + at(0.08)));
    const double before = std::sqrt(mean_power(c - at(0.06), c - at(0.01)));
    rise[f] = float(std::max(0.0, after - before));
  }
  return rise;
}

}  // namespace kp
