#pragma once
// Beat period from the onset function D(t): the paper's global autocorrelation (eq. 3), and a
// local tempo curve for music whose tempo drifts or changes (the paper's stated limitation).
#include <functional>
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
  double window_s = 8.0;       // span of each local autocorrelation
  double step_s = 0.5;         // distance between local estimates
  double prior_bpm = 110.0;    // centre of the log-normal tempo prior (resolves octave ties)
  double prior_octaves = 0.9;  // its standard deviation, in octaves
  double lag_span_s =
      0.0;  // each window's autocorrelation up to this lag (<= 0: 2 x slowest period)
  // What the tempo path pays for each 1 % step of tempo between consecutive windows.
  double change_cost = 0.04;
};

// The tempo candidates of the tempogram, as periods in frames: from the fastest tempo to the
// slowest in steps of 1 % of tempo.
std::vector<double> tempo_candidate_periods(const LocalTempoSettings& s);

// Scores every tempo candidate (tempo_candidate_periods order) against one window's
// autocorrelation r[0 .. lags): obs[j] >= 0, larger where candidate j explains r better. The
// tempogram multiplies it by the tempo prior.
using PeriodObservation = std::function<void(const double* r, int lags, double* obs)>;

// The local beat period (frames) at every frame of `novelty`, from a tempogram of windowed
// autocorrelations and a Viterbi path through it that favours slow tempo changes. Empty when
// the novelty holds no periodicity. `observe` scores the candidates of each window (empty: the
// music's score, R(tau) + R(2 tau) / 2).
std::vector<double> local_period_frames(const std::vector<float>& novelty,
                                        const LocalTempoSettings& s,
                                        const PeriodObservation& observe = {});

}  // namespace kp
