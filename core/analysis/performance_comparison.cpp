#include "analysis/performance_comparison.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace kp {
namespace {

using Eigen::Vector3f;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// A pose as numbers: both hands in the body frame, both feet in the levelled body frame (both
// relative to the waist), the CoM height above the performance's median; divided by body size.
constexpr int kPoseChannels = 13;
using PoseVector = std::array<float, kPoseChannels>;
constexpr std::array<int, kComparedLimbCount> kLimbChannel = {0, 3, 6, 9, 12};
constexpr std::array<int, kComparedLimbCount> kLimbSize = {3, 3, 3, 3, 1};
constexpr double kLeastReferenceSpeed = 0.2;  // m/s

// One performance prepared for the comparison: its size, reference CoM height and the reference
// speed of each part (for normalised speeds).
struct Prepared {
  const PerformanceView* view = nullptr;
  double scale = 1.0;          // metres: the median height of the waist above the lower foot
  double com_reference = 0.0;  // median CoM height
  std::array<double, kPartCount> reference_speed{};

  const ProcessedMotion& motion() const { return *view->motion; }
  double fps() const { return motion().clip.frame_rate; }
  double start() const { return motion().speeds.start_time_s; }
  int frames() const { return motion().clip.frame_count; }
  int frame_at(double t) const {
    return std::clamp(int(std::lround((t - start()) * fps())), 0, std::max(0, frames() - 1));
  }
};

double median(std::vector<float> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double percentile(std::vector<float> v, double p) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::min(v.size() - 1, std::size_t(p / 100.0 * double(v.size())));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

Prepared prepare(const PerformanceView& view) {
  Prepared p;
  p.view = &view;
  const ProcessedMotion& m = *view.motion;
  std::vector<float> heights, com;
  const int step = std::max(1, m.clip.frame_count / 4000);
  for (int f = 0; f < m.clip.frame_count; f += step) {
    const BodyFrame& bf = m.body_frames[std::size_t(f)];
    const Vector3f l = m.limb(Landmark::LeftFoot, f);
    const Vector3f r = m.limb(Landmark::RightFoot, f);
    if (bf.valid() && !std::isnan(l.z()) && !std::isnan(r.z()))
      heights.push_back(bf.origin.z() - std::min(l.z(), r.z()));
    if (std::size_t(f) < m.com.size() && !std::isnan(m.com[std::size_t(f)].z()))
      com.push_back(m.com[std::size_t(f)].z());
  }
  p.scale = std::max(0.1, median(heights));
  p.com_reference = median(com);
  for (int part = 0; part < kPartCount; ++part) {
    const SpeedCurve& c = m.speeds.parts[std::size_t(part)];
    std::vector<float> v;
    for (std::size_t f = 0; f < c.speed.size(); f += std::size_t(step))
      if (c.valid[f] && !std::isnan(c.speed[f])) v.push_back(c.speed[f]);
    // A part that hardly moves in the whole performance (feet in a dance of the arms) would
    // otherwise compare its marker noise, magnified.
    p.reference_speed[std::size_t(part)] = std::max(kLeastReferenceSpeed, percentile(v, 95.0));
  }
  return p;
}

PoseVector pose_at(const Prepared& p, double t) {
  PoseVector v;
  v.fill(kNaN);
  const ProcessedMotion& m = p.motion();
  if (p.frames() == 0) return v;
  const int f = p.frame_at(t);
  const BodyFrame& bf = m.body_frames[std::size_t(f)];
  if (!bf.valid()) return v;
  const float s = float(1.0 / p.scale);
  int c = 0;
  for (Landmark l : {Landmark::LeftHand, Landmark::RightHand}) {
    const Vector3f x = m.limb(l, f);
    if (!std::isnan(x.x())) {
      const Vector3f local = bf.axes.transpose() * (x - bf.origin);
      for (int a = 0; a < 3; ++a) v[std::size_t(c + a)] = local[a] * s;
    }
    c += 3;
  }
  Vector3f left = bf.axes.col(0), forward = bf.axes.col(1);
  left.z() = forward.z() = 0;
  if (left.norm() > 1e-3 && forward.norm() > 1e-3) {
    left.normalize();
    forward.normalize();
    for (Landmark l : {Landmark::LeftFoot, Landmark::RightFoot}) {
      const Vector3f x = m.limb(l, f);
      if (!std::isnan(x.x())) {
        const Vector3f d = x - bf.origin;
        v[std::size_t(c)] = d.dot(left) * s;
        v[std::size_t(c + 1)] = d.dot(forward) * s;
        v[std::size_t(c + 2)] = d.z() * s;
      }
      c += 3;
    }
  }
  if (std::size_t(f) < m.com.size() && !std::isnan(m.com[std::size_t(f)].z()))
    v[12] = float((m.com[std::size_t(f)].z() - p.com_reference) * s);
  return v;
}

double pose_distance(const PoseVector& a, const PoseVector& b) {
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < kPoseChannels; ++i) {
    const double d = double(a[std::size_t(i)]) - double(b[std::size_t(i)]);
    if (std::isnan(d)) continue;
    sum += d * d;
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 1e3;
}

double local_period(const std::vector<double>& beats, double t) {
  if (beats.size() < 2) return 0.6;
  auto it = std::upper_bound(beats.begin(), beats.end(), t);
  const std::size_t i =
      std::size_t(std::clamp<long>(long(it - beats.begin()) - 1, 0, long(beats.size()) - 2));
  return beats[i + 1] - beats[i];
}

double median_period(const std::vector<double>& beats) {
  std::vector<float> d;
  for (std::size_t i = 1; i < beats.size(); ++i) d.push_back(float(beats[i] - beats[i - 1]));
  return median(d);
}

BeatAlignment align_beats(const std::vector<PoseVector>& a, const std::vector<PoseVector>& b,
                          double tempo_ratio, const ComparisonSettings& settings) {
  BeatAlignment al;
  al.tempo_ratio = tempo_ratio;
  const int na = int(a.size()), nb = int(b.size());
  if (na < 2 || nb < 2) return al;
  if (std::abs(tempo_ratio - 1.0) <= settings.same_tempo_tolerance) {
    const int need = std::max(2, std::min(na, nb) / 2);
    double best = std::numeric_limits<double>::infinity();
    for (int shift = -settings.max_beat_shift; shift <= settings.max_beat_shift; ++shift) {
      double sum = 0.0;
      int n = 0;
      for (int i = std::max(0, -shift); i < na && i + shift < nb; ++i) {
        sum += pose_distance(a[std::size_t(i)], b[std::size_t(i + shift)]);
        ++n;
      }
      if (n >= need && sum / n < best) best = sum / n, al.shift = shift;
    }
    if (!std::isfinite(best)) return al;
    al.method = "index";
    for (int i = std::max(0, -al.shift); i < na && i + al.shift < nb; ++i)
      al.pairs.push_back({i, i + al.shift});
    return al;
  }
  // Dynamic time warping over the two beat grids (steps: both, A only, B only).
  const std::size_t w = std::size_t(nb);
  std::vector<double> cost(std::size_t(na) * w);
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      const double d = pose_distance(a[std::size_t(i)], b[std::size_t(j)]);
      double prev = 0.0;
      if (i > 0 || j > 0) {
        prev = inf;
        if (i > 0 && j > 0)
          prev = std::min(prev, cost[std::size_t(i - 1) * w + std::size_t(j - 1)]);
        if (i > 0) prev = std::min(prev, cost[std::size_t(i - 1) * w + std::size_t(j)] + 0.5 * d);
        if (j > 0) prev = std::min(prev, cost[std::size_t(i) * w + std::size_t(j - 1)] + 0.5 * d);
      }
      cost[std::size_t(i) * w + std::size_t(j)] = prev + d;
    }
  std::vector<std::pair<int, int>> path;
  for (int i = na - 1, j = nb - 1;;) {
    path.push_back({i, j});
    if (i == 0 && j == 0) break;
    const auto c = [&](int x, int y) {
      return x < 0 || y < 0 ? inf : cost[std::size_t(x) * w + std::size_t(y)];
    };
    const double diag = c(i - 1, j - 1), up = c(i - 1, j), left = c(i, j - 1);
    if (diag <= up && diag <= left)
      --i, --j;
    else if (up <= left)
      --i;
    else
      --j;
  }
  std::reverse(path.begin(), path.end());
  al.method = "dtw";
  for (const auto& [i, j] : path)  // strictly increasing on both sides, for a time map
    if (al.pairs.empty() || (i > al.pairs.back().first && j > al.pairs.back().second))
      al.pairs.push_back({i, j});
  return al;
}

// B's normalised speed of `part` at time t (linear between frames); NaN outside or invalid.
double normalised_speed(const Prepared& p, int part, double t) {
  const SpeedCurve& c = p.motion().speeds.parts[std::size_t(part)];
  const double x = (t - p.start()) * p.fps();
  const int f = int(std::floor(x));
  if (f < 0 || f + 1 >= int(c.speed.size())) return kNaN;
  if (!c.valid[std::size_t(f)] || !c.valid[std::size_t(f + 1)]) return kNaN;
  const double u = x - f;
  const double s = (1 - u) * c.speed[std::size_t(f)] + u * c.speed[std::size_t(f + 1)];
  return s / p.reference_speed[std::size_t(part)];
}

// How late B arrives: the lag minimising the squared difference of the normalised part speeds
// within a window around the key pose, refined between frames by a parabola.
std::optional<double> arrival_lag(const Prepared& a, const Prepared& b, double ta, double tb,
                                  double period_a, double period_b,
                                  const ComparisonSettings& settings) {
  const double fps = a.fps();
  const int half = std::max(2, int(settings.lag_window_beats * period_a * fps));
  const int lags = std::max(2, int(settings.max_lag_beats * period_b * fps));
  const double rate = period_b / period_a;
  const int centre = a.frame_at(ta);
  std::vector<double> cost(std::size_t(2 * lags + 1), std::numeric_limits<double>::infinity());
  for (int l = -lags; l <= lags; ++l) {
    const double lag = l / fps;
    double sum = 0.0;
    int n = 0;
    for (int k = -half; k <= half; ++k) {
      const int f = centre + k;
      if (f < 0 || f >= a.frames()) continue;
      const double t = a.start() + f / fps;
      for (int part = 0; part < kPartCount; ++part) {
        const SpeedCurve& c = a.motion().speeds.parts[std::size_t(part)];
        if (!c.valid[std::size_t(f)]) continue;
        const double sa = c.speed[std::size_t(f)] / a.reference_speed[std::size_t(part)];
        const double sb = normalised_speed(b, part, tb + (t - ta) * rate + lag);
        if (std::isnan(sa) || std::isnan(sb)) continue;
        sum += (sa - sb) * (sa - sb);
        ++n;
      }
    }
    if (n > half) cost[std::size_t(l + lags)] = sum / n;
  }
  const auto best = std::min_element(cost.begin(), cost.end());
  const int i = int(best - cost.begin());
  if (!std::isfinite(*best) || i == 0 || i == 2 * lags) return std::nullopt;
  const double c0 = cost[std::size_t(i - 1)], c1 = *best, c2 = cost[std::size_t(i + 1)];
  const double denominator = c0 - 2 * c1 + c2;
  // A perfect match on the grid (the same motion) needs no refinement: the parabola through an
  // asymmetric valley would move it.
  const double offset = denominator > 1e-12 && c1 > 1e-12 ? 0.5 * (c0 - c2) / denominator : 0.0;
  return (i - lags + std::clamp(offset, -0.5, 0.5)) / fps;
}

std::string csv_number(std::optional<double> v, int decimals) {
  if (!v || !std::isfinite(*v)) return "";
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << *v;
  return out.str();
}

}  // namespace

