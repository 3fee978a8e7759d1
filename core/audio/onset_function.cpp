#include "audio/onset_function.h"

#include <algorithm>

namespace kp {

float onset_sum(const float* prev, const float* cur, const float* next, int bins) {
  if (bins <= 0) return 0.0f;
  float sum = 0.0f;
  for (int f = 0; f < bins; ++f) {
    float p = prev[f];  // eq. 2: the previous frame at f and its two neighbours
    if (f > 0) p = std::max(p, prev[f - 1]);
    if (f + 1 < bins) p = std::max(p, prev[f + 1]);
    const float a = cur[f], b = next[f];
    // eq. 1: a rise that lasts over frames t and t+1, measured from the previous maximum.
    if (std::min(a, b) >= p) sum += std::max(a, b) - p;
  }
  return sum;
}

// Where the onset is relative to the frame t at which D(t) peaks. Eq. 1 compares frame t-1 with
// frames t and t+1, so a sound that starts between the centres of frames t and t+1 already
// shows in D(t), and in D(t-1) as well when it is shorter than a hop:
// - a sustained onset (a note, a drum with a decay longer than a hop) at t + u*hop makes D rise
//   over t-1, t, t+1 with the interpolated peak within a few samples of the onset (measured on
//   plucked strings and drums: -4 to -50 samples at hop 256);
// - an impulse (a click) shows in p(t) only, so D(t-1) = D(t): the interpolated peak is 0.5 to 1
//   hop early (measured: -200 samples at hop 256, at 22.05 to 48 kHz).
// The correction is 3/8 of a hop, between the two, so that neither is off by more than ~100
// samples (4.5 ms at 22.05 kHz); the default tracker then places each beat on the waveform's
// attack (attack_refinement.h).
double onset_latency_samples(int hop) { return 0.375 * hop; }

OnsetFunction onset_function(const Spectrogram& spectrogram, int hop, double sample_rate) {
  OnsetFunction d;
  d.frame_rate = spectrogram.frame_rate;
  d.first_time_s = spectrogram.first_frame_time_s + onset_latency_samples(hop) / sample_rate;
  const int bins = spectrogram.bins;
  const int frames = spectrogram.frames;
  d.values.assign(std::size_t(std::max(frames, 0)), 0.0f);
  const std::vector<float> silence(std::size_t(std::max(bins, 0)), 0.0f);
  for (int t = 0; t < frames; ++t) {
    const float* prev = t > 0 ? &spectrogram.power[std::size_t(t - 1) * bins] : silence.data();
    const float* cur = &spectrogram.power[std::size_t(t) * bins];
    const float* next = t + 1 < frames ? &spectrogram.power[std::size_t(t + 1) * bins] : silence.data();
    d.values[std::size_t(t)] = onset_sum(prev, cur, next, bins);
  }
  return d;
}

}  // namespace kp
