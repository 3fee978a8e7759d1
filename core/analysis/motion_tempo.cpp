#include "analysis/motion_tempo.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "audio/beat_tracker.h"
#include "audio/tempo_estimator.h"

namespace kp {
namespace {

// Autocorrelation windows of 8 s (as for music) every 0.5 s, each up to a lag of 4 s: at 70 BPM
// that is four beats, enough for stops two to four beats apart to show their common period.
constexpr double kWindowS = 8.0;
constexpr double kLagSpanS = 4.0;
// Half-width of a comb tooth, in periods.
constexpr double kToothHalfWidth = 0.1;
// How far the local tempo may stray from the dance's metrical level (a factor either way).
constexpr double kLevelSpan = 1.3;
// What the motion's tempo path pays per 1 % step between windows (music: 0.04). Ten times the
// music's: a window holds only a few stops, and near the ends of a dance they can make a wrong
// tempo score well (an accelerando's last 2.5 s drifted to 102 BPM at 0.04 in a test); on the
// development seeds F1 0.985 / 0.984 / 0.994 at 0.04, 0.989 / 0.985 / 0.994 at 0.15 to 1.0.
constexpr double kMotionChangeCost = 0.4;
// The slowest tempo of stops searched for the metrical level: a 2-s period, four beats at
// 120 BPM. Slower, the phrase structure (peaks at 18 and 26 BPM on two development seeds) can win.
constexpr double kSlowestStopBpm = 30.0;
// A finer level is the beat when its summed comb score is at least this share of the best.
// Measured on development seeds 6000-6023, 7000-7023 and 8000-8023: the beat scores 0.28-1.0 of
// the best, twice the beat at most 0.15.
constexpr double kFinerLevelShare = 0.22;
// A multiple's score is the best within this (log) distance of it, about ±10 %: an accelerando
// of 15 % smears each level over ±7 %.
constexpr double kMultipleTolerance = 0.1;

}  // namespace

std::vector<float> stop_pulse(const StillnessCurve& stillness, double half_window_s) {
  return detrended_novelty(stillness.values, std::lround(half_window_s * stillness.rate));
}

StopComb::StopComb(const std::vector<double>& periods, int lags, int min_lag)
    : teeth_(periods.size()),
      weight_sum_(periods.size(), 0.0),
      lags_(lags),
      min_lag_(std::max(1, min_lag)) {
  for (std::size_t j = 0; j < periods.size(); ++j) {
    const double p = periods[j];
    for (int L = min_lag_; L < lags_; ++L) {
      const double m = std::round(L / p);
      if (m < 1.0) continue;
      const double d = (L / p - m) / kToothHalfWidth;
      if (std::fabs(d) >= 1.0) continue;
      // A raised-cosine tooth: smooth in the period, so neighbouring candidates score alike.
      const float w = float(0.5 * (1.0 + std::cos(std::numbers::pi * d)));
      teeth_[j].push_back({L, w});
      weight_sum_[j] += w;
    }
  }
}

void StopComb::operator()(const double* r, int lags, double* obs) const {
  const int hi = std::min(lags, lags_);
  std::vector<double> q(r + min_lag_, r + std::max(min_lag_, hi));
  if (q.empty()) {
    std::fill(obs, obs + teeth_.size(), 0.0);
    return;
  }
  std::vector<double> sorted = q;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2),
                   sorted.end());
  const double base = sorted[sorted.size() / 2];
  double mean = 0.0;
  for (double& x : q) x = std::max(0.0, x - base), mean += x;
  mean /= double(q.size());
  for (std::size_t j = 0; j < teeth_.size(); ++j) {
    double s = 0.0;
    for (const Tooth& t : teeth_[j])
      if (t.lag < hi) s += t.weight * q[std::size_t(t.lag - min_lag_)];
    obs[j] =
        mean > 0.0 && weight_sum_[j] > 0.0 ? std::max(0.0, s / weight_sum_[j] / mean - 1.0) : 0.0;
  }
}

