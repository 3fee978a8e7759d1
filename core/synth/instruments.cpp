#include "synth/instruments.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kp::synth {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::size_t clip_length(const std::vector<float>& out, std::size_t start, double seconds,
                        double rate) {
  if (start >= out.size()) return 0;
  return std::min(out.size() - start, std::size_t(std::max(0.0, seconds * rate)));
}

}  // namespace

void add_pluck(std::vector<float>& out, double sample_rate, std::size_t start, double frequency_hz,
               double amplitude, double ring_s, RandomSource& random) {
  const std::size_t length = clip_length(out, start, ring_s, sample_rate);
  if (length == 0 || frequency_hz <= 0) return;
  // Loop delay = period; the two-point average adds half a sample, the all-pass the fraction.
  const double delay = sample_rate / frequency_hz - 0.5;
  const int whole = std::max(2, int(std::floor(delay - 0.1)));
  const double fraction = delay - whole;
  const double c = (1.0 - fraction) / (1.0 + fraction);
  std::vector<float> line(static_cast<std::size_t>(whole));
  float previous = 0.0f;
  for (float& v : line) {  // a slightly low-passed noise burst: a softer, shamisen-like pluck
    const float x = float(random.uniform(-1.0, 1.0));
    v = 0.5f * (x + previous);
    previous = x;
  }
  // Decay per period so that the string falls by 60 dB over ring_s.
  const double loss = std::pow(10.0, -3.0 / (ring_s * frequency_hz));
  double ap_x = 0.0, ap_y = 0.0;
  std::size_t pos = 0;
  float last = line[0];
  for (std::size_t i = 0; i < length; ++i) {
    const float current = line[pos];
    out[start + i] += float(amplitude) * current;
    const double averaged = 0.5 * (current + last) * loss;
    last = current;
    const double y = c * averaged + ap_x - c * ap_y;
    ap_x = averaged;
    ap_y = y;
    line[pos] = float(y);
    pos = pos + 1 == line.size() ? 0 : pos + 1;
  }
}

void add_kick(std::vector<float>& out, double sample_rate, std::size_t start, double amplitude) {
  const std::size_t length = clip_length(out, start, 0.45, sample_rate);
  // Exponential envelopes by recurrence: one multiplication a sample instead of an exp().
  const double sweep_step = std::exp(-1.0 / (0.03 * sample_rate));
  const double decay_step = std::exp(-1.0 / (0.12 * sample_rate));
  double phase = 0.0, sweep = 1.0, decay = 1.0;
  for (std::size_t i = 0; i < length; ++i) {
    const double t = double(i) / sample_rate;
    phase += kTwoPi * (50.0 + 100.0 * sweep) / sample_rate;
    const double click = t < 0.003 ? (1.0 - t / 0.003) * 0.6 : 0.0;
    out[start + i] += float(amplitude * (std::sin(phase) * decay + click));
    sweep *= sweep_step;
    decay *= decay_step;
  }
}

void add_snare(std::vector<float>& out, double sample_rate, std::size_t start, double amplitude,
               RandomSource& random) {
  const std::size_t length = clip_length(out, start, 0.3, sample_rate);
  double previous_in = 0.0, high = 0.0;
  const double a = std::exp(-kTwoPi * 1000.0 / sample_rate);
  const double noise_step = std::exp(-1.0 / (0.07 * sample_rate));
  const double tone_step = std::exp(-1.0 / (0.04 * sample_rate));
  double noise_decay = 1.0, tone_decay = 1.0;
  for (std::size_t i = 0; i < length; ++i) {
    const double t = double(i) / sample_rate;
    const double noise = random.uniform(-1.0, 1.0);
    high = a * (high + noise - previous_in);
    previous_in = noise;
    const double tone = std::sin(kTwoPi * 190.0 * t) * tone_decay;
    out[start + i] += float(amplitude * (0.8 * high * noise_decay + 0.5 * tone));
    noise_decay *= noise_step;
    tone_decay *= tone_step;
  }
}

void add_hat(std::vector<float>& out, double sample_rate, std::size_t start, double amplitude,
             RandomSource& random) {
  const std::size_t length = clip_length(out, start, 0.12, sample_rate);
  const double step = std::exp(-1.0 / (0.025 * sample_rate));
  double previous = 0.0, decay = 1.0;
  for (std::size_t i = 0; i < length; ++i) {
    const double noise = random.uniform(-1.0, 1.0);
    out[start + i] += float(amplitude * 0.5 * (noise - previous) * decay);
    previous = noise;
    decay *= step;
  }
}

void add_drone(std::vector<float>& out, double sample_rate, std::size_t start, std::size_t end,
               double frequency_hz, double amplitude, double fade_s) {
  end = std::min(end, out.size());
  if (start >= end) return;
  const double fade = std::max(1.0, fade_s * sample_rate);
  const double span = double(end - start);
  for (std::size_t i = start; i < end; ++i) {
    const double k = double(i - start);
    // Raised-cosine swell in and out: no step anywhere, so no onset.
    const double in = k < fade ? 0.5 - 0.5 * std::cos(std::numbers::pi * k / fade) : 1.0;
    const double out_gain =
        span - k < fade ? 0.5 - 0.5 * std::cos(std::numbers::pi * (span - k) / fade) : 1.0;
    const double t = double(i) / sample_rate;
    const double v = std::sin(kTwoPi * frequency_hz * t) +
                     0.6 * std::sin(kTwoPi * 1.5 * frequency_hz * t) +
                     0.35 * std::sin(kTwoPi * 2.0 * frequency_hz * t);
    out[i] += float(amplitude * in * out_gain * v / 1.95);
  }
}

}  // namespace kp::synth
