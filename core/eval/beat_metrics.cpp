#include "eval/beat_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace kp {

namespace beat_metrics_detail {

void validate(const std::vector<double>& beats) {
  for (std::size_t i = 0; i < beats.size(); ++i) {
    if (!std::isfinite(beats[i]) || beats[i] < 0.0)
      throw std::invalid_argument("beat times must be finite and non-negative");
    if (i > 0 && beats[i] < beats[i - 1])
      throw std::invalid_argument("beat times must be ascending");
  }
}

std::vector<std::vector<double>> reference_variations(const std::vector<double>& reference) {
  const std::size_t n = reference.size();
  // Twice the metric level: the references and the midpoints between them (numpy.interp).
  std::vector<double> doubled;
  for (std::size_t i = 0; i < n; ++i) {
    doubled.push_back(reference[i]);
    if (i + 1 < n) doubled.push_back((reference[i + 1] - reference[i]) * 0.5 + reference[i]);
  }
  std::vector<double> off_beat, half_odd, half_even;
  for (std::size_t i = 1; i < doubled.size(); i += 2) off_beat.push_back(doubled[i]);
  for (std::size_t i = 0; i < n; i += 2) half_odd.push_back(reference[i]);
  for (std::size_t i = 1; i < n; i += 2) half_even.push_back(reference[i]);
  return {reference, off_beat, doubled, half_odd, half_even};
}

}  // namespace beat_metrics_detail

using beat_metrics_detail::reference_variations;
using beat_metrics_detail::validate;

std::vector<double> trim_beats(const std::vector<double>& beats, double min_time_s) {
  std::vector<double> out;
  for (double b : beats)
    if (b >= min_time_s) out.push_back(b);
  return out;
}

double beat_f_measure(const std::vector<double>& reference, const std::vector<double>& estimate,
                      double window_s) {
  validate(reference);
  validate(estimate);
  if (reference.empty() || estimate.empty()) return 0.0;
  // Both sorted and every window the same width: matching each reference, in order, to the
  // earliest unmatched estimate within its window is a maximum matching (no later reference can
  // need an earlier estimate than an earlier reference does).
  std::size_t matched = 0, j = 0;
  for (double r : reference) {
    while (j < estimate.size() && r > estimate[j] + window_s) ++j;
    if (j < estimate.size() && r >= estimate[j] - window_s) {
      ++matched;
      ++j;
    }
  }
  const double precision = double(matched) / double(estimate.size());
  const double recall = double(matched) / double(reference.size());
  if (precision == 0.0 && recall == 0.0) return 0.0;
  return 2.0 * precision * recall / (precision + recall);
}

std::pair<double, double> beat_cemgil(const std::vector<double>& reference,
                                      const std::vector<double>& estimate, double sigma_s) {
  validate(reference);
  validate(estimate);
  if (reference.empty() || estimate.empty()) return {0.0, 0.0};
  std::vector<double> accuracy;
  for (const auto& ref : reference_variations(reference)) {
    double sum = 0.0;
    for (double r : ref) {
      double nearest = std::abs(r - estimate[0]);
      for (double e : estimate) nearest = std::min(nearest, std::abs(r - e));
      sum += std::exp(-(nearest * nearest) / (2.0 * sigma_s * sigma_s));
    }
    accuracy.push_back(sum / (0.5 * double(estimate.size() + ref.size())));
  }
  return {accuracy[0], *std::max_element(accuracy.begin(), accuracy.end())};
}

double beat_goto(const std::vector<double>& reference, const std::vector<double>& estimate,
                 double threshold, double mu, double sigma) {
  validate(reference);
  validate(estimate);
  if (reference.empty() || estimate.empty()) return 0.0;
  const std::size_t n = reference.size();
  std::vector<double> error(n, 1.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double previous = 0.5 * (reference[k] - reference[k - 1]);
    const double next = 0.5 * (reference[k + 1] - reference[k]);
    const double lo = reference[k] - previous, hi = reference[k] + next;
    int count = 0;
    double offset = 0.0;
    for (double e : estimate)
      if (e >= lo && e < hi) ++count, offset = e - reference[k];
    if (count == 1) error[k] = offset < 0 ? offset / previous : offset / next;
  }
  std::vector<std::size_t> incorrect;
  for (std::size_t k = 0; k < n; ++k)
    if (std::abs(error[k]) > threshold) incorrect.push_back(k);
  std::vector<double> track;
  bool have_track = false;
  if (incorrect.size() < 3) {
    // mir_eval takes error[first + 1 : last - 1] (its slice ends one short of the last correct).
    const long a = long(incorrect.front()) + 1, b = long(incorrect.back()) - 1;
    for (long k = a; k < b; ++k) track.push_back(error[std::size_t(k)]);
    have_track = true;
  } else {
    std::size_t longest = 0, start = 0;
    for (std::size_t i = 0; i + 1 < incorrect.size(); ++i)
      if (incorrect[i + 1] - incorrect[i] > longest)
        longest = incorrect[i + 1] - incorrect[i], start = i;
    if (double(longest) - 1.0 > 0.25 * (double(n) - 2.0)) {
      for (std::size_t k = incorrect[start]; k <= incorrect[start + 1]; ++k)
        track.push_back(error[k]);
      have_track = true;
    }
  }
  if (!have_track || track.size() < 2) return 0.0;  // numpy's mean/std of too few values is NaN
  double mean_abs = 0.0, mean = 0.0;
  for (double v : track) mean_abs += std::abs(v), mean += v;
  mean_abs /= double(track.size());
  mean /= double(track.size());
  double var = 0.0;
  for (double v : track) var += (v - mean) * (v - mean);
  const double std_dev = std::sqrt(var / double(track.size() - 1));
  return (mean_abs < mu && std_dev < sigma) ? 1.0 : 0.0;
}

