#include "audio/beat_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "audio/peak_interpolation.h"

namespace kp {

std::vector<float> minus_local_mean(const std::vector<float>& c, long half_window) {
  const long T = long(c.size());
  const long half = std::max(1L, half_window);
  std::vector<double> prefix(std::size_t(T) + 1, 0.0);
  for (long t = 0; t < T; ++t)
    prefix[std::size_t(t) + 1] = prefix[std::size_t(t)] + c[std::size_t(t)];
  std::vector<float> d(c.size());
  for (long t = 0; t < T; ++t) {
    const long a = std::max(0L, t - half), b = std::min(T, t + half + 1);
    const double mean = (prefix[std::size_t(b)] - prefix[std::size_t(a)]) / double(b - a);
    d[std::size_t(t)] = float(c[std::size_t(t)] - mean);
  }
  return d;
}

std::vector<float> detrended_novelty(const std::vector<float>& c, long half_window) {
  std::vector<float> n = minus_local_mean(c, half_window);
  double sum2 = 0.0;
  for (float& v : n) {
    v = std::max(0.0f, v);
    sum2 += double(v) * v;
  }
  const double rms = std::sqrt(sum2 / double(std::max<std::size_t>(1, n.size())));
  if (rms > 0.0)
    for (float& v : n) v = float(v / rms);
  return n;
}

std::vector<double> paper_beat_frames(const std::vector<float>& d, double period) {
  const long T = long(d.size());
  if (!(period >= 1.0) || T == 0) return {};
  // eq. 4: R_DP(tau) = 1/T sum_t D(t) P(t + tau), P a unit pulse every `period` frames.
  long best_phase = 0;
  double best = -1.0;
  for (long phase = 0; phase < long(std::ceil(period)); ++phase) {
    double r = 0.0;
    for (double x = double(phase); x < double(T); x += period)
      r += d[std::size_t(std::min(T - 1, std::lround(x)))];
    if (r > best) best = r, best_phase = phase;
  }
  // Fig. 3: every predicted beat moves to the strongest onset near it.
  const long radius = std::max(1L, long(std::lround(0.15 * period)));
  std::vector<double> beats;
  for (double x = double(best_phase); x < double(T); x += period) {
    const long c = std::lround(x);
    long arg = -1;
    float peak = 0.0f;
    for (long t = std::max(0L, c - radius); t <= std::min(T - 1, c + radius); ++t)
      if (d[std::size_t(t)] > peak) peak = d[std::size_t(t)], arg = t;
    beats.push_back(arg < 0 ? x : refined_peak(d, std::size_t(arg)));
  }
  return beats;
}

std::vector<double> dp_beat_frames(const std::vector<float>& novelty,
                                   const std::vector<double>& period, double tightness) {
  const long T = long(novelty.size());
  if (T == 0 || period.size() != novelty.size()) return {};
  std::vector<float> score(static_cast<std::size_t>(T));
  std::vector<int> back(std::size_t(T), -1);
  // log of every interval the search can meet, so that the inner loop does no log().
  double longest = 0.0;
  for (double p : period) longest = std::max(longest, p);
  std::vector<float> log_interval(std::size_t(std::lround(2.0 * longest)) + 2, 0.0f);
  for (std::size_t k = 1; k < log_interval.size(); ++k)
    log_interval[k] = float(std::log(double(k)));
  for (long t = 0; t < T; ++t) {
    const double tau = period[std::size_t(t)];
    // Intervals from tau / 1.5 to 1.5 tau: beyond, the penalty (16 at tightness 100) exceeds
    // what any onset earns, and a gap is bridged by starting afresh instead.
    const long lo = std::max(0L, t - long(std::lround(1.5 * tau)));
    const long hi = t - long(std::lround(tau / 1.5));
    const float log_tau = float(std::log(tau));
    const float tight = float(tightness);
    float best = 0.0f;  // starting a new sequence here costs nothing and earns nothing
    int arg = -1;
    for (long p = lo; p <= hi; ++p) {
      const float l = log_interval[std::size_t(t - p)] - log_tau;
      const float v = score[std::size_t(p)] - tight * l * l;
      if (v > best) best = v, arg = int(p);
    }
    score[std::size_t(t)] = novelty[std::size_t(t)] + best;
    back[std::size_t(t)] = arg;
  }
  // The sequence ends at the best score within the last period.
  const long last_from = std::max(0L, T - 1 - long(std::lround(period.back())));
  long end = last_from;
  for (long t = last_from; t < T; ++t)
    if (score[std::size_t(t)] > score[std::size_t(end)]) end = t;
  std::vector<double> beats;
  for (long t = end; t >= 0; t = long(back[std::size_t(t)])) beats.push_back(double(t));
  std::reverse(beats.begin(), beats.end());
  return beats;
}

bool double_period_where_alternating(const std::vector<float>& d, const std::vector<double>& beats,
                                     int radius, const AlternationRule& rule, double max_period,
                                     std::vector<double>& period) {
  const std::size_t n = beats.size();
  if (n < 8 || period.empty()) return false;
  std::vector<double> strength(n, 0.0);
  const long T = long(d.size());
  for (std::size_t k = 0; k < n; ++k) {
    const long c = std::lround(beats[k]);
    for (long t = std::max(0L, c - radius); t <= std::min(T - 1, c + radius); ++t)
      strength[k] = std::max(strength[k], double(d[std::size_t(t)]));
  }
  // Per beat: does the window of 8 beats around it alternate?
  std::vector<char> alternating(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = std::min(n - 8, k >= 4 ? k - 4 : 0);
    double sum[2] = {0.0, 0.0};
    for (std::size_t i = a; i < a + 8; ++i) sum[i % 2] += strength[i];
    const double strong = std::max(sum[0], sum[1]), weak = std::min(sum[0], sum[1]);
    const double bpm =
        60.0 * rule.frame_rate /
        period[std::size_t(std::clamp(std::lround(beats[k]), 0L, long(period.size()) - 1))];
    const double ratio = bpm > rule.fast_bpm ? rule.fast_ratio : rule.ratio;
    alternating[k] = strong > 0.0 && weak < ratio * strong;
  }
  // Per frame: the flag of the beat nearest to it.
  const long F = long(period.size());
  std::vector<char> flag(std::size_t(F), 0);
  for (std::size_t k = 0; k < n; ++k) {
    const long lo = k == 0 ? 0 : std::lround(0.5 * (beats[k - 1] + beats[k]));
    const long hi = k + 1 == n ? F : std::lround(0.5 * (beats[k] + beats[k + 1]));
    for (long t = std::max(0L, lo); t < std::min(F, hi); ++t) flag[std::size_t(t)] = alternating[k];
  }
  // One decision per stretch of the tempo path without an octave-sized jump, by majority: the
  // level must not flip back and forth inside a stretch, and the path's own jump (where the
  // tempogram changed level by itself) is where the decision may change.
  const long span = std::max(1L, std::lround(3.0 * period[0]));
  bool changed = false;
  long start = 0;
  while (start < F) {
    long end = start + 1;
    auto jumps = [&](long t) {
      const double r = period[std::size_t(std::min(F - 1, t + span))] / period[std::size_t(t)];
      return r > 1.25 || r < 1.0 / 1.25;
    };
    while (end < F && !jumps(end)) ++end;
    end = std::min(F, end + span / 2);
    long votes = 0;
    for (long t = start; t < end; ++t) votes += flag[std::size_t(t)];
    if (2 * votes > end - start)
      for (long t = start; t < end; ++t)
        if (2.0 * period[std::size_t(t)] <= max_period)
          period[std::size_t(t)] *= 2.0, changed = true;
    start = end;
  }
  return changed;
}

std::size_t nearest_index(const std::vector<double>& sorted, double t) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), t);
  std::size_t k = std::size_t(it - sorted.begin());
  if (k == sorted.size() || (k > 0 && t - sorted[k - 1] < sorted[k] - t)) --k;
  return k;
}

