#include "analysis/motion_rhythm.h"

#include <algorithm>
#include <cmath>

#include "audio/beat_tracker.h"
#include "audio/tempo_estimator.h"

namespace kp {
namespace {

std::vector<double> intervals_as_local_periods(const std::vector<double>& t, double fallback) {
  std::vector<double> p(t.size(), fallback);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool prev = i > 0, next = i + 1 < t.size();
    if (prev && next) p[i] = 0.5 * (t[i + 1] - t[i - 1]);
    else if (next) p[i] = t[i + 1] - t[i];
    else if (prev) p[i] = t[i] - t[i - 1];
  }
  return p;
}

}  // namespace

StillnessCurve stillness_curve(const SpeedCurves& speeds, const SpeedScale& scale) {
  StillnessCurve c;
  if (speeds.frame_count <= 0 || speeds.frame_rate <= 0) return c;
  const int k = std::max(1, int(std::lround(speeds.frame_rate / 50.0)));
  const int n = speeds.frame_count / k;
  c.rate = speeds.frame_rate / k;
  c.first_time_s = speeds.time(0) + 0.5 * (k - 1) / speeds.frame_rate;  // a block's centre
  c.values.assign(std::size_t(std::max(n, 0)), 0.0f);
  for (Part part : kAllParts) {
    const double ref = scale.reference[int(part)];
    const SpeedCurve& curve = speeds[part];
    if (!(ref > 0) || int(curve.speed.size()) < n * k) continue;
    const float inv = float(2.0 / ref);
    for (int j = 0; j < n; ++j) {
      float sum = 0.0f;
      for (int i = j * k; i < (j + 1) * k; ++i) {
        if (!curve.valid.empty() && !curve.valid[i]) continue;
        const float s = std::max(0.0f, 1.0f - curve.speed[i] * inv);
        sum += s * s;
      }
      c.values[j] += sum / float(k);
    }
  }
  return c;
}

BeatTrack beats_from_motion(const SpeedCurves& speeds, const SpeedScale& scale, double min_bpm,
                            double max_bpm) {
  BeatTrack track;
  StillnessCurve c = stillness_curve(speeds, scale);
  if (c.values.size() < 8) return track;
  // Minus its local mean (±0.4 s) and half-wave rectified: a long stillness (the feet and the CoM
  // while only the arms dance) is a plateau, not a pulse, and would otherwise make the
  // autocorrelation prefer its shortest lag.
  const int n = int(c.values.size());
  const int half = std::max(1, int(std::lround(0.4 * c.rate)));
  std::vector<double> prefix(std::size_t(n) + 1, 0.0);
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + c.values[i];
  std::vector<float> pulse(std::size_t(n), 0.0f);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - half), b = std::min(n, i + half + 1);
    pulse[i] = std::max(0.0f, float(c.values[i] - (prefix[b] - prefix[a]) / double(b - a)));
  }
  c.values = std::move(pulse);
  const double period = autocorrelation_period(c.values, 60.0 * c.rate / max_bpm, 60.0 * c.rate / min_bpm);
  if (!(period > 0.0)) return track;
  const std::vector<double> frames = paper_beat_frames(c.values, period);
  track.period_s = period / c.rate;
  track.bpm = 60.0 / track.period_s;
  for (double f : frames) track.times_s.push_back(c.first_time_s + f / c.rate);
  track.confidence = beat_confidence(c.values, 1, frames);
  track.local_period_s = intervals_as_local_periods(track.times_s, track.period_s);
  return track;
}

BeatTrack beats_from_tempo(double bpm, std::optional<double> first_beat_s, double start_s,
                           double end_s, const StillnessCurve* stillness) {
  BeatTrack track;
  if (!(bpm > 0) || !(end_s > start_s)) return track;
  const double period = 60.0 / bpm;
  double phase = start_s;
  if (first_beat_s) {
    phase = *first_beat_s;
  } else if (stillness && stillness->rate > 0 && !stillness->values.empty()) {
    // The phase whose beat grid collects the most stillness.
    const int steps = std::max(1, int(std::lround(period * stillness->rate)));
    double best = -1.0;
    for (int s = 0; s < steps; ++s) {
      const double offset = s / stillness->rate;
      double sum = 0.0;
      for (double t = offset; t < double(stillness->values.size()) / stillness->rate; t += period)
        sum += stillness->values[std::size_t(std::lround(t * stillness->rate)) %
                                 stillness->values.size()];
      if (sum > best) best = sum, phase = stillness->first_time_s + offset;
    }
  }
  // Beats before `phase` continue the grid backwards, so the first beat lies in [start, start+P).
  const double first = phase - std::floor((phase - start_s) / period) * period;
  for (long k = 0; first + double(k) * period <= end_s + 1e-9; ++k)
    track.times_s.push_back(first + double(k) * period);
  track.period_s = period;
  track.bpm = bpm;
  track.confidence.assign(track.times_s.size(), 1.0);
  track.local_period_s.assign(track.times_s.size(), period);
  return track;
}

}  // namespace kp
