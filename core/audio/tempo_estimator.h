#pragma once
// Beat period from the onset function D(t): the paper's global autocorrelation (eq. 3), and a
// local tempo curve for music whose tempo drifts or changes (the paper's stated limitation).
#include <vector>

namespace kp {

// The lag in [min_lag, max_lag] frames maximising R_DD(tau) = 1/T sum_t D(t) D(t + tau)
// (eq. 3), refined to a fraction of a frame by parabolic interpolation. 0 when D has no
// periodicity at all (all zero, or shorter than min_lag).
double autocorrelation_period(const std::vector<float>& d, double min_lag, double max_lag);

struct LocalTempoSettings {
  double frame_rate = 0.0;  // frames of D per second
  double min_bpm = 60.0;
  double max_bpm = 200.0;
  double window_s = 8.0;    // span of each local autocorrelation
  double step_s = 0.5;      // distance between local estimates
  double prior_bpm = 110.0; // centre of the log-normal tempo prior (resolves octave ties)
};

// The local beat period (frames) at every frame of `novelty`, from a tempogram of windowed
// autocorrelations and a Viterbi path through it that favours slow tempo changes. Empty when
// the novelty holds no periodicity.
std::vector<double> local_period_frames(const std::vector<float>& novelty, const LocalTempoSettings& s);

}  // namespace kp