std::vector<double> motion_local_period_frames(const std::vector<float>& pulse, double rate,
                                               double min_bpm, double max_bpm,
                                               std::vector<TempoCandidate>* candidates) {
  if (!(rate > 0) || !(min_bpm > 0) || !(max_bpm > min_bpm)) return {};
  // First the dance's metrical level, from the comb's scores summed over all windows, searched
  // down to a quarter of the slowest tempo (not below kSlowestStopBpm): the stops' own period is
  // often twice the beat or more.
  LocalTempoSettings s;
  s.frame_rate = rate;
  s.min_bpm = std::max(kSlowestStopBpm, min_bpm / 4.0);
  s.max_bpm = max_bpm;
  s.window_s = kWindowS;
  s.lag_span_s = std::max(kLagSpanS, 1.5 * 60.0 / s.min_bpm);
  const std::vector<double> periods = tempo_candidate_periods(s);
  if (periods.empty()) return {};
  const int lags = int(std::ceil(s.lag_span_s * rate)) + 2;
  // Lags below half the fastest period are the stop's own width, not its recurrence.
  const int min_lag = int(std::lround(0.5 * periods.front()));
  const StopComb comb(periods, lags, min_lag);
  std::vector<double> pooled(periods.size(), 0.0);
  const auto pool = [&](const double* r, int n, double* obs) {
    comb(r, n, obs);
    const double best = *std::max_element(obs, obs + periods.size());
    if (best > 0.0)
      for (std::size_t j = 0; j < periods.size(); ++j) pooled[j] += obs[j] / best;
  };
  if (local_period_frames(pulse, s, pool).empty()) return {};
  const double top = *std::max_element(pooled.begin(), pooled.end());
  if (!(top > 0.0)) return {};
  // The stops' level: the best peak of the summed scores, not the slow end of the search (a
  // score still rising there belongs to the phrases, seen at 25 BPM on a development seed).
  std::size_t winner = std::size_t(std::max_element(pooled.begin(), pooled.end()) - pooled.begin());
  double peak = -1.0;
  for (std::size_t j = 0; j + 1 < pooled.size(); ++j)
    if (pooled[j] >= pooled[j + 1] && (j == 0 || pooled[j] >= pooled[j - 1]) && pooled[j] > peak)
      peak = pooled[j], winner = j;
  const double winner_bpm = 60.0 * rate / periods[winner];
  // The beat: of the multiples of the stops' tempo that the stops still support (whose comb
  // scores at least kFinerLevelShare of the best), the one nearest the tempo prior. A dancer
  // stops on every second, third or fourth beat, so the beat itself scores well below the stops'
  // own level but far above a level finer than the beat; which of the supported levels is the
  // beat the stops alone cannot tell when they all fall an even number of beats apart (a dance
  // stopping every beat at 60 BPM looks like one stopping every other beat at 120): the prior
  // decides, as a listener's preference for about 110 BPM does (bench/README.md, "Analysis").
  // The best candidate within kMultipleTolerance of `bpm`: {score, its tempo}; score -1 if none.
  const auto peak_near = [&](double bpm) {
    std::pair<double, double> best{-1.0, bpm};
    for (std::size_t j = 0; j < periods.size(); ++j) {
      const double b = 60.0 * rate / periods[j];
      if (std::fabs(std::log(b / bpm)) < kMultipleTolerance && pooled[j] > best.first)
        best = {pooled[j], b};
    }
    return best;
  };
  // Levels are nested: from the stops' level, either by twos (2, 4, 8) or by threes (3, 6, 12),
  // whichever its first step supports better; each step is taken while the stops support it, to
  // the best-scoring tempo near the multiple (an accelerando smears each level over ±7 %).
  const int step = peak_near(3.0 * winner_bpm).first > peak_near(2.0 * winner_bpm).first ? 3 : 2;
  std::vector<double> levels = {winner_bpm};
  std::vector<double> level_scores = {pooled[winner]};
  for (;;) {
    const auto [score, bpm] = peak_near(step * levels.back());
    if (score < kFinerLevelShare * top) break;
    levels.push_back(bpm);
    level_scores.push_back(score);
  }
  if (candidates) {
    candidates->clear();
    for (std::size_t i = 0; i < levels.size(); ++i)
      if (levels[i] >= min_bpm && levels[i] <= max_bpm)
        candidates->push_back({levels[i], std::clamp(level_scores[i] / top, 0.0, 1.0)});
  }
  double level_bpm = 0.0;
  for (double bpm : levels) {
    if (bpm < min_bpm || bpm > max_bpm) continue;
    if (!(level_bpm > 0.0) ||
        std::fabs(std::log(bpm / s.prior_bpm)) < std::fabs(std::log(level_bpm / s.prior_bpm)))
      level_bpm = bpm;
  }
  // No supported level inside the range: the first level of the chain inside it.
  for (double bpm = levels.back(); !(level_bpm > 0.0) && bpm <= max_bpm; bpm *= step)
    if (bpm >= min_bpm) level_bpm = bpm;
  if (!(level_bpm > 0.0)) return {};
  // Then the tempo over time at that level: within kLevelSpan of it either way (an accelerando or
  // a ritardando that large stays followed; a jump to another metrical level cannot happen).
  LocalTempoSettings narrow = s;
  narrow.prior_octaves = 1e3;  // the level is chosen: no pull towards the prior within it
  narrow.change_cost = kMotionChangeCost;
  narrow.min_bpm = std::max(min_bpm, level_bpm / kLevelSpan);
  narrow.max_bpm = std::min(max_bpm, level_bpm * kLevelSpan);
  if (!(narrow.max_bpm > narrow.min_bpm)) return {};
  const std::vector<double> narrow_periods = tempo_candidate_periods(narrow);
  const StopComb narrow_comb(narrow_periods, lags, int(std::lround(0.5 * narrow_periods.front())));
  return local_period_frames(pulse, narrow, [&narrow_comb](const double* r, int n, double* obs) {
    narrow_comb(r, n, obs);
  });
}

}  // namespace kp