std::optional<double> PerformanceComparison::b_time(double t) const {
  const auto& p = alignment.pairs;
  if (p.empty()) return std::nullopt;
  const auto ta = [&](std::size_t k) { return a_beats[std::size_t(p[k].first)]; };
  const auto tb = [&](std::size_t k) { return b_beats[std::size_t(p[k].second)]; };
  if (t < ta(0) || t > ta(p.size() - 1)) return std::nullopt;
  if (p.size() == 1) return tb(0);
  std::size_t lo = 0, hi = p.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (ta(mid) <= t ? lo : hi) = mid;
  }
  const double u = (t - ta(lo)) / (ta(hi) - ta(lo));
  return tb(lo) + u * (tb(hi) - tb(lo));
}

PerformanceComparison compare_performances(const PerformanceView& va, const PerformanceView& vb,
                                           const ComparisonSettings& settings) {
  for (const PerformanceView* v : {&va, &vb})
    if (!v->motion || !v->body || !v->beats || v->beats->times_s.size() < 2)
      throw std::invalid_argument(
          "compare_performances: both performances need motion, a body model and beats");
  const Prepared a = prepare(va), b = prepare(vb);
  PerformanceComparison out;
  out.a_beats = va.beats->times_s;
  out.b_beats = vb.beats->times_s;
  out.b_scale = a.scale / b.scale;
  std::vector<PoseVector> pa, pb;
  for (double t : out.a_beats) pa.push_back(pose_at(a, t));
  for (double t : out.b_beats) pb.push_back(pose_at(b, t));
  const double period_a = median_period(out.a_beats), period_b = median_period(out.b_beats);
  out.alignment = align_beats(pa, pb, period_b / period_a, settings);
  if (out.alignment.pairs.size() < 2) return out;

  // A's key poses matched to B's: nearest to the mapped time, one to one, closest pairs first.
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (double t : va.key_poses_s) {
    const std::optional<double> e = out.b_time(t);
    if (!e) continue;
    KeyPoseMatch m;
    m.a_time_s = t;
    m.b_expected_s = *e;
    const double window = settings.match_window_beats * local_period(out.b_beats, *e);
    const auto lo = std::lower_bound(vb.key_poses_s.begin(), vb.key_poses_s.end(), *e - window);
    for (auto it = lo; it != vb.key_poses_s.end() && *it <= *e + window; ++it)
      candidates.push_back(
          {std::abs(*it - *e), out.key_poses.size(), std::size_t(it - vb.key_poses_s.begin())});
    const double pa_local = local_period(out.a_beats, t), pb_local = local_period(out.b_beats, *e);
    m.lag_s = arrival_lag(a, b, t, *e, pa_local, pb_local, settings);
    if (m.lag_s) m.lag_beats = *m.lag_s / pb_local;
    out.key_poses.push_back(m);
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> used(vb.key_poses_s.size(), false);
  for (const auto& [gap, ai, bi] : candidates) {
    KeyPoseMatch& m = out.key_poses[ai];
    if (m.b_time_s || used[bi]) continue;
    m.b_time_s = vb.key_poses_s[bi];
    used[bi] = true;
    ++out.hits;
  }
  double lag_sum = 0.0;
  int lag_count = 0;
  for (const KeyPoseMatch& m : out.key_poses)
    if (m.lag_s) lag_sum += std::abs(*m.lag_s), ++lag_count;
  out.mean_abs_lag_s = lag_count > 0 ? lag_sum / lag_count : 0.0;

  // The limbs' differences over the aligned span, B scaled to A's size.
  const double first = out.a_beats[std::size_t(out.alignment.pairs.front().first)];
  const double last = out.a_beats[std::size_t(out.alignment.pairs.back().first)];
  const double step = 1.0 / std::max(1.0, settings.difference_rate_hz);
  out.differences.reserve(std::size_t((last - first) / step) + 2);
  for (double t = first; t <= last + 1e-9; t += step) {
    const std::optional<double> tb = out.b_time(t);
    if (!tb) continue;
    const PoseVector x = pose_at(a, t), y = pose_at(b, *tb);
    LimbDifferenceSample s;
    s.a_time_s = t;
    s.b_time_s = *tb;
    for (int limb = 0; limb < kComparedLimbCount; ++limb) {
      double sum = 0.0;
      for (int c = kLimbChannel[std::size_t(limb)];
           c < kLimbChannel[std::size_t(limb)] + kLimbSize[std::size_t(limb)]; ++c) {
        const double d = double(x[std::size_t(c)]) - double(y[std::size_t(c)]);
        sum += d * d;
      }
      s.metres[std::size_t(limb)] = float(std::sqrt(sum) * a.scale);  // NaN stays NaN
    }
    out.differences.push_back(s);
  }
  return out;
}

nlohmann::json comparison_to_json(const PerformanceComparison& c) {
  using nlohmann::json;
  const auto opt = [](std::optional<double> v) { return v ? json(*v) : json(nullptr); };
  json pairs = json::array();
  for (const auto& [i, j] : c.alignment.pairs) pairs.push_back({i, j});
  json keys = json::array();
  for (const KeyPoseMatch& m : c.key_poses)
    keys.push_back({{"a_time_s", m.a_time_s},
                    {"b_expected_s", m.b_expected_s},
                    {"hit", bool(m.b_time_s)},
                    {"b_time_s", opt(m.b_time_s)},
                    {"lag_ms", m.lag_s ? json(*m.lag_s * 1000.0) : json(nullptr)},
                    {"lag_beats", opt(m.lag_beats)}});
  json diff = json::object();
  json ta = json::array(), tb = json::array();
  std::array<json, kComparedLimbCount> limbs;
  for (json& l : limbs) l = json::array();
  for (const LimbDifferenceSample& s : c.differences) {
    ta.push_back(s.a_time_s);
    tb.push_back(s.b_time_s);
    for (int k = 0; k < kComparedLimbCount; ++k)
      limbs[std::size_t(k)].push_back(
          std::isnan(s.metres[std::size_t(k)]) ? json(nullptr) : json(s.metres[std::size_t(k)]));
  }
  diff["a_time_s"] = ta;
  diff["b_time_s"] = tb;
  for (int k = 0; k < kComparedLimbCount; ++k)
    diff[kComparedLimbKeys[std::size_t(k)]] = limbs[std::size_t(k)];
  return {{"schema", kComparisonSchema},
          {"alignment",
           {{"method", c.alignment.method},
            {"tempo_ratio", c.alignment.tempo_ratio},
            {"shift", c.alignment.shift},
            {"beat_pairs", pairs}}},
          {"b_scale", c.b_scale},
          {"summary",
           {{"key_poses", c.key_poses.size()},
            {"hits", c.hits},
            {"mean_abs_lag_ms", c.mean_abs_lag_s * 1000.0}}},
          {"key_poses", keys},
          {"differences_m", diff}};
}

std::string key_pose_matches_csv(const PerformanceComparison& c) {
  std::ostringstream out;
  out << "a_time_s,b_expected_s,hit,b_time_s,lag_ms,lag_beats\n";
  for (const KeyPoseMatch& m : c.key_poses)
    out << csv_number(m.a_time_s, 4) << ',' << csv_number(m.b_expected_s, 4) << ','
        << (m.b_time_s ? "true" : "false") << ',' << csv_number(m.b_time_s, 4) << ','
        << csv_number(m.lag_s ? std::optional<double>(*m.lag_s * 1000.0) : std::nullopt, 1) << ','
        << csv_number(m.lag_beats, 3) << '\n';
  return out.str();
}

std::string limb_differences_csv(const PerformanceComparison& c) {
  std::ostringstream out;
  out << "a_time_s,b_time_s";
  for (const char* k : kComparedLimbKeys) out << ',' << k << "_m";
  out << '\n';
  for (const LimbDifferenceSample& s : c.differences) {
    out << csv_number(s.a_time_s, 4) << ',' << csv_number(s.b_time_s, 4);
    for (float v : s.metres)
      out << ',' << csv_number(std::isnan(v) ? std::nullopt : std::optional<double>(v), 4);
    out << '\n';
  }
  return out.str();
}

}  // namespace kp
