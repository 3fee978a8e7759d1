#include "analysis/tap_tempo.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/file_error.h"

namespace kp {
namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Least-squares fit of t = a + k p over the taps within `tolerance` periods of the grid (a, p).
bool fit(const std::vector<double>& taps, double& a, double& p, double tolerance, int& used) {
  double sk = 0, st = 0, skk = 0, skt = 0;
  int n = 0;
  for (double t : taps) {
    const double k = std::round((t - a) / p);
    if (std::abs(t - (a + k * p)) > tolerance * p) continue;
    sk += k, st += t, skk += k * k, skt += k * t, ++n;
  }
  const double det = n * skk - sk * sk;
  if (n < 3 || !(std::abs(det) > 1e-12)) return false;
  p = (n * skt - sk * st) / det;
  a = (st - p * sk) / n;
  used = n;
  return p > 0;
}

}  // namespace

std::optional<TapTempo> tempo_from_taps(std::vector<double> taps) {
  taps.erase(std::remove_if(taps.begin(), taps.end(), [](double t) { return !std::isfinite(t); }),
             taps.end());
  std::sort(taps.begin(), taps.end());
  if (taps.size() < 3) return std::nullopt;
  std::vector<double> intervals;
  for (std::size_t i = 1; i < taps.size(); ++i)
    if (taps[i] - taps[i - 1] > 0.05) intervals.push_back(taps[i] - taps[i - 1]);
  if (intervals.size() < 2) return std::nullopt;
  double p = median(intervals);
  if (p < 0.2 || p > 2.0) return std::nullopt;
  double a = taps.front();
  int used = 0;
  // Twice: the first fit from the median interval, the second from the first's grid (a tap
  // skipped or doubled then sits on its own beat).
  for (int pass = 0; pass < 2; ++pass)
    if (!fit(taps, a, p, 0.25, used)) return std::nullopt;
  if (p < 0.2 || p > 2.0) return std::nullopt;
  TapTempo r;
  r.period_s = p;
  r.bpm = 60.0 / p;
  r.first_beat_s = a + std::floor((taps.front() - a) / p + 0.5) * p;
  r.taps_used = used;
  return r;
}

std::vector<double> read_tap_times(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "", "cannot open the file");
  std::vector<double> taps;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;  // an empty line
    double t = 0.0;                   // from_chars: the same in every locale
    const auto [end, error] = std::from_chars(first.data(), first.data() + first.size(), t);
    if (error != std::errc() || end != first.data() + first.size() || !std::isfinite(t) || t < 0)
      throw FileError(path, "line " + std::to_string(number),
                      "'" + first + "' is not a time in seconds");
    taps.push_back(t);
  }
  if (in.bad()) throw FileError(path, "", "cannot read the file");
  return taps;
}

}  // namespace kp
