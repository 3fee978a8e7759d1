#include "analysis/key_pose_rules.h"

#include "analysis/body_dips.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kp {
namespace {

int nearest_frame(const SpeedCurves& speeds, double t) {
  const int f = int(std::lround((t - speeds.start_time_s) * speeds.frame_rate));
  return std::clamp(f, 0, std::max(speeds.frame_count - 1, 0));
}

// Merges time-sorted lists into one, for the feet group's display list.
std::vector<Candidate> merged_by_time(std::vector<Candidate> a, const std::vector<Candidate>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end(),
            [](const Candidate& x, const Candidate& y) { return x.time_s < y.time_s; });
  return a;
}

// Marks the frames inside each candidate's span with `bit`.
void mark_frames(const SpeedCurves& speeds, const std::vector<Candidate>& spans, uint8_t bit,
                 std::vector<uint8_t>& mask) {
  for (const Candidate& c : spans) {
    const int a = nearest_frame(speeds, c.start_s), b = nearest_frame(speeds, c.end_s);
    for (int i = a; i <= b; ++i) mask[i] |= bit;
  }
}

// The rarely-stopping dance's rule (analysis/body_dips.h): a key pose on every beat where the
// whole body dips and the stop rule found none. Its parts: the groups whose own speed dips there
// too, or that have a candidate at the beat.
void add_body_dips(const SpeedCurves& speeds, const SpeedScale& scale, const BeatTrack& beats,
                   const std::vector<double>& w, double depth,
                   const std::array<std::vector<uint8_t>, kCandidateGroupCount>& support,
                   std::vector<KeyPoseDetection>& keyposes) {
  const std::vector<uint8_t> dips =
      beats_with_body_dip(whole_body_speed(speeds, scale), speeds, beats, w, depth);
  std::array<std::vector<uint8_t>, kCandidateGroupCount> part_dips;
  const std::array<Part, kCandidateGroupCount> curve = {Part::LeftHand, Part::RightHand,
                                                        Part::LeftFoot, Part::Com};
  for (int g = 0; g < kCandidateGroupCount; ++g) {
    if (g == int(CandidateGroup::Feet)) continue;  // feet: their candidates (steps) say it
    const double r = scale.reference[int(curve[std::size_t(g)])];
    std::vector<float> one(std::size_t(std::max(0, speeds.frame_count)), 0.0f);
    const auto& v = speeds[curve[std::size_t(g)]].speed;
    for (std::size_t i = 0; i < one.size() && i < v.size(); ++i)
      one[i] = r > 0 ? float(v[i] / r) : 0.0f;
    part_dips[std::size_t(g)] = beats_with_body_dip(one, speeds, beats, w, 0.8);
  }
  std::vector<uint8_t> taken(beats.times_s.size(), 0);
  std::size_t j = 0;
  for (std::size_t i = 0; i < beats.times_s.size(); ++i) {
    while (j < keyposes.size() && keyposes[j].beat_time_s < beats.times_s[i] - 1e-9) ++j;
    if (j < keyposes.size() && std::fabs(keyposes[j].beat_time_s - beats.times_s[i]) < 1e-9)
      taken[i] = 1;
  }
  std::vector<KeyPoseDetection> added;
  for (std::size_t i = 0; i < dips.size(); ++i) {
    if (!dips[i] || taken[i]) continue;
    const double t = beats.times_s[i];
    KeyPoseDetection k{t, nearest_frame(speeds, t), {}, t, "dip"};
    for (int g = 0; g < kCandidateGroupCount; ++g)
      if (support[std::size_t(g)][i] ||
          (!part_dips[std::size_t(g)].empty() && part_dips[std::size_t(g)][i]))
        k.parts.emplace_back(kCandidateGroupKeys[std::size_t(g)]);
    added.push_back(std::move(k));
  }
  if (added.empty()) return;
  keyposes.insert(keyposes.end(), added.begin(), added.end());
  std::stable_sort(
      keyposes.begin(), keyposes.end(),
      [](const KeyPoseDetection& a, const KeyPoseDetection& b) { return a.time_s < b.time_s; });
}

}  // namespace

