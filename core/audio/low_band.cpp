#include "audio/low_band.h"

#include <algorithm>
#include <cmath>
#include <deque>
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

std::vector<float> low_band_rise(const SampleSource& audio, int hop, std::size_t frames,
                                 double cutoff_hz) {
  std::vector<float> rise(frames, 0.0f);
  constexpr int kBlock = 16;
  const double rate = audio.sample_rate() / kBlock;
  if (frames == 0 || hop < 1 || !(audio.sample_rate() > 0) || cutoff_hz >= 0.45 * rate) return rise;
  const std::size_t n = std::size_t(audio.frame_count()) / kBlock;
  const auto at = [&](double s) { return long(std::lround(s * rate)); };
  // The band's energy after each frame's centre (20-80 ms: a bass note rings on, while a
  // pluck's attack noise, which reaches the band too, is over within 10-20 ms) against before it
  // (60-10 ms), as an amplitude. Both windows only move forward with the frames, so the band
  // (one value per 16 samples, filtered by a fourth-order Butterworth: two sections with
  // Q = 0.5412 and 1.3066) is made a chunk of the music at a time and kept only as far back as
  // the earliest window still needs.
  Biquad s1(cutoff_hz, rate, 0.5411961), s2(cutoff_hz, rate, 1.3065630);
  std::deque<float> low;  // band values [first_kept, first_kept + low.size())
  long first_kept = 0;
  std::size_t made = 0;  // band values made so far
  constexpr std::size_t kChunkBlocks = 16384;
  std::vector<float> chunk;
  const auto power = [&](long i) {
    const double v = low[std::size_t(i - first_kept)];
    return v * v;
  };
  struct Window {
    long a = 0, b = 0;  // [a, b) within [0, n)
    double sum = 0.0;
  };
  Window after_window, before_window;
  const auto mean_power = [&](Window& w, long to_a, long to_b) {
    to_a = std::clamp(to_a, 0L, long(n)), to_b = std::clamp(to_b, 0L, long(n));
    for (; w.b < to_b; ++w.b) w.sum += power(w.b);
    for (; w.a < to_a; ++w.a) w.sum -= power(w.a);
    return w.b > w.a ? std::max(0.0, w.sum) / double(w.b - w.a) : 0.0;
  };
  std::size_t f = 0;
  while (f < frames) {
    const long c = long(f * std::size_t(hop) / kBlock);
    const long needed = std::min(long(n), c + at(0.08));  // the after window's end
    if (long(made) < needed) {                            // the next chunk of the band
      const std::size_t blocks = std::min(kChunkBlocks, n - made);
      audio.read(long(made * kBlock), long(blocks * kBlock), chunk);
      for (std::size_t i = 0; i < blocks; ++i) {
        float sum = 0.0f;
        const float* x = chunk.data() + i * kBlock;
        for (int j = 0; j < kBlock; ++j) sum += x[j];
        low.push_back(float(s2(s1(sum / kBlock))));
      }
      made += blocks;
      continue;
    }
    const double after = std::sqrt(mean_power(after_window, c + at(0.02), c + at(0.08)));
    const double before = std::sqrt(mean_power(before_window, c - at(0.06), c - at(0.01)));
    rise[f] = float(std::max(0.0, after - before));
    // Values no window will read again.
    const long keep_from = std::min(after_window.a, before_window.a);
    while (first_kept < keep_from && !low.empty()) low.pop_front(), ++first_kept;
    ++f;
  }
  return rise;
}

}  // namespace kp