void snap_to_peaks(const std::vector<float>& d, int radius, std::vector<double>& beats) {
  const long T = long(d.size());
  for (double& b : beats) {
    const long c = std::clamp(std::lround(b), 0L, std::max(0L, T - 1));
    long arg = -1;
    float peak = 0.0f;
    for (long t = std::max(0L, c - radius); t <= std::min(T - 1, c + radius); ++t)
      if (d[std::size_t(t)] > peak) peak = d[std::size_t(t)], arg = t;
    if (arg >= 0) b = refined_peak(d, std::size_t(arg));
  }
}

std::vector<double> beat_confidence(const std::vector<float>& d, int radius,
                                    const std::vector<double>& beats) {
  const long T = long(d.size());
  std::vector<double> peak(beats.size(), 0.0);
  for (std::size_t k = 0; k < beats.size(); ++k) {
    const long c = std::lround(beats[k]);
    for (long t = std::max(0L, c - radius); t <= std::min(T - 1, c + radius); ++t)
      peak[k] = std::max(peak[k], double(d[std::size_t(t)]));
  }
  if (peak.empty()) return peak;
  // A typical beat's onset: the median over the beats where there is sound at all (more than a
  // hundredth of the loudest), so that a long silence after the music does not make it nothing.
  const double loudest = *std::max_element(peak.begin(), peak.end());
  std::vector<double> sorted;
  for (double p : peak)
    if (p > 0.01 * loudest) sorted.push_back(p);
  if (sorted.empty()) return std::vector<double>(peak.size(), 0.0);
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (double& p : peak) p = median > 0.0 ? std::clamp(p / median, 0.0, 1.0) : 0.0;
  return peak;
}

std::vector<bool> supported_beats(const std::vector<double>& confidence, double threshold,
                                  int min_run, double edge_threshold) {
  const std::size_t n = confidence.size();
  std::vector<bool> keep(n, true);
  std::size_t first = 0, last = n;
  while (first < n && confidence[first] < edge_threshold) keep[first++] = false;
  while (last > first && confidence[last - 1] < threshold) keep[--last] = false;
  std::size_t k = first;
  while (k < last) {
    if (confidence[k] >= threshold) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < last && confidence[end] < threshold) ++end;
    if (end - k >= std::size_t(min_run))
      for (std::size_t i = k; i < end; ++i) keep[i] = false;
    k = end;
  }
  return keep;
}

}  // namespace kp