void mark_beat_support(const std::vector<Candidate>& candidates, const std::vector<double>& beats,
                       const std::vector<double>& half_windows, std::vector<uint8_t>& support,
                       const std::vector<double>* arrival_before, std::vector<uint8_t>* arrival,
                       double clip_start_s) {
  std::size_t j = 0;
  for (std::size_t i = 0; i < beats.size(); ++i) {
    const double lo = beats[i] - half_windows[i], hi = beats[i] + half_windows[i];
    while (j < candidates.size() && candidates[j].end_s < lo) ++j;
    for (std::size_t k = j; k < candidates.size() && candidates[k].start_s <= hi; ++k) {
      support[i] = 1;
      if (!arrival) break;
      const Candidate& c = candidates[k];
      if (c.kind != Candidate::Kind::Start && c.start_s > clip_start_s &&
          c.start_s >= beats[i] - (*arrival_before)[i]) {
        (*arrival)[i] = 1;
        break;
      }
    }
  }
}

std::vector<double> beat_half_windows(const BeatTrack& beats, const Parameters& parameters,
                                      const std::string& ratio_key) {
  const double ratio = parameters.get(ratio_key);
  const bool local = rule_variant(parameters) == RuleVariant::Default &&
                     parameters.get("rule.local_period") > 0.5 &&
                     beats.local_period_s.size() == beats.times_s.size();
  std::vector<double> w(beats.times_s.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    w[i] =
        ratio * (local && beats.local_period_s[i] > 0 ? beats.local_period_s[i] : beats.period_s);
  return w;
}

std::vector<KeyPoseDetection> baseline_keyposes(const SpeedCurves& speeds,
                                                const std::vector<Candidate>& left_hand_stills,
                                                const std::vector<Candidate>& right_hand_stills,
                                                const std::vector<uint8_t>& feet_still,
                                                const SpeedScale& scale) {
  const int n = speeds.frame_count;
  std::vector<uint8_t> mask(std::size_t(std::max(n, 0)), 0);
  mark_frames(speeds, left_hand_stills, 1, mask);
  mark_frames(speeds, right_hand_stills, 2, mask);
  for (int i = 0; i < n && i < int(feet_still.size()); ++i)
    if (feet_still[i]) mask[i] |= 4;
  // Summed speed, each limb in units of its own reference, picks the stillest frame of a run.
  std::array<float, 4> inv{};
  const std::array<Part, 4> limbs = {Part::LeftHand, Part::RightHand, Part::LeftFoot,
                                     Part::RightFoot};
  for (int k = 0; k < 4; ++k) {
    const double r = scale.reference[int(limbs[k])];
    inv[k] = r > 0 ? float(1.0 / r) : 0.0f;
  }
  auto stillness = [&](int i) {
    float s = 0.0f;
    for (int k = 0; k < 4; ++k) {
      const auto& v = speeds[limbs[k]].speed;
      if (i < int(v.size())) s += v[i] * inv[k];
    }
    return s;
  };
  std::vector<KeyPoseDetection> out;
  int i = 0;
  while (i < n) {
    if (mask[i] != 7) {
      ++i;
      continue;
    }
    int best = i;
    float best_value = std::numeric_limits<float>::infinity();
    for (; i < n && mask[i] == 7; ++i) {
      const float s = stillness(i);
      if (s < best_value) best_value = s, best = i;
    }
    const double t = speeds.time(best);
    out.push_back({t, best, {"left_hand", "right_hand", "feet"}, t, "baseline"});
  }
  return out;
}

std::vector<Segment> segments_between(const std::vector<KeyPoseDetection>& keyposes) {
  std::vector<Segment> out;
  for (std::size_t i = 1; i < keyposes.size(); ++i)
    out.push_back({keyposes[i - 1].time_s, keyposes[i].time_s});
  return out;
}

void run_rules(const SpeedCurves& speeds, const SpeedScale& scale, const BeatTrack* beats,
               Method method, const Parameters& p, AnalysisResult& result) {
  const RuleVariant variant = rule_variant(p);
  result.thresholds = part_thresholds(scale, p);
  const auto& th = result.thresholds;
  for (auto& list : result.candidates) list.clear();

  const bool robust = variant == RuleVariant::Default;
  const RuleVariant hands =
      robust && p.get("rule.hand_spans") > 0.5 ? RuleVariant::Default : RuleVariant::Paper;
  const bool body_spans = robust && p.get("rule.body_spans") > 0.5;
  std::vector<Candidate> lh, rh, com, lh_still, rh_still;
  find_stops(speeds, Part::LeftHand, th[int(Part::LeftHand)], hands, lh);
  find_stops(speeds, Part::RightHand, th[int(Part::RightHand)], hands, rh);
  find_stops(speeds, Part::Com, th[int(Part::Com)],
             body_spans ? RuleVariant::Default : RuleVariant::Paper, com);
  if (hands == RuleVariant::Default) {
    lh_still = lh;
    rh_still = rh;
  } else {  // the baseline always works on still spans, whatever the rule variant
    find_stops(speeds, Part::LeftHand, th[int(Part::LeftHand)], RuleVariant::Default, lh_still);
    find_stops(speeds, Part::RightHand, th[int(Part::RightHand)], RuleVariant::Default, rh_still);
  }
  const double min_distance = p.get("feet.min_distance");
  std::vector<Candidate> left_foot, right_foot, feet_still_spans;
  std::vector<uint8_t> feet_still(std::size_t(std::max(speeds.frame_count, 0)), 1);
  for (Part foot : {Part::LeftFoot, Part::RightFoot}) {
    const SpeedCurve& c = speeds[foot];
    for (int i = 0; i < int(feet_still.size()); ++i)
      if (!c.valid.empty() && i < int(c.valid.size()) && !c.valid[i]) feet_still[i] = 0;
  }
  find_foot_events(speeds, Part::LeftFoot, th[int(Part::LeftFoot)].stop_speed, min_distance,
                   left_foot, &feet_still);
  find_foot_events(speeds, Part::RightFoot, th[int(Part::RightFoot)].stop_speed, min_distance,
                   right_foot, &feet_still);
  if (body_spans) still_runs(speeds, feet_still, feet_still_spans);

  result.keyposes_by_method[0].clear();
  if (beats && !beats->times_s.empty()) {
    const std::size_t nb = beats->times_s.size();
    const std::vector<double> w = beat_half_windows(*beats, p);
    const std::vector<double> before = beat_half_windows(*beats, p, "rule.arrival_window");
    const bool need_arrival = robust && p.get("rule.require_arrival") > 0.5;
    std::vector<uint8_t> arrived(nb, need_arrival ? 0 : 1);
    std::vector<uint8_t>* arr = need_arrival ? &arrived : nullptr;
    std::array<std::vector<uint8_t>, kCandidateGroupCount> support;
    for (auto& s : support) s.assign(nb, 0);
    const auto& bt = beats->times_s;
    const double t0 = speeds.start_time_s + 0.5 / speeds.frame_rate;
    auto mark = [&](const std::vector<Candidate>& c, CandidateGroup g) {
      mark_beat_support(c, bt, w, support[int(g)], &before, arr, t0);
    };
    mark(lh, CandidateGroup::LeftHand);
    mark(rh, CandidateGroup::RightHand);
    mark(left_foot, CandidateGroup::Feet);
    mark(right_foot, CandidateGroup::Feet);
    mark(feet_still_spans, CandidateGroup::Feet);
    mark_beat_support(com, bt, w, support[int(CandidateGroup::Com)]);
    const int min_limbs = int(std::lround(p.get("rule.min_limbs")));
    for (std::size_t i = 0; i < nb; ++i) {
      const int limbs = support[0][i] + support[1][i] + support[2][i];
      if (limbs < min_limbs || !support[int(CandidateGroup::Com)][i] || !arrived[i]) continue;
      const double t = beats->times_s[i];
      KeyPoseDetection k{t, nearest_frame(speeds, t), {}, t, "stop"};
      for (int g = 0; g < kCandidateGroupCount; ++g)
        if (support[g][i]) k.parts.emplace_back(kCandidateGroupKeys[g]);
      result.keyposes_by_method[0].push_back(std::move(k));
    }
    if (robust && p.get("rule.body_dips") > 0.5)
      add_body_dips(speeds, scale, *beats, w, p.get("rule.dip_depth") / 100.0, support,
                    result.keyposes_by_method[0]);
  }
  result.keyposes_by_method[1] = baseline_keyposes(speeds, lh_still, rh_still, feet_still, scale);
  result.keyposes = result.keyposes_by_method[method == Method::Music ? 0 : 1];
  result.segments = segments_between(result.keyposes);

  result.candidates[int(CandidateGroup::LeftHand)] = std::move(lh);
  result.candidates[int(CandidateGroup::RightHand)] = std::move(rh);
  result.candidates[int(CandidateGroup::Feet)] =
      merged_by_time(merged_by_time(std::move(left_foot), right_foot), feet_still_spans);
  result.candidates[int(CandidateGroup::Com)] = std::move(com);
}

}  // namespace kp
