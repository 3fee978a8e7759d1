#include "annotation/detection_merge.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "common/version.h"

namespace kp {
namespace {

const char* method_key(Method m) {
  return m == Method::Music ? "music" : "motion";
}

Provenance provenance_of(const AnalysisResult& result, const std::string& date) {
  Provenance p;
  p.parameters = result.parameters.is_null() ? nlohmann::json::object() : result.parameters;
  p.program_version = result.program_version.empty() ? kProgramVersion : result.program_version;
  p.date = date;
  p.method = method_key(result.method);
  p.beat_source = result.beat_source;
  return p;
}

// times must be sorted ascending.
bool near_any(double t, const std::vector<double>& times, double window) {
  const auto it = std::lower_bound(times.begin(), times.end(), t - window);
  return it != times.end() && *it <= t + window;
}

// The beat period around t: the gap between the beats on either side of it, else t_rhythm, else
// 0.4 s (the "no beats" fallback of a 150 BPM dance). `beats` ascending.
double local_beat_period(const BeatTrack& beats, double t) {
  const std::vector<double>& b = beats.times_s;
  const auto it = std::upper_bound(b.begin(), b.end(), t);
  if (it != b.begin() && it != b.end() && *it > *(it - 1)) return *it - *(it - 1);
  if (beats.period_s > 0) return beats.period_s;
  return 0.4;
}

std::size_t shared_parts(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::size_t n = 0;
  for (const std::string& p : a) n += std::count(b.begin(), b.end(), p);
  return n;
}

// The index of the unclaimed detection nearest to t within window (equal distances: the one
// sharing more parts), or -1. `detections` ascending by time.
int nearest_unclaimed(const std::vector<KeyPoseDetection>& detections,
                      const std::vector<char>& claimed, double t, double window,
                      const std::vector<std::string>& parts) {
  int best = -1;
  double best_distance = 0.0;
  std::size_t best_parts = 0;
  auto it = std::lower_bound(detections.begin(), detections.end(), t - window,
                             [](const KeyPoseDetection& d, double v) { return d.time_s < v; });
  for (; it != detections.end() && it->time_s <= t + window; ++it) {
    const int i = int(it - detections.begin());
    if (claimed[i]) continue;
    const double distance = std::abs(it->time_s - t);
    const std::size_t common = shared_parts(parts, it->parts);
    if (best < 0 || distance < best_distance ||
        (distance == best_distance && common > best_parts)) {
      best = i;
      best_distance = distance;
      best_parts = common;
    }
  }
  return best;
}

// Detected beats are replaced by the new ones; a new beat takes the id of the old detected beat
// nearest it (within `window`), so that beat ids, like key pose ids, are stable across re-runs.
void replace_beats(AnnotationDocument& d, const AnalysisResult& result, MergePolicy policy,
                   double window) {
  const bool keep_edited = policy == MergePolicy::KeepDecisions;
  std::vector<double> kept;  // times of the hand-edited beats that stay (sorted, as the beats are)
  std::vector<Beat> old_detected;
  for (const Beat& b : d.beats()) {
    if (keep_edited && b.edited)
      kept.push_back(b.time_s);
    else
      old_detected.push_back(b);
  }
  d.remove_beats_if([&](const Beat& b) { return !(keep_edited && b.edited); });
  if (policy == MergePolicy::Overwrite) d.deleted_detected_beats().clear();
  std::vector<double> deleted = d.deleted_detected_beats();
  std::sort(deleted.begin(), deleted.end());
  std::size_t next_old = 0;
  for (double t : result.beats.times_s) {
    if (near_any(t, kept, window) || near_any(t, deleted, window)) continue;
    Beat b;
    b.time_s = t;
    b.detected_time_s = t;
    while (next_old < old_detected.size() && old_detected[next_old].time_s < t - window) ++next_old;
    if (next_old < old_detected.size() && old_detected[next_old].time_s <= t + window)
      b.id = old_detected[next_old++].id;
    d.insert_beat(b);
  }
}

}  // namespace

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

AnnotationDocument document_from_analysis(const AnalysisResult& result, const std::string& date) {
  AnnotationDocument d;
  merge_detection(d, result, MergePolicy::Overwrite, 0.0, date.empty() ? utc_now_iso8601() : date);
  return d;
}

MergeReport merge_detection(AnnotationDocument& d, const AnalysisResult& result, MergePolicy policy,
                            double match_window_s, const std::string& date) {
  const double period = result.beats.period_s;
  // Two beats closer than a quarter period are the same beat line.
  const double beat_window = period > 0 ? period / 4 : 0.05;
  const auto decision_window = [&](double t) {
    return match_window_s > 0 ? match_window_s : local_beat_period(result.beats, t) / 2;
  };
  const auto identity_window = [&](double t) { return local_beat_period(result.beats, t) / 4; };

  MergeReport report;
  if (policy == MergePolicy::Overwrite) d.remove_deleted_key_poses_if([](auto&) { return true; });
  const auto kept_decision = [&](const KeyPose& k) {
    return policy == MergePolicy::KeepDecisions && (k.reviewed() || !k.note.empty());
  };
  std::vector<KeyPose> old_detected;  // ascending, as the document keeps them
  std::vector<const KeyPose*> kept;
  for (const KeyPose& k : d.key_poses()) {
    if (kept_decision(k)) {
      ++report.kept;
      kept.push_back(&k);
    } else {
      ++report.replaced;
      old_detected.push_back(k);
    }
  }

  std::vector<KeyPoseDetection> detections = result.keyposes;
  std::stable_sort(detections.begin(), detections.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  std::vector<char> claimed(detections.size(), 0);
  // A tombstone takes the detection nearest it (parts break ties): that one stays deleted.
  for (const DeletedKeyPose& t : d.deleted_key_poses()) {
    const int i =
        nearest_unclaimed(detections, claimed, t.time_s, identity_window(t.time_s), t.parts);
    if (i >= 0) {
      claimed[i] = 1;
      ++report.suppressed;
    }
  }
  // A detection near where a kept decision is now, or where it was detected, is that key pose
  // (a moved one may have travelled away from its detection): it is not added again. A key pose
  // the master added claims only a detection within a quarter beat of it (the one it stands in
  // for): one farther away is another key pose, which the master may want too.
  std::vector<double> kept_times, added_times;
  for (const KeyPose* k : kept) {
    if (!k->detected_time_s) {
      added_times.push_back(k->time_s);
      continue;
    }
    kept_times.push_back(k->time_s);
    kept_times.push_back(*k->detected_time_s);
  }
  std::sort(kept_times.begin(), kept_times.end());
  std::sort(added_times.begin(), added_times.end());
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const double t = detections[i].time_s;
    if (claimed[i] || !(near_any(t, kept_times, decision_window(t)) ||
                        near_any(t, added_times, identity_window(t))))
      continue;
    claimed[i] = 1;
    ++report.duplicates;
  }
  d.remove_key_poses_if([&](const KeyPose& k) { return !kept_decision(k); });

  // The rest is the new detection. Each takes the id of the old detected key pose nearest it
  // (within a quarter beat), so the same key pose keeps its id across re-runs; else the id of one
  // an earlier re-run dropped there. The old ones no new detection took are retired.
  std::size_t next_old = 0;
  std::vector<char> old_taken(old_detected.size(), 0);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (claimed[i]) continue;
    const KeyPoseDetection& detection = detections[i];
    KeyPose k;
    k.time_s = detection.time_s;
    k.parts = detection.parts;
    k.detected_time_s = detection.time_s;
    const double window = identity_window(detection.time_s);
    while (next_old < old_detected.size() && old_detected[next_old].time_s < k.time_s - window)
      ++next_old;
    if (next_old < old_detected.size() && old_detected[next_old].time_s <= k.time_s + window) {
      old_taken[next_old] = 1;
      k.id = old_detected[next_old++].id;
    } else {
      k.id = d.take_retired_key_pose_id(k.time_s, window);
    }
    d.insert_key_pose(std::move(k));
    ++report.added;
  }
  for (std::size_t i = 0; i < old_detected.size(); ++i)
    if (!old_taken[i]) d.retire_detected_key_pose(old_detected[i].id, old_detected[i].time_s);
  replace_beats(d, result, policy, beat_window);
  if (period > 0) d.beat_period_s = period;
  d.provenance = provenance_of(result, date.empty() ? d.provenance.date : date);
  return report;
}

}  // namespace kp
