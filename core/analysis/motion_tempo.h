#pragma once
// The tempo of a dance read from its motion alone (docs/method.md "No music"): the pulse of its
// stops and a tempogram over it whose score knows that a dancer stops on some beats, not on all.
#include <vector>

#include "analysis/motion_rhythm.h"

namespace kp {

// Rate the stillness curve is sampled at (Hz): fine enough that a beat placed on a sample is
// within 5 ms, a tenth of the rule's narrowest window (±t_rhythm/10 at 140 BPM is 43 ms).
inline constexpr double kStillnessRate = 100.0;

// How strongly the motion's beat intervals follow the local period (dp_beat_frames): as for music.
inline constexpr double kMotionTightness = 100.0;

// The stops as a pulse: the stillness curve minus its mean over ±half_window_s, half-wave
// rectified, at unit RMS. A long stillness (the feet and the CoM while only the arms dance) is a
// plateau there, not a pulse, and the moment everything is still at once stands out.
std::vector<float> stop_pulse(const StillnessCurve& stillness, double half_window_s = 0.4);

// Scores of tempo candidates (periods in frames) against a window's autocorrelation r of the stop
// pulse: how much more of r (above its median) lies near the multiples of the period than on
// average, minus one (0: no better than chance). Near means within ±period/10, so every
// candidate's comb covers the same fifth of the lags and a finer metrical level earns nothing
// for being finer: it wins only if the pulse has stops between the coarser level's ones.
// A dancer stops on some beats only (two to four apart), so r has peaks at many multiples of the
// beat; twice the beat leaves the odd ones out, half the beat puts half its comb in between.
class StopComb {
public:
  // `periods` in frames (tempo_candidate_periods); lags from min_lag to lags - 1 are scored.
  StopComb(const std::vector<double>& periods, int lags, int min_lag);
  void operator()(const double* r, int lags, double* obs) const;

private:
  struct Tooth {
    int lag;
    float weight;
  };
  std::vector<std::vector<Tooth>> teeth_;  // per candidate
  std::vector<double> weight_sum_;
  int lags_ = 0, min_lag_ = 1;
};

// The local beat period (frames of `pulse`) at every frame, from the stop comb's tempogram and a
// path through it that favours slow tempo changes (local_period_frames). Empty when the pulse
// holds no periodicity in [min_bpm, max_bpm].
// When `candidates` is given, it receives the nested metrical levels the stops support within
// [min_bpm, max_bpm], each with its summed comb score relative to the best.
std::vector<double> motion_local_period_frames(const std::vector<float>& pulse, double rate,
                                               double min_bpm, double max_bpm,
                                               std::vector<TempoCandidate>* candidates = nullptr);

}  // namespace kp