double beat_p_score(const std::vector<double>& reference, const std::vector<double>& estimate,
                    double threshold) {
  validate(reference);
  validate(estimate);
  if (reference.size() <= 1 || estimate.size() <= 1) return 0.0;
  // Impulse trains at 100 Hz (indices ceil(100 t) after shifting the earliest beat to 0).
  const double offset = std::min(reference.front(), estimate.front());
  auto indices = [offset](const std::vector<double>& beats) {
    std::vector<long> idx;
    for (double b : beats) idx.push_back(long(std::ceil((b - offset) * 100.0)));
    idx.erase(std::unique(idx.begin(), idx.end()), idx.end());  // a train holds each index once
    return idx;
  };
  const std::vector<long> ref = indices(reference), est = indices(estimate);
  std::vector<double> intervals;
  for (std::size_t i = 1; i < ref.size(); ++i) intervals.push_back(double(ref[i] - ref[i - 1]));
  double median = 0.0;
  if (!intervals.empty()) {
    std::sort(intervals.begin(), intervals.end());
    const std::size_t m = intervals.size();
    median = m % 2 ? intervals[m / 2] : 0.5 * (intervals[m / 2 - 1] + intervals[m / 2]);
  }
  const long window = long(std::nearbyint(threshold * median));  // numpy.round: half to even
  // Sum of the cross-correlation over lags -window..window: the pairs that close.
  long pairs = 0;
  std::size_t lo = 0;
  for (long r : ref) {
    while (lo < est.size() && est[lo] < r - window) ++lo;
    for (std::size_t j = lo; j < est.size() && est[j] <= r + window; ++j) ++pairs;
  }
  return double(pairs) / double(std::max(reference.size(), estimate.size()));
}

namespace {

// Entropy of the histogram of each estimate's error relative to the local reference interval
// (mir_eval.beat._get_entropy, including its choice of interval at the first reference).
double error_entropy(const std::vector<double>& ref, const std::vector<double>& est, int bins) {
  const long n = long(ref.size());
  auto at = [&](long i) { return ref[std::size_t(i < 0 ? i + n : i)]; };
  std::vector<long> histogram(std::size_t(bins), 0);
  for (double e : est) {
    long closest = 0;
    for (long i = 1; i < n; ++i)
      if (std::abs(e - ref[std::size_t(i)]) < std::abs(e - ref[std::size_t(closest)])) closest = i;
    const double error = e - ref[std::size_t(closest)];
    double interval;
    if (closest == n - 1)
      interval = 0.5 * (at(n - 1) - at(n - 2));
    else if (error < 0)
      interval = 0.5 * (at(closest) - at(closest - 1));
    else
      interval = 0.5 * (at(closest + 1) - at(closest));
    double x = 0.5 * error / interval;
    // numpy.mod(x + 0.5, -1) + 0.5: into (-0.5, 0.5].
    const double a = x + 0.5;
    x = a - (-1.0) * std::floor(a / -1.0) + 0.5;
    // numpy.histogram over linspace(-0.5, 0.5, bins + 1); the last bin is closed.
    long k = long(std::floor((x + 0.5) * bins));
    auto edge = [bins](long i) { return -0.5 + double(i) * (1.0 / bins); };
    if (k >= 0 && k < bins && x < edge(k)) --k;
    if (k >= 0 && k + 1 < bins && x >= edge(k + 1)) ++k;
    if (k == bins && x <= 0.5) k = bins - 1;
    if (k >= 0 && k < bins) ++histogram[std::size_t(k)];
  }
  long total = 0;
  for (long c : histogram) total += c;
  double entropy = 0.0;
  for (long c : histogram)
    if (c > 0) {
      const double p = double(c) / double(total);
      entropy -= p * std::log2(p);
    }
  return entropy;
}

}  // namespace

double beat_information_gain(const std::vector<double>& reference,
                             const std::vector<double>& estimate, int bins) {
  validate(reference);
  validate(estimate);
  if (bins < 1) throw std::invalid_argument("information gain needs at least one bin");
  if (reference.size() <= 1 || estimate.size() <= 1) return 0.0;
  const double forward = error_entropy(reference, estimate, bins);
  const double backward = error_entropy(estimate, reference, bins);
  const double norm = std::log2(double(bins));
  return (norm - std::max(forward, backward)) / norm;
}

BeatScores evaluate_beats(const std::vector<double>& reference, const std::vector<double>& estimate,
                          double min_time_s) {
  const std::vector<double> ref = trim_beats(reference, min_time_s),
                            est = trim_beats(estimate, min_time_s);
  BeatScores s;
  s.f_measure = beat_f_measure(ref, est);
  std::tie(s.cemgil, s.cemgil_best) = beat_cemgil(ref, est);
  s.goto_score = beat_goto(ref, est);
  s.p_score = beat_p_score(ref, est);
  s.continuity = beat_continuity(ref, est);
  s.information_gain = beat_information_gain(ref, est);
  return s;
}

}  // namespace kp
