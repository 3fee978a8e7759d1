#include "audio/metrical_guard.h"

#include <algorithm>
#include <cmath>

namespace kp {
namespace {

double peak_near(const std::vector<float>& x, double at, int radius) {
  const long T = long(x.size());
  const long c = std::lround(at);
  double m = 0.0;
  for (long t = std::max(0L, c - radius); t <= std::min(T - 1, c + radius); ++t)
    m = std::max(m, double(x[std::size_t(t)]));
  return m;
}

// Autocorrelation of the mean-removed sequence at `lag`, normalised by its variance.
double correlation(const std::vector<double>& h, std::size_t lag) {
  const std::size_t n = h.size();
  if (n <= lag + 4) return 0.0;
  double mean = 0.0;
  for (double v : h) mean += v;
  mean /= double(n);
  double var = 0.0, c = 0.0;
  for (double v : h) var += (v - mean) * (v - mean);
  for (std::size_t k = 0; k + lag < n; ++k) c += (h[k] - mean) * (h[k + lag] - mean);
  if (!(var > 0.0)) return 0.0;
  return (c / double(n - lag)) / (var / double(n));
}

}  // namespace

double triple_grouping_factor(const std::vector<float>& strength, const std::vector<double>& beats,
                              const std::vector<double>& local_period,
                              const MetricalGuardSettings& s) {
  if (beats.size() < 16 || local_period.empty() || !(s.frame_rate > 0)) return 1.0;
  // The half-period level: each beat and the midpoint after it.
  std::vector<double> h;
  for (std::size_t k = 0; k + 1 < beats.size(); ++k) {
    h.push_back(peak_near(strength, beats[k], s.radius));
    h.push_back(peak_near(strength, 0.5 * (beats[k] + beats[k + 1]), s.radius));
  }
  const double c2 = correlation(h, 2), c3 = correlation(h, 3);
  if (!(c3 > c2 + s.grouping_margin && c3 > 0.2)) return 1.0;
  std::vector<double> sorted = local_period;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2),
                   sorted.end());
  const double grid_bpm = 60.0 * s.frame_rate / sorted[sorted.size() / 2];
  const double unit_bpm = 2.0 * grid_bpm, group_bpm = grid_bpm / 1.5;
  const bool unit_ok = unit_bpm <= s.max_bpm, group_ok = group_bpm >= s.min_bpm;
  if (unit_ok && (unit_bpm <= s.fast_beat_bpm || !group_ok)) return 0.5;
  if (group_ok) return 1.5;
  return 1.0;
}

BassPhase bass_phase(const std::vector<float>& bass, const std::vector<double>& beats,
                     const MetricalGuardSettings& s) {
  if (beats.size() < 8 || bass.empty()) return BassPhase::Unclear;
  double on = 0.0, mid = 0.0;
  for (std::size_t k = 0; k + 1 < beats.size(); ++k) {
    on += peak_near(bass, beats[k], s.radius);
    mid += peak_near(bass, 0.5 * (beats[k] + beats[k + 1]), s.radius);
  }
  if (mid > 0.0 && mid > s.bass_ratio * on) return BassPhase::Between;
  if (on > 0.0 && on > s.bass_on_beats_ratio * mid) return BassPhase::OnBeats;
  return BassPhase::Unclear;
}

double bar_contrast(const std::vector<double>& accent) {
  double best = 0.0;
  for (std::size_t m = 2; m <= 4; ++m) {
    const std::size_t bars = accent.size() / m;
    if (bars < 4) continue;
    std::vector<double> mean(m, 0.0);
    for (std::size_t k = 0; k < bars * m; ++k) mean[k % m] += accent[k] / double(bars);
    const std::size_t top = std::size_t(std::max_element(mean.begin(), mean.end()) - mean.begin());
    double mean_rest = 0.0;
    for (std::size_t j = 0; j < m; ++j)
      if (j != top) mean_rest += mean[j] / double(m - 1);
    // Each place's spread about its own mean (two passes: no cancellation).
    double var_top = 0.0, var_rest = 0.0;
    for (std::size_t k = 0; k < bars * m; ++k) {
      const double e = accent[k] - mean[k % m];
      (k % m == top ? var_top : var_rest) += e * e;
    }
    var_top /= double(bars);
    var_rest /= double(bars * (m - 1));
    // A pattern repeated exactly has no spread: its contrast is then very large, not nothing.
    const double se =
        std::max(std::sqrt(var_top / double(bars) + var_rest / double(bars * (m - 1))),
                 1e-9 * (std::abs(mean[top]) + std::abs(mean_rest)));
    const double t = (mean[top] - mean_rest) / se;
    if (std::isfinite(t)) best = std::max(best, t);
  }
  return best;
}

bool bar_between_beats(const std::vector<float>& strength, const std::vector<double>& beats,
                       const MetricalGuardSettings& s) {
  if (beats.size() < 17) return false;
  // Square roots of the onset strength, so that a few very loud notes do not decide it; at each
  // beat and at the midpoint after it.
  std::vector<double> on, mid, louder;
  for (std::size_t k = 0; k + 1 < beats.size(); ++k) {
    on.push_back(std::sqrt(peak_near(strength, beats[k], s.radius)));
    mid.push_back(std::sqrt(peak_near(strength, 0.5 * (beats[k] + beats[k + 1]), s.radius)));
    louder.push_back(std::max(on.back(), mid.back()));
  }
  // Only where the music plays: a silent or droning intro, or the end's silence, would add
  // positions with no onset at all to every place in the bar and hide the pattern.
  std::vector<double> sorted = louder;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2),
                   sorted.end());
  const double floor = 0.25 * sorted[sorted.size() / 2];
  std::size_t first = 0, last = louder.size();
  while (first < last && !(louder[first] >= floor)) ++first;
  while (last > first && !(louder[last - 1] >= floor)) --last;
  const auto span = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + std::ptrdiff_t(first), v.begin() + std::ptrdiff_t(last));
  };
  const double beats_bar = bar_contrast(span(on)), mids_bar = bar_contrast(span(mid));
  return mids_bar >= s.bar_contrast_min && mids_bar >= s.bar_contrast_ratio * beats_bar;
}

std::vector<double> shifted_by_half(const std::vector<double>& beats) {
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < beats.size(); ++k) out.push_back(0.5 * (beats[k] + beats[k + 1]));
  if (beats.size() >= 2)
    out.push_back(beats.back() + 0.5 * (beats.back() - beats[beats.size() - 2]));
  return out;
}

}  // namespace kp
