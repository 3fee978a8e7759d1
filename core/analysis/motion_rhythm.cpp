#include "analysis/motion_rhythm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/motion_tempo.h"
#include "audio/beat_tracker.h"
#include "audio/tempo_estimator.h"

namespace kp {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

StillnessCurve stillness_curve(const SpeedCurves& speeds, const SpeedScale& scale) {
  StillnessCurve c;
  if (speeds.frame_count <= 0 || speeds.frame_rate <= 0) return c;
  const int k = std::max(1, int(std::lround(speeds.frame_rate / kStillnessRate)));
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
                            double max_bpm, const std::vector<BodyPulse>& body) {
  BeatTrack track;
  const StillnessCurve c = stillness_curve(speeds, scale);
  if (c.values.size() < 8 || !(max_bpm > min_bpm) || !(min_bpm > 0)) return track;
  std::vector<float> pulse = stop_pulse(c);
  for (const BodyPulse& b : body) {
    const float w = float(body_pulse_weight(b.periodicity));
    if (w > 0.0f && b.values.size() == pulse.size())
      for (std::size_t i = 0; i < pulse.size(); ++i) pulse[i] += w * b.values[i];
  }
  std::vector<double> period =
      motion_local_period_frames(pulse, c.rate, min_bpm, max_bpm, &track.tempo_candidates);
  // A body pulse's own tempo, offered beside the levels when none of them is within 4 % of it.
  for (const BodyPulse& b : body) {
    if (body_pulse_weight(b.periodicity) <= 0.0 || b.bpm < min_bpm || b.bpm > max_bpm) continue;
    const bool listed =
        std::any_of(track.tempo_candidates.begin(), track.tempo_candidates.end(),
                    [&](const TempoCandidate& t) { return std::fabs(t.bpm / b.bpm - 1.0) < 0.04; });
    if (!listed)
      track.tempo_candidates.push_back({b.bpm, b.periodicity, body_rhythm_key(b.rhythm)});
  }
  if (period.empty()) return track;
  // Beats by dynamic programming over the local tempo, as the music's default tracker does: the
  // stops pull the beats to them, the tempo carries the beats through the moves between stops.
  std::vector<double> frames = dp_beat_frames(pulse, period, kMotionTightness);
  if (frames.size() < 2) return track;
  // The tracker's beats stay on the whole samples of the pulse (10 ms): moving them onto the
  // stillness peaks nearby (the paper's Fig. 3) put fewer of them within the rule's window on the
  // development seeds (90 % instead of 96 % of the true beats), as a stop's peak is broad and the
  // parts' stops stray from the beat by their own timing errors.
  track.confidence =
      beat_confidence(pulse, std::max(1, int(std::lround(0.05 * median(period)))), frames);
  for (double f : frames) {
    track.times_s.push_back(c.first_time_s + f / c.rate);
    const std::size_t i = std::size_t(std::clamp(std::lround(f), 0L, long(period.size()) - 1));
    track.local_period_s.push_back(period[i] / c.rate);
  }
  std::vector<double> intervals;
  for (std::size_t k = 1; k < track.times_s.size(); ++k)
    intervals.push_back(track.times_s[k] - track.times_s[k - 1]);
  track.period_s = median(intervals);
  track.bpm = 60.0 / track.period_s;
  return track;
}

BeatTrack beats_from_tempo(double bpm, std::optional<double> first_beat_s, double start_s,
                           double end_s, const StillnessCurve* stillness) {
  BeatTrack track;
  if (!(bpm > 0) || !(end_s > start_s)) return track;
  const double period = 60.0 / bpm;
  // A tempo or a span no recording has (a session's tempo of 1e300, a music-only span at an
  // offset of 1e12 s) would not fit in memory: refused, as a stage refuses its input.
  if (!((end_s - start_s) / period < kMaxTypedBeats))
    throw std::invalid_argument("a tempo of " + std::to_string(bpm) + " BPM over " +
                                std::to_string(end_s - start_s) +
                                " s would make more than ten million beats");
  double phase = start_s;
  if (first_beat_s) {
    phase = *first_beat_s;
  } else if (stillness && stillness->rate > 0 && stillness->values.size() >= 8) {
    // The phase whose beat grid collects the most stops (the stop pulse: a long stillness is a
    // plateau there and does not pull the phase).
    const std::vector<float> pulse = stop_pulse(*stillness);
    const double pulse_s = double(stillness->values.size()) / stillness->rate;
    const int steps = std::max(1, int(std::lround(std::min(period, pulse_s) * stillness->rate)));
    double best = -1.0;
    for (int s = 0; s < steps; ++s) {
      const double offset = s / stillness->rate;
      double sum = 0.0;
      for (double t = offset; t < double(pulse.size()) / stillness->rate; t += period)
        sum += pulse[std::size_t(std::lround(t * stillness->rate)) % pulse.size()];
      if (sum > best) best = sum, phase = stillness->first_time_s + offset;
    }
  }
  // Beats before `phase` continue the grid backwards, so the first beat lies in [start, start+P).
  // (fmod is exact however far the phase lies: a first beat typed at 1e300 s still gives one.)
  double first = start_s + std::fmod(phase - start_s, period);
  if (first < start_s) first += period;
  if (!std::isfinite(first)) first = start_s;
  for (long k = 0; first + double(k) * period <= end_s + 1e-9; ++k)
    track.times_s.push_back(first + double(k) * period);
  track.period_s = period;
  track.bpm = bpm;
  track.confidence.assign(track.times_s.size(), 1.0);
  track.local_period_s.assign(track.times_s.size(), period);
  return track;
}

}  // namespace kp
