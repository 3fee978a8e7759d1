#include "audio/onset_function.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace kp {

namespace {

inline float onset_component(float p, float a, float b) {
  // eq. 1: a rise that lasts over frames t and t+1, measured from the previous maximum.
  return std::min(a, b) >= p ? std::max(a, b) - p : 0.0f;
}

inline float interior_component(const float* prev, const float* cur, const float* next, int f) {
  return onset_component(std::max(prev[f], std::max(prev[f - 1], prev[f + 1])), cur[f], next[f]);
}

}  // namespace

// This runs for every bin of every frame (513 x 103,000 times for ten minutes at 44.1 kHz), so
// the interior bins go four at a time with SSE (part of every x86-64 CPU). GCC does not
// vectorise the scalar form: without -fno-trapping-math it will not turn its conditional into a
// mask. Other CPUs take the scalar loop, which gives the same values.
float onset_sum(const float* prev, const float* cur, const float* next, int bins) {
  if (bins <= 0) return 0.0f;
  if (bins == 1) return onset_component(prev[0], cur[0], next[0]);
  // The edge bins have one neighbour (eq. 2).
  float sum =
      onset_component(std::max(prev[0], prev[1]), cur[0], next[0]) +
      onset_component(std::max(prev[bins - 1], prev[bins - 2]), cur[bins - 1], next[bins - 1]);
  int f = 1;
#if defined(__SSE2__)
  __m128 acc = _mm_setzero_ps();
  for (; f + 4 <= bins - 1; f += 4) {
    const __m128 p = _mm_max_ps(_mm_loadu_ps(prev + f),
                                _mm_max_ps(_mm_loadu_ps(prev + f - 1), _mm_loadu_ps(prev + f + 1)));
    const __m128 a = _mm_loadu_ps(cur + f), b = _mm_loadu_ps(next + f);
    const __m128 rise = _mm_sub_ps(_mm_max_ps(a, b), p);
    acc = _mm_add_ps(acc, _mm_and_ps(_mm_cmpge_ps(_mm_min_ps(a, b), p), rise));
  }
  float lanes[4];
  _mm_storeu_ps(lanes, acc);
  sum += (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
#endif
  for (; f < bins - 1; ++f) sum += interior_component(prev, cur, next, f);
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
double onset_latency_samples(int hop) {
  return 0.375 * hop;
}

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
    const float* next =
        t + 1 < frames ? &spectrogram.power[std::size_t(t + 1) * bins] : silence.data();
    d.values[std::size_t(t)] = onset_sum(prev, cur, next, bins);
  }
  return d;
}

}  // namespace kp
