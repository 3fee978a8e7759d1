#include "audio/meter.h"

#include <algorithm>
#include <cmath>

#include "audio/beat_tracker.h"

namespace kp {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::vector<double> peaks_near(const std::vector<double>& beats, const std::vector<float>& x,
                               int radius) {
  const long T = long(x.size());
  std::vector<double> out(beats.size(), 0.0);
  for (std::size_t k = 0; k < beats.size(); ++k) {
    const long c = std::lround(beats[k]);
    for (long t = std::max(0L, c - radius); t <= std::min(T - 1, c + radius); ++t)
      out[k] = std::max(out[k], double(x[std::size_t(t)]));
  }
  const double m = median(out);
  if (m > 0)
    for (double& v : out) v /= m;
  return out;
}

}  // namespace

std::vector<double> beat_accents(const std::vector<double>& beat_frames,
                                 const std::vector<float>& onset, const std::vector<float>& bass,
                                 int radius, double bass_weight) {
  std::vector<double> a = peaks_near(beat_frames, onset, radius);
  if (!bass.empty() && bass_weight > 0) {
    const std::vector<double> b = peaks_near(beat_frames, bass, radius);
    for (std::size_t k = 0; k < a.size(); ++k) a[k] += bass_weight * b[k];
  }
  return a;
}

MeterEstimate estimate_meter(const std::vector<double>& accent) {
  MeterEstimate m;
  const std::size_t n = accent.size();
  if (n < 12) return m;
  // Mean of the accents at each position of a bar of M beats, for every phase; the contrast of
  // the strongest position against the rest, in units of the accents' spread.
  double mean = 0.0;
  for (double a : accent) mean += a;
  mean /= double(n);
  double var = 0.0;
  for (double a : accent) var += (a - mean) * (a - mean);
  const double sd = std::sqrt(var / double(n));
  if (!(sd > 1e-9)) return m;
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = (accent[k] - mean) / sd;
  m.periodicity.assign(3, 0.0);
  for (int lag = 2; lag <= 4; ++lag) {
    double s = 0.0;
    for (std::size_t k = 0; k + std::size_t(lag) < n; ++k) s += z[k] * z[k + std::size_t(lag)];
    m.periodicity[std::size_t(lag - 2)] = s / double(n - std::size_t(lag));
  }
  // Contrast of a meter: the best phase's mean z against the mean of the other positions.
  auto contrast = [&](int M, int* phase) {
    double best = -1e9;
    for (int p = 0; p < M; ++p) {
      double on = 0.0, off = 0.0;
      int non = 0, noff = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (int(k % std::size_t(M)) == p)
          on += z[k], ++non;
        else
          off += z[k], ++noff;
      const double c = on / std::max(1, non) - off / std::max(1, noff);
      if (c > best) best = c, *phase = p;
    }
    return best;
  };
  int p2 = 0, p3 = 0, p4 = 0;
  const double c2 = contrast(2, &p2), c3 = contrast(3, &p3);
  contrast(4, &p4);
  // Three against two: a waltz's accents repeat at lag 3 and not at lag 2 (nor 4).
  const double a2 = m.periodicity[0], a3 = m.periodicity[1], a4 = m.periodicity[2];
  if (a3 > std::max(a2, a4) && c3 > 0.3) {
    m.meter = 3;
    m.first_downbeat = p3;
    m.confidence = std::clamp(a3 - std::max(a2, a4), 0.0, 1.0);
    return m;
  }
  // Four or two: four when the bar's first beat stands out from its third (lag 4 beats lag 2).
  if (a4 > a2 + 0.1) {
    m.meter = 4;
    m.first_downbeat = p4;
    m.confidence = std::clamp(a4 - a2, 0.0, 1.0);
    return m;
  }
  m.meter = c2 > 0.2 ? 2 : 4;
  m.first_downbeat = m.meter == 2 ? p2 : p4;
  m.confidence = std::clamp(c2 / 2.0, 0.0, 1.0);
  return m;
}

std::vector<double> downbeats_through(const std::vector<double>& beats, int meter,
                                      double marked_s) {
  std::vector<double> out;
  if (beats.empty() || meter < 1 || !std::isfinite(marked_s)) return out;
  // The marked beat's index, counted on past either end (a mark in an intro without beats) at the
  // period there.
  long k = long(nearest_index(beats, marked_s));
  if (beats.size() >= 2) {
    const double first_period = beats[1] - beats[0];
    const double last_period = beats[beats.size() - 1] - beats[beats.size() - 2];
    if (marked_s < beats.front() && first_period > 0)
      k = -std::lround((beats.front() - marked_s) / first_period);
    else if (marked_s > beats.back() && last_period > 0)
      k = long(beats.size()) - 1 + std::lround((marked_s - beats.back()) / last_period);
  }
  const long m = meter;
  for (std::size_t i = std::size_t(((k % m) + m) % m); i < beats.size(); i += std::size_t(m))
    out.push_back(beats[i]);
  return out;
}

}  // namespace kp
