#include "audio/tempo_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "audio/peak_interpolation.h"

namespace kp {

double autocorrelation_period(const std::vector<float>& d, double min_lag, double max_lag) {
  const long T = long(d.size());
  const long lo = std::max(1L, long(std::floor(min_lag)));
  const long hi = std::min(T - 1, long(std::ceil(max_lag)));
  if (lo > hi) return 0.0;
  // R(tau) for lo-1 .. hi+1 so that the interpolation at the range's ends has both neighbours.
  std::vector<double> r(std::size_t(hi + 2), 0.0);
  for (long tau = std::max(1L, lo - 1); tau <= std::min(T - 1, hi + 1); ++tau) {
    double s = 0.0;
    for (long t = 0; t + tau < T; ++t) s += double(d[std::size_t(t)]) * d[std::size_t(t + tau)];
    r[std::size_t(tau)] = s / double(T);
  }
  long best = -1;
  double best_r = 0.0;
  for (long tau = lo; tau <= hi; ++tau)
    if (r[std::size_t(tau)] > best_r) best_r = r[std::size_t(tau)], best = tau;
  if (best < 0) return 0.0;
  return refined_peak(r, std::size_t(best));
}

namespace {

// R at a fractional lag, by linear interpolation between integer lags.
double lag_value(const double* r, int lags, double lag) {
  if (lag < 0.0 || lag > lags - 1) return 0.0;
  const int i = std::min(int(lag), lags - 2);
  const double a = lag - i;
  return r[i] * (1.0 - a) + r[i + 1] * a;
}

// Dot product in eight independent lanes, so that the compiler vectorises it.
float dot(const float* a, const float* b, long n) {
  float lanes[8] = {};
  long i = 0;
  for (; i + 8 <= n; i += 8)
    for (int k = 0; k < 8; ++k) lanes[k] += a[i + k] * b[i + k];
  float sum = 0.0f;
  for (; i < n; ++i) sum += a[i] * b[i];
  for (float l : lanes) sum += l;
  return sum;
}

// Tempo candidates spaced by 1 % in tempo.
constexpr double kCandidateRatio = 1.01;

}  // namespace

std::vector<double> tempo_candidate_periods(const LocalTempoSettings& s) {
  if (!(s.frame_rate > 0.0) || !(s.min_bpm > 0.0) || !(s.max_bpm > s.min_bpm)) return {};
  const double min_period = 60.0 * s.frame_rate / s.max_bpm;
  const double max_period = 60.0 * s.frame_rate / s.min_bpm;
  const int candidates =
      int(std::floor(std::log(max_period / min_period) / std::log(kCandidateRatio))) + 1;
  std::vector<double> period(static_cast<std::size_t>(candidates));
  for (int j = 0; j < candidates; ++j)
    period[std::size_t(j)] = min_period * std::pow(kCandidateRatio, j);
  return period;
}

std::vector<double> local_period_frames(const std::vector<float>& novelty,
                                        const LocalTempoSettings& s,
                                        const PeriodObservation& observe) {
  const long T = long(novelty.size());
  if (T < 4 || !(s.frame_rate > 0.0) || !(s.min_bpm > 0.0) || !(s.max_bpm > s.min_bpm)) return {};
  const double max_period = 60.0 * s.frame_rate / s.min_bpm;
  const int lags = s.lag_span_s > 0.0
                       ? int(std::ceil(s.lag_span_s * s.frame_rate)) + 2
                       : int(std::ceil(2.0 * max_period)) + 2;  // R(tau) and R(2 tau)
  const int step = std::max(1, int(std::lround(s.step_s * s.frame_rate)));
  const int blocks = int((T + step - 1) / step);
  const int half_window = std::max(1, int(std::lround(0.5 * s.window_s / s.step_s)));

  // Block sums B[b][L] = sum over the frames t of block b of n(t) n(t + L): a window's
  // autocorrelation is then the sum of its blocks, which costs T * lags once instead of once per
  // window.
  std::vector<float> block(std::size_t(blocks) * lags, 0.0f);
  for (int b = 0; b < blocks; ++b) {
    const long t0 = long(b) * step, t1 = std::min(T, t0 + step);
    float* row = &block[std::size_t(b) * lags];
    for (int L = 0; L < lags; ++L) {
      const long end = std::min(t1, T - L);
      row[L] = end > t0 ? dot(novelty.data() + t0, novelty.data() + t0 + L, end - t0) : 0.0f;
    }
  }

  const std::vector<double> period = tempo_candidate_periods(s);
  const int candidates = int(period.size());
  std::vector<double> prior(static_cast<std::size_t>(candidates));
  for (int j = 0; j < candidates; ++j) {
    const double bpm = 60.0 * s.frame_rate / period[std::size_t(j)];
    const double octaves = std::log2(bpm / s.prior_bpm);
    prior[std::size_t(j)] =
        std::exp(-0.5 * octaves * octaves / (s.prior_octaves * s.prior_octaves));
  }

  // Observation per block and candidate: the windowed autocorrelation at tau plus half of it
  // at 2 tau (a beat level repeats at twice its period too, a sub-beat level does not), weighted
  // by the prior and scaled to the window's best candidate.
  std::vector<double> obs(std::size_t(blocks) * candidates, 0.0);
  std::vector<double> window(static_cast<std::size_t>(lags));
  std::vector<char> active(std::size_t(blocks), 0);
  for (int b = 0; b < blocks; ++b) {
    std::fill(window.begin(), window.end(), 0.0);
    for (int k = std::max(0, b - half_window); k <= std::min(blocks - 1, b + half_window); ++k)
      for (int L = 0; L < lags; ++L) window[std::size_t(L)] += block[std::size_t(k) * lags + L];
    double best = 0.0;
    double* o = &obs[std::size_t(b) * candidates];
    if (observe) observe(window.data(), lags, o);
    for (int j = 0; j < candidates; ++j) {
      double v = o[j];
      if (!observe) {
        const double p = period[std::size_t(j)];
        v = lag_value(window.data(), lags, p) + 0.5 * lag_value(window.data(), lags, 2.0 * p);
      }
      o[j] = std::max(0.0, v) * prior[std::size_t(j)];
      best = std::max(best, o[j]);
    }
    if (best > 0.0) {
      active[std::size_t(b)] = 1;
      for (int j = 0; j < candidates; ++j) o[j] /= best;
    }
  }
  if (std::find(active.begin(), active.end(), 1) == active.end()) return {};

  // Viterbi: reward the observation, charge for every 1 % step of tempo change between blocks.
  const double change_cost = s.change_cost;
  constexpr int kMaxStep = 16;  // at most 16 % per block: a change beyond that takes two blocks
  // ... except a jump of an octave (the same pulse, counted at another metrical level), which
  // must not drag through the tempi between: it costs as much as 12 % of gradual change.
  const int octave = int(std::lround(std::log(2.0) / std::log(kCandidateRatio)));
  const double octave_cost = 0.5;
  std::vector<double> score(static_cast<std::size_t>(candidates), 0.0);
  std::vector<double> next(static_cast<std::size_t>(candidates), 0.0);
  std::vector<int> back(std::size_t(blocks) * candidates, 0);
  for (int j = 0; j < candidates; ++j) score[std::size_t(j)] = obs[std::size_t(j)];
  for (int b = 1; b < blocks; ++b) {
    const double* o = &obs[std::size_t(b) * candidates];
    for (int j = 0; j < candidates; ++j) {
      double best = -std::numeric_limits<double>::infinity();
      int arg = j;
      for (int i = std::max(0, j - kMaxStep); i <= std::min(candidates - 1, j + kMaxStep); ++i) {
        const double v = score[std::size_t(i)] - change_cost * std::abs(i - j);
        if (v > best) best = v, arg = i;
      }
      for (int i : {j - octave, j + octave}) {
        if (i < 0 || i >= candidates) continue;
        const double v = score[std::size_t(i)] - octave_cost;
        if (v > best) best = v, arg = i;
      }
      next[std::size_t(j)] = best + o[j];
      back[std::size_t(b) * candidates + j] = arg;
    }
    score.swap(next);
  }
  std::vector<int> path(static_cast<std::size_t>(blocks));
  path[std::size_t(blocks - 1)] = int(std::max_element(score.begin(), score.end()) - score.begin());
  for (int b = blocks - 1; b > 0; --b)
    path[std::size_t(b - 1)] = back[std::size_t(b) * candidates + path[std::size_t(b)]];

  // Per frame, interpolated between block centres.
  std::vector<double> out(static_cast<std::size_t>(T));
  for (long t = 0; t < T; ++t) {
    const double x = (double(t) - 0.5 * (step - 1)) / step;
    const int b0 = std::clamp(int(std::floor(x)), 0, blocks - 1);
    const int b1 = std::min(b0 + 1, blocks - 1);
    const double a = std::clamp(x - b0, 0.0, 1.0);
    out[std::size_t(t)] = period[std::size_t(path[std::size_t(b0)])] * (1.0 - a) +
                          period[std::size_t(path[std::size_t(b1)])] * a;
  }
  return out;
}

}  // namespace kp
