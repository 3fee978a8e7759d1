#include "analysis/part_candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kp {
namespace {

// A still part stays still until its speed exceeds the stop speed by this factor (noise margin).
constexpr double kStillHysteresis = 1.25;

bool valid_at(const SpeedCurve& c, int i) {
  return c.valid.empty() || c.valid[i] != 0;
}

int curve_length(const SpeedCurves& speeds, Part part) {
  return std::min<int>(speeds.frame_count, int(speeds[part].speed.size()));
}

// Sub-frame time where the speed crosses `level` between frames i and i + 1 (linear), so that a
// foot's start and stop do not carry half a frame of quantisation at 100 fps.
double crossing_time(const SpeedCurves& speeds, const SpeedCurve& c, int i, double level) {
  const double a = c.speed[i], b = c.speed[i + 1];
  const double f = (a == b) ? 0.5 : std::clamp((level - a) / (b - a), 0.0, 1.0);
  return speeds.time(i) + f / speeds.frame_rate;
}

}  // namespace

RuleVariant rule_variant(const Parameters& parameters) {
  return parameters.variant() == "paper" ? RuleVariant::Paper : RuleVariant::Default;
}

SpeedScale speed_scale(const SpeedCurves& speeds, double percentile) {
  SpeedScale scale;
  std::vector<float> scratch;
  scratch.reserve(std::size_t(std::max(speeds.frame_count, 0)));
  for (Part part : kAllParts) {
    const SpeedCurve& c = speeds[part];
    const int n = curve_length(speeds, part);
    scratch.clear();
    for (int i = 0; i < n; ++i)
      if (valid_at(c, i) && std::isfinite(c.speed[i])) scratch.push_back(c.speed[i]);
    if (scratch.empty()) continue;
    const auto k =
        std::size_t(std::clamp(percentile / 100.0, 0.0, 1.0) * double(scratch.size() - 1));
    std::nth_element(scratch.begin(), scratch.begin() + std::ptrdiff_t(k), scratch.end());
    scale.reference[int(part)] = scratch[k];
  }
  return scale;
}

std::array<PartThresholds, kPartCount> part_thresholds(const SpeedScale& scale,
                                                       const Parameters& p) {
  std::array<PartThresholds, kPartCount> t{};
  auto stops = [&](Part part, const char* group) {
    const double ref = scale.reference[int(part)];
    const std::string g = group;
    const double stop = std::max(p.get(g + ".stop_ratio") * ref, p.get(g + ".stop_floor"));
    t[int(part)] = {stop, std::max(p.get(g + ".peak_ratio") * ref, stop)};
  };
  stops(Part::LeftHand, "hands");
  stops(Part::RightHand, "hands");
  stops(Part::Com, "com");
  for (Part foot : {Part::LeftFoot, Part::RightFoot}) {
    const double ref = scale.reference[int(foot)];
    t[int(foot)] = {std::max(p.get("feet.move_ratio") * ref, p.get("feet.move_floor")), 0.0};
  }
  return t;
}

void find_stops(const SpeedCurves& speeds, Part part, const PartThresholds& th, RuleVariant variant,
                std::vector<Candidate>& out) {
  const SpeedCurve& c = speeds[part];
  const int n = curve_length(speeds, part);
  const float stop = float(th.stop_speed), peak = float(th.peak_speed);
  if (variant == RuleVariant::Paper) {
    // Local minima below `stop`; a group of minima without a peak between them keeps its lowest.
    int best = -1;
    float since = 0.0f;  // the highest speed since the last qualifying minimum
    auto flush = [&] {
      if (best >= 0) {
        const double t = speeds.time(best);
        out.push_back({t, c.speed[best], Candidate::Kind::Stop, t, t});
      }
      best = -1;
    };
    for (int i = 1; i + 1 < n; ++i) {
      if (!valid_at(c, i - 1) || !valid_at(c, i) || !valid_at(c, i + 1)) {
        flush();
        since = 0.0f;
        continue;
      }
      const float v = c.speed[i];
      since = std::max(since, v);
      if (!(v < stop && v <= c.speed[i - 1] && v < c.speed[i + 1])) continue;
      if (best >= 0 && since < peak) {
        if (v < c.speed[best]) best = i;
      } else {
        flush();
        best = i;
      }
      since = 0.0f;
    }
    flush();
    return;
  }
  // Default: still from when the speed drops below `stop` until it rises above `stop` × the
  // hysteresis factor, so noise about the threshold does not split one stop into many.
  const float leave = float(th.stop_speed * kStillHysteresis);
  int begin = -1, slowest = -1;
  auto close = [&](int end) {
    out.push_back({speeds.time(slowest), c.speed[slowest], Candidate::Kind::Still,
                   speeds.time(begin), speeds.time(end - 1)});
    begin = -1;
  };
  for (int i = 0; i < n; ++i) {
    const float v = c.speed[i];
    const bool ok = valid_at(c, i) && std::isfinite(v);
    if (begin >= 0) {
      if (ok && v < leave) {
        if (v < c.speed[slowest]) slowest = i;
        continue;
      }
      close(i);  // a gap or real motion ends the stillness
    }
    if (ok && v < stop) begin = slowest = i;
  }
  if (begin >= 0) close(n);
}

void find_foot_events(const SpeedCurves& speeds, Part foot, double moving, double min_distance,
                      std::vector<Candidate>& out, std::vector<uint8_t>* still) {
  const SpeedCurve& c = speeds[foot];
  const int n = curve_length(speeds, foot);
  const float level = float(moving);
  const double dt = 1.0 / speeds.frame_rate;
  int i = 0;
  while (i < n) {
    if (!valid_at(c, i) || !(c.speed[i] > level)) {
      ++i;
      continue;
    }
    const int begin = i;
    double distance = 0.0;
    while (i < n && valid_at(c, i) && c.speed[i] > level) distance += c.speed[i] * dt, ++i;
    if (distance <= min_distance) continue;
    const double t0 = begin > 0 && valid_at(c, begin - 1)
                          ? crossing_time(speeds, c, begin - 1, level)
                          : speeds.time(begin);
    const double t1 =
        i < n && valid_at(c, i) ? crossing_time(speeds, c, i - 1, level) : speeds.time(i - 1);
    out.push_back({t0, 0.0, Candidate::Kind::Start, t0, t0});
    out.push_back({t1, 0.0, Candidate::Kind::Stop, t1, t1});
    if (still) std::fill(still->begin() + begin, still->begin() + i, uint8_t(0));
  }
}

void still_runs(const SpeedCurves& speeds, const std::vector<uint8_t>& still,
                std::vector<Candidate>& out) {
  const int n = std::min<int>(speeds.frame_count, int(still.size()));
  int i = 0;
  while (i < n) {
    if (!still[i]) {
      ++i;
      continue;
    }
    const int begin = i;
    while (i < n && still[i]) ++i;
    const double t0 = speeds.time(begin), t1 = speeds.time(i - 1);
    out.push_back({t0, 0.0, Candidate::Kind::Still, t0, t1});
  }
}

}  // namespace kp
