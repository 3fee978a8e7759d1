// mir_eval.beat.continuity, kept apart from the other metrics because of its length.
#include <algorithm>
#include <cmath>
#include <limits>

#include "eval/beat_metrics.h"

namespace kp {
namespace {

// Python's v[i] for i in [-n, n): mir_eval indexes with i - 1 at i = 0 in edge cases, which
// wraps to the last element; reproducing that keeps the scores identical.
double at(const std::vector<double>& v, long i) {
  return v[std::size_t(i < 0 ? i + long(v.size()) : i)];
}

// Whether each estimated beat is correct against one reference variation (mir_eval's loop).
std::vector<int> beat_successes(const std::vector<double>& ref, const std::vector<double>& est,
                                double phase_threshold, double period_threshold) {
  const long n_ref = long(ref.size()), n_est = long(est.size());
  const long n = std::max(n_ref, n_est);
  std::vector<int> used(std::size_t(n), 0), success(std::size_t(n), 0);
  const double inf = std::numeric_limits<double>::infinity();
  for (long m = 0; m < n_est; ++m) {
    if (n_ref == 0) break;
    long nearest = 0;
    double min_difference = std::abs(est[std::size_t(m)] - ref[0]);
    for (long i = 1; i < n_ref; ++i) {
      const double diff = std::abs(est[std::size_t(m)] - ref[std::size_t(i)]);
      if (diff < min_difference) min_difference = diff, nearest = i;
    }
    if (used[std::size_t(nearest)] != 0) continue;
    double phase = 0.0, period = 0.0;
    if (m == 0 || nearest == 0) {
      const double ref_interval = nearest + 1 < n_ref
                                      ? ref[std::size_t(nearest + 1)] - ref[std::size_t(nearest)]
                                      : ref[std::size_t(nearest)] - at(ref, nearest - 1);
      if (ref_interval == 0.0)
        phase = min_difference == 0.0 ? 1.0 : inf;
      else
        phase = std::abs(min_difference / ref_interval);
      const double est_interval = m + 1 < n_est ? est[std::size_t(m + 1)] - est[std::size_t(m)]
                                                : est[std::size_t(m)] - at(est, m - 1);
      if (ref_interval == 0.0)
        period = est_interval == 0.0 ? 0.0 : inf;
      else
        period = std::abs(1.0 - est_interval / ref_interval);
    } else {
      const double ref_interval = ref[std::size_t(nearest)] - ref[std::size_t(nearest - 1)];
      phase = std::abs(min_difference / ref_interval);
      const double est_interval = est[std::size_t(m)] - est[std::size_t(m - 1)];
      period = std::abs(1.0 - est_interval / ref_interval);
    }
    if (phase < phase_threshold && period < period_threshold) {
      used[std::size_t(nearest)] = 1;
      success[std::size_t(m)] = 1;
    }
  }
  return success;
}

}  // namespace

BeatContinuity beat_continuity(const std::vector<double>& reference,
                               const std::vector<double>& estimate, double phase_threshold,
                               double period_threshold) {
  beat_metrics_detail::validate(reference);
  beat_metrics_detail::validate(estimate);
  BeatContinuity result;
  if (reference.size() <= 1 || estimate.size() <= 1) return result;
  std::vector<double> continuous, total;
  for (const auto& ref : beat_metrics_detail::reference_variations(reference)) {
    const std::vector<int> ok = beat_successes(ref, estimate, phase_threshold, period_threshold);
    long longest = 0, run = 0, sum = 0;
    for (int v : ok) {
      run = v ? run + 1 : 0;
      longest = std::max(longest, run);
      sum += v;
    }
    continuous.push_back(double(longest) / double(ok.size()));
    total.push_back(double(sum) / double(ok.size()));
  }
  result.cmlc = continuous[0];
  result.cmlt = total[0];
  result.amlc = *std::max_element(continuous.begin(), continuous.end());
  result.amlt = *std::max_element(total.begin(), total.end());
  return result;
}

}  // namespace kp
