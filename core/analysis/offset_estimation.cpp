#include "analysis/offset_estimation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <tuple>

#include "analysis/motion_rhythm.h"
#include "analysis/motion_tempo.h"
#include "audio/beat_tracker.h"

namespace kp {
namespace {

constexpr double kLagStep = 0.005;     // s: the coarse search's offset step
constexpr double kSmoothSigma = 0.02;  // s: D(t) smoothed so a stop strays from its onset a bit
constexpr double kWindow = 40.0;       // s: windows of the coarse search (drift inside: <= 12 ms)
constexpr double kOnBeat = 0.04;       // s: a stop this close to a beat is on it (support)
// s: how far the pulse's centroid (below) lies after the stop, when it has to stand for the
// stop: 3.3 ms, the mean error without this correction on the development seeds 100-105
// (bench/bench_offset.cpp).
constexpr double kStopLag = 0.0033;
// A part's speed on the way into and out of a stop, as fractions of its reference speed, that
// say when it stops and starts again (part_stop_centre).
constexpr double kStopFitLow = 0.01, kStopFitHigh = 0.06;
constexpr double kStopReach = 0.2;  // s: how far from the pulse's peak a part's stop may lie
// s: the stops of the first three hours are lined up; the mapping found there holds for the rest
// (it is a line), and the search grows with the square of the span.
constexpr double kMaxSpan = 3 * 3600.0;

struct Stop {
  double time_s;  // motion clock
  double weight;
};

// The groups whose stops make the body's: each hand, the feet together, the CoM.
struct PartGroup {
  std::vector<Part> parts;
};
const std::array<PartGroup, 4>& part_groups() {
  static const std::array<PartGroup, 4> groups = {
      PartGroup{{Part::LeftHand}}, PartGroup{{Part::RightHand}},
      PartGroup{{Part::LeftFoot, Part::RightFoot}}, PartGroup{{Part::Com}}};
  return groups;
}

// The centre of a part's stop near frame `around`, in frames, or a negative number when it has
// none there (or a sample there is missing or not a number). Into and out of a stop, a smooth
// movement's speed grows with the square of the time from it (its acceleration is zero where it
// stops, as in a minimum-jerk movement), so sqrt(speed) is a straight line in time on each side:
// the lines fitted where the speed is a few per cent of the part's reference reach zero where the
// part stops and where it starts again.
// Their midpoint does not move with how long or fast the movements in and out are, which is what
// scatters a centroid of the stillness (by 50 ms, against 3 ms for this, on bench_offset's
// development seeds).
double part_stop_centre(const SpeedCurves& speeds, const SpeedScale& scale, const PartGroup& group,
                        long around) {
  const long n = speeds.frame_count;
  const long reach = std::max(2L, std::lround(kStopReach * speeds.frame_rate));
  const long a = std::max(0L, around - reach), b = std::min(n, around + reach + 1);
  if (b - a < 5) return -1.0;
  double ref = 0.0;
  for (Part p : group.parts) ref = std::max(ref, scale.reference[int(p)]);
  if (!(ref > 0)) return -1.0;
  // The group's speed: its fastest part (the feet stop when both do).
  std::vector<double> v(std::size_t(b - a), 0.0);
  for (Part p : group.parts) {
    const SpeedCurve& c = speeds[p];
    if (long(c.speed.size()) < b || (!c.valid.empty() && long(c.valid.size()) < b)) return -1.0;
    for (long i = a; i < b; ++i) {
      const double speed = c.speed[std::size_t(i)];
      if ((!c.valid.empty() && !c.valid[std::size_t(i)]) || !std::isfinite(speed)) return -1.0;
      v[std::size_t(i - a)] = std::max(v[std::size_t(i - a)], speed);
    }
  }
  const long m = long(std::min_element(v.begin(), v.end()) - v.begin());
  const double low = kStopFitLow * ref, high = kStopFitHigh * ref;
  if (!(v[std::size_t(m)] <= high)) return -1.0;
  // The zero of the line fitted to sqrt(v / ref) over the samples in [low, high] met walking
  // from the minimum by `step` until the speed passes `high`; `slope` must be of the step's sign.
  const auto zero = [&](long step) {
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (long i = m; i >= 0 && i < long(v.size()) && v[std::size_t(i)] <= high; i += step) {
      if (v[std::size_t(i)] < low) continue;
      const double x = double(i), y = std::sqrt(v[std::size_t(i)] / ref);
      sw += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double var = sxx * sw - sx * sx;
    if (sw < 2 || !(var > 0)) return std::nan("");
    const double slope = (sxy * sw - sx * sy) / var, intercept = (sy - slope * sx) / sw;
    if (!(slope * double(step) > 0)) return std::nan("");
    return -intercept / slope;
  };
  const double in = zero(-1), out = zero(+1);
  if (!(in >= 0 && in <= out && out <= double(v.size() - 1))) return -1.0;
  return double(a) + 0.5 * (in + out);
}

// The stops: peaks of the stop pulse above its RMS (1), at least 0.15 s apart. Each is placed at
// the mean of the centres of its parts' stops (part_stop_centre), or when no part gives one, at
// the centroid of the pulse above half its peak (a held key pose is a plateau, whose highest
// sample may lie anywhere along it).
std::vector<Stop> stops_of(const SpeedCurves& speeds, const SpeedScale& scale) {
  std::vector<Stop> out;
  const StillnessCurve still = stillness_curve(speeds, scale);
  if (still.values.size() < 8) return out;
  const std::vector<float> p = stop_pulse(still);
  const long n = long(p.size());
  const long gap = std::max(1L, std::lround(0.15 * still.rate));
  for (long i = 1; i + 1 < n; ++i) {
    if (!(p[i] > 1.0f) || p[i] < p[i - 1] || p[i] < p[i + 1]) continue;
    bool highest = true;
    for (long j = std::max(0L, i - gap); j <= std::min(n - 1, i + gap) && highest; ++j)
      highest = p[j] < p[i] || (p[j] == p[i] && j >= i);
    if (!highest) continue;
    const float half = 0.5f * p[i];
    const long reach = std::lround(0.3 * still.rate);
    double sw = 0, st = 0;
    for (long j = i; j >= std::max(0L, i - reach) && p[j] > half; --j)
      sw += p[j] - half, st += (p[j] - half) * double(j);
    for (long j = i + 1; j <= std::min(n - 1, i + reach) && p[j] > half; ++j)
      sw += p[j] - half, st += (p[j] - half) * double(j);
    const double centroid = still.first_time_s + (sw > 0 ? st / sw : double(i)) / still.rate;
    double sum = 0;
    int parts = 0;
    const long frame = std::lround((centroid - speeds.start_time_s) * speeds.frame_rate);
    for (const PartGroup& g : part_groups()) {
      const double c = part_stop_centre(speeds, scale, g, frame);
      if (c >= 0) sum += speeds.start_time_s + c / speeds.frame_rate, ++parts;
    }
    out.push_back({parts > 0 ? sum / parts : centroid - kStopLag, std::min(double(p[i]), 4.0)});
  }
  // Two peaks of the pulse less than 2 kStopReach apart can find the same parts' stops: in time
  // order, and one stop for the two (the stronger's weight).
  std::sort(out.begin(), out.end(),
            [](const Stop& x, const Stop& y) { return x.time_s < y.time_s; });
  std::vector<Stop> merged;
  for (const Stop& s : out) {
    if (!merged.empty() && s.time_s - merged.back().time_s < 1e-3)
      merged.back().weight = std::max(merged.back().weight, s.weight);
    else
      merged.push_back(s);
  }
  while (merged.size() > 1 && merged.back().time_s - merged.front().time_s > kMaxSpan)
    merged.pop_back();
  return merged;
}

// D(t) as the coarse search reads it: compressed, detrended, at unit RMS, smoothed.
struct MusicCurve {
  double first_time_s = 0.0, rate = 1.0;
  std::vector<float> values;
  double at(double audio_s) const {
    const double x = (audio_s - first_time_s) * rate;
    const long i = long(std::floor(x));
    if (i < 0 || i + 1 >= long(values.size())) return 0.0;
    const double f = x - double(i);
    return values[std::size_t(i)] * (1 - f) + values[std::size_t(i) + 1] * f;
  }
};

MusicCurve music_curve(const OnsetFunction& d) {
  MusicCurve m;
  m.first_time_s = d.first_time_s;
  m.rate = d.frame_rate;
  std::vector<float> c(d.values.size());
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = std::sqrt(std::max(0.0f, d.values[i]));
  const std::vector<float> novelty = detrended_novelty(c, std::lround(0.25 * d.frame_rate));
  const int r = std::max(1, int(std::lround(3 * kSmoothSigma * d.frame_rate)));
  std::vector<float> kernel(std::size_t(2 * r + 1));
  float sum = 0;
  for (int k = -r; k <= r; ++k) {
    const double x = k / (kSmoothSigma * d.frame_rate);
    sum += kernel[std::size_t(k + r)] = float(std::exp(-0.5 * x * x));
  }
  for (float& k : kernel) k /= sum;
  m.values.assign(novelty.size(), 0.0f);
  const long n = long(novelty.size());
  for (long i = 0; i < n; ++i) {
    float v = 0;
    for (int k = -r; k <= r; ++k)
      if (i + k >= 0 && i + k < n) v += kernel[std::size_t(k + r)] * novelty[std::size_t(i + k)];
    m.values[std::size_t(i)] = v;
  }
  return m;
}

double nearest(const std::vector<double>& sorted, double t) {
  return sorted.empty() ? 1e300 : sorted[nearest_index(sorted, t)];
}

int stops_on_beats(const std::vector<Stop>& stops, const std::vector<double>& beats,
                   const TimeMapping& m) {
  int n = 0;
  for (const Stop& s : stops) {
    const double a = m.audio_time(s.time_s);
    n += std::abs(nearest(beats, a) - a) < kOnBeat;
  }
  return n;
}

// How well a mapping puts the stops on beats: each stop within `width` of its nearest beat
// counts by its weight, less the farther it is (an Epanechnikov kernel).
double beat_fit(const std::vector<Stop>& stops, const std::vector<double>& beats,
                const TimeMapping& m, double width) {
  double sum = 0;
  for (const Stop& s : stops) {
    const double a = m.audio_time(s.time_s);
    const double r = (nearest(beats, a) - a) / width;
    if (std::abs(r) < 1) sum += s.weight * (1 - r * r);
  }
  return sum;
}

// Pulls the mapping onto the beats: the offset and drift near the coarse one that put the most
// stops nearest to beats (a search over +-40 ms and +-150 ppm), then a line fit of (beat - mapped
// stop) against the stop's time, each stop weighted by the chance that it is on its beat (not by
// its pulse's height: a part's stop is as precise in a short stop as in a long one).
TimeMapping refine(TimeMapping m, const std::vector<Stop>& stops, const std::vector<double>& beats,
                   double max_drift_ppm) {
  const double t0 = stops.front().time_s, t1 = stops.back().time_s;
  const double mid = 0.5 * (t0 + t1), half = std::max(1.0, 0.5 * (t1 - t0));
  // Search in (shift at the middle, drift), which are independent, in two rounds.
  double best_shift = 0, best_drift = m.drift_ppm, best = -1;
  const double base_mid = m.audio_time(mid);
  for (auto [shift_range, shift_step, drift_range, drift_step, width] :
       {std::tuple{0.04, 0.001, 150.0, 2.5e-3 / half * 1e6, 0.02},
        std::tuple{0.004, 0.0005, 1.2e-3 / half * 1e6, 0.5e-3 / half * 1e6, 0.012}}) {
    if (max_drift_ppm <= 0) drift_range = 0;
    const double centre_shift = best_shift, centre_drift = best_drift;
    best = -1;
    for (double ds = -shift_range; ds <= shift_range + 1e-12; ds += shift_step)
      for (double dd = -drift_range; dd <= drift_range + 1e-9; dd += drift_step) {
        const double drift = std::clamp(centre_drift + dd, -max_drift_ppm, max_drift_ppm);
        TimeMapping c{0.0, drift};
        c.offset_s = base_mid + centre_shift + ds - mid * c.rate();
        const double fit = beat_fit(stops, beats, c, width);
        if (fit > best) best = fit, best_shift = centre_shift + ds, best_drift = drift;
      }
  }
  m.drift_ppm = best_drift;
  m.offset_s = base_mid + best_shift - mid * m.rate();
  // The line fit, each stop weighted by how likely it is to be on its beat rather than one of the
  // stops that are not (a normal spread about the beat against a uniform one over +-kOnBeat, the
  // spread and the share on beats re-estimated each round: expectation-maximisation).
  double spread = 0.02, on_share = 0.7;
  const double searched_mid = m.audio_time(mid);
  std::vector<double> residual(stops.size()), weight(stops.size());
  const auto residuals = [&] {
    for (std::size_t k = 0; k < stops.size(); ++k) {
      const double a = m.audio_time(stops[k].time_s);
      residual[k] = nearest(beats, a) - a;
    }
  };
  residuals();
  for (int round = 0; round < 30; ++round) {
    double sw = 0, st = 0, sr = 0, stt = 0, str = 0, near = 0;
    std::fill(weight.begin(), weight.end(), 0.0);
    for (std::size_t k = 0; k < stops.size(); ++k) {
      const double r = residual[k];
      if (std::abs(r) >= kOnBeat) continue;
      near += 1;
      const double normal = on_share * std::exp(-0.5 * (r / spread) * (r / spread)) /
                            (spread * std::sqrt(2 * std::numbers::pi));
      const double uniform = (1 - on_share) / (2 * kOnBeat);
      const double w = weight[k] = normal / (normal + uniform);
      const double t = stops[k].time_s - mid;
      sw += w, st += w * t, sr += w * r, stt += w * t * t, str += w * t * r;
    }
    if (!(sw > 0)) break;
    const double mt = st / sw, mr = sr / sw, var = stt / sw - mt * mt;
    const double fitted = max_drift_ppm > 0 && var > 1.0 ? (str / sw - mt * mr) / var : 0.0;
    const double drift = std::clamp(m.drift_ppm + fitted * 1e6, -max_drift_ppm, max_drift_ppm);
    const double slope = (drift - m.drift_ppm) * 1e-6;
    // The middle moves no farther than a stop counts as on a beat from where the search put it.
    const double audio_mid = std::clamp(m.audio_time(mid) + mr - slope * mt, searched_mid - kOnBeat,
                                        searched_mid + kOnBeat);
    const bool settled = std::abs(audio_mid - m.audio_time(mid)) < 1e-6 && std::abs(slope) < 1e-9;
    m.drift_ppm = drift;
    m.offset_s = audio_mid - mid * m.rate();
    if (settled) break;
    residuals();
    double srr = 0;
    for (std::size_t k = 0; k < stops.size(); ++k) srr += weight[k] * residual[k] * residual[k];
    spread = std::max(0.003, std::sqrt(srr / sw));
    on_share = std::clamp(sw / near, 0.05, 0.99);
  }
  return m;
}

}  // namespace

OffsetEstimate estimate_offset(const AudioAnalysis& music, const SpeedCurves& speeds,
                               const SpeedScale& scale, const OffsetSearch& search) {
  OffsetEstimate out;
  const std::vector<double>& beats = music.beats.times_s;
  if (beats.size() < 4 || music.onset.values.empty() || !(music.onset.frame_rate > 0)) return out;
  const std::vector<Stop> stops = stops_of(speeds, scale);
  out.stops = int(stops.size());
  if (stops.size() < 4) return out;
  const MusicCurve curve = music_curve(music.onset);
  const double period = music.beats.period_s > 0 ? music.beats.period_s : 0.5;

  // Windows of the stops, each with its correlation over the lags it can see.
  const double t0 = stops.front().time_s, t1 = stops.back().time_s;
  const int windows = std::max(1, int(std::lround((t1 - t0) / kWindow)));
  const double width = (t1 - t0) / windows + 1e-9;
  const double max_drift = std::max(0.0, search.max_drift_ppm) * 1e-6;
  const double reach = max_drift * std::max(std::abs(t0), std::abs(t1)) + 2 * kLagStep;
  const double lo = search.centre_s - search.range_s - reach;
  const int lags = int(std::ceil((2 * (search.range_s + reach)) / kLagStep)) + 1;
  struct Window {
    double centre = 0.0;
    std::vector<double> correlation;  // per lag
  };
  std::vector<Window> ws(static_cast<std::size_t>(windows));
  for (int w = 0; w < windows; ++w) {
    ws[std::size_t(w)].correlation.assign(std::size_t(lags), 0.0);
    ws[std::size_t(w)].centre = t0 + (w + 0.5) * width;
  }
  for (const Stop& s : stops) {
    const int w = std::clamp(int((s.time_s - t0) / width), 0, windows - 1);
    std::vector<double>& c = ws[std::size_t(w)].correlation;
    for (int l = 0; l < lags; ++l)
      c[std::size_t(l)] += s.weight * curve.at(lo + l * kLagStep + s.time_s);
  }

  // Every offset and drift on the grid, profiled by the audio time it gives the middle of the
  // stops (two candidates a beat apart differ there by a beat).
  const double mid = 0.5 * (t0 + t1);
  const double half = std::max(std::abs(t0 - mid), std::abs(t1 - mid));
  const double drift_step = half > 1.0 ? kLagStep / half : 1.0;
  const int drifts = max_drift > 0 ? 2 * int(std::ceil(max_drift / drift_step)) + 1 : 1;
  const int offsets = int(std::lround(2 * search.range_s / kLagStep)) + 1;
  const double profile_lo = search.centre_s - search.range_s - max_drift * std::abs(mid);
  const int bins =
      int(std::ceil((2 * search.range_s + 2 * max_drift * std::abs(mid)) / kLagStep)) + 1;
  std::vector<double> profile(std::size_t(bins), -1e300);
  std::vector<TimeMapping> profile_at(static_cast<std::size_t>(bins));
  for (int k = 0; k < drifts; ++k) {
    const double d = drifts > 1 ? -max_drift + k * (2 * max_drift / (drifts - 1)) : 0.0;
    for (int j = 0; j < offsets; ++j) {
      const double o = search.centre_s - search.range_s + j * kLagStep;
      double score = 0;
      for (const Window& w : ws) {
        const double x = (o + d * w.centre - lo) / kLagStep;
        const int i = std::clamp(int(std::floor(x)), 0, lags - 2);
        const double f = std::clamp(x - i, 0.0, 1.0);
        score += w.correlation[std::size_t(i)] * (1 - f) + w.correlation[std::size_t(i) + 1] * f;
      }
      const int b =
          std::clamp(int(std::lround((o + d * mid - profile_lo) / kLagStep)), 0, bins - 1);
      if (score > profile[std::size_t(b)])
        profile[std::size_t(b)] = score, profile_at[std::size_t(b)] = {o, d * 1e6};
    }
  }
  std::vector<double> filled;
  for (double v : profile)
    if (v > -1e300) filled.push_back(v);
  if (filled.empty()) return out;
  std::nth_element(filled.begin(), filled.begin() + std::ptrdiff_t(filled.size() / 2),
                   filled.end());
  const double baseline = filled[filled.size() / 2];
  int best = -1, second = -1;
  for (int b = 0; b < bins; ++b)
    if (profile[std::size_t(b)] > -1e300 &&
        (best < 0 || profile[std::size_t(b)] > profile[std::size_t(best)]))
      best = b;
  const int exclusion = int(std::ceil(0.25 * period / kLagStep));
  for (int b = 0; b < bins; ++b)
    if (std::abs(b - best) >= exclusion && profile[std::size_t(b)] > -1e300 &&
        (second < 0 || profile[std::size_t(b)] > profile[std::size_t(second)]))
      second = b;
  const double s1 = profile[std::size_t(best)] - baseline;
  if (!(s1 > 0)) return out;
  const bool drift = max_drift > 0;
  auto candidate = [&](int b) {
    OffsetCandidate c;
    c.mapping =
        refine(profile_at[std::size_t(b)], stops, beats, drift ? search.max_drift_ppm : 0.0);
    c.mapping.drift_ppm =
        std::clamp(c.mapping.drift_ppm, -search.max_drift_ppm, search.max_drift_ppm);
    c.score = (profile[std::size_t(b)] - baseline) / s1;
    c.stops_on_beats = stops_on_beats(stops, beats, c.mapping);
    return c;
  };
  out.found = true;
  out.best = candidate(best);
  if (second >= 0) {
    out.second = candidate(second);
    out.confidence = std::clamp(1.0 - out.second.score, 0.0, 1.0);
  } else {
    out.confidence = 1.0;
  }
  return out;
}

}  // namespace kp
