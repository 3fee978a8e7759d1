#include "analysis/tempo_guard.h"

#include <algorithm>

#include "analysis/key_pose_rules.h"

namespace kp {
namespace {

// Midpoint key poses / on-beat key poses above which the grid is doubled. Measured on 24
// development performances (seeds 500-523): at the right tempo the share is at most 0.19, at
// half the tempo at least 0.33.
constexpr double kMidpointShare = 0.25;
constexpr std::size_t kMinMidpointKeyPoses = 3;

// A grid at the doubled tempo: every period (and local period) halved.
BeatTrack halved_periods(std::vector<double> times, const std::vector<double>& local,
                         double period) {
  BeatTrack t;
  t.times_s = std::move(times);
  t.period_s = 0.5 * period;
  t.bpm = 60.0 / t.period_s;
  t.local_period_s.resize(t.times_s.size());
  for (std::size_t i = 0; i < t.times_s.size(); ++i)
    t.local_period_s[i] = 0.5 * (i < local.size() && local[i] > 0 ? local[i] : period);
  t.confidence.assign(t.times_s.size(), 1.0);
  return t;
}

std::size_t keypose_count(const SpeedCurves& speeds, const SpeedScale& scale, const BeatTrack& grid,
                          const Parameters& parameters) {
  AnalysisResult r;
  run_rules(speeds, scale, &grid, Method::Music, parameters, r);
  return r.keyposes_by_method[0].size();
}

}  // namespace

BeatTrack guard_half_tempo(const SpeedCurves& speeds, const SpeedScale& scale,
                           const BeatTrack& beats, const Parameters& parameters, bool* doubled) {
  if (doubled) *doubled = false;
  const std::size_t n = beats.times_s.size();
  if (n < 4 || !(beats.period_s > 0)) return beats;
  // Never beyond the tempo range the user set: a grid doubled past it is not a tempo they allow.
  if (120.0 / beats.period_s > parameters.get("beats.max_bpm") + 1e-9) return beats;
  std::vector<double> mid(n - 1), mid_local(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    mid[i] = 0.5 * (beats.times_s[i] + beats.times_s[i + 1]);
    mid_local[i] = beats.times_s[i + 1] - beats.times_s[i];
  }
  // Counted with every limb required: a single hand pausing on an off-beat while the feet and the
  // CoM stay still (common in arm passages) must not pass for a skipped beat.
  Parameters strict = parameters;
  strict.set("rule.min_limbs", 3);
  strict.set("rule.body_dips", 0);  // stops only: a bouncing dancer slows between the beats too
  const BeatTrack on = halved_periods(beats.times_s, beats.local_period_s, beats.period_s);
  const BeatTrack between = halved_periods(mid, mid_local, beats.period_s);
  const std::size_t k_on = keypose_count(speeds, scale, on, strict);
  const std::size_t k_between = keypose_count(speeds, scale, between, strict);
  if (k_between < kMinMidpointKeyPoses || double(k_between) < kMidpointShare * double(k_on))
    return beats;
  std::vector<double> all(2 * n - 1), local(2 * n - 1);
  std::vector<double> confidence(2 * n - 1, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    all[2 * i] = beats.times_s[i];
    local[2 * i] = i < beats.local_period_s.size() ? beats.local_period_s[i] : beats.period_s;
    if (i < beats.confidence.size()) confidence[2 * i] = beats.confidence[i];
    if (i + 1 < n) all[2 * i + 1] = mid[i], local[2 * i + 1] = mid_local[i];
  }
  BeatTrack out = halved_periods(std::move(all), local, beats.period_s);
  out.confidence = std::move(confidence);
  // The bars stay where they were: a bar of two, three or four music beats is one of four, six or
  // eight dance beats.
  if (beats.meter > 0) {
    out.meter = 2 * beats.meter;
    out.downbeats_s = beats.downbeats_s;
  }
  if (doubled) *doubled = true;
  return out;
}

}  // namespace kp
