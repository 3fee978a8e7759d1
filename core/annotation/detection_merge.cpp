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
  p.date = date.empty() ? utc_now_iso8601() : date;
  p.method = method_key(result.method);
  p.beat_source = result.beat_source;
  return p;
}

// times must be sorted ascending.
bool near_any(double t, const std::vector<double>& times, double window) {
  const auto it = std::lower_bound(times.begin(), times.end(), t - window);
  return it != times.end() && *it <= t + window;
}

void replace_beats(AnnotationDocument& d, const AnalysisResult& result, MergePolicy policy,
                   double window) {
  const bool keep_edited = policy == MergePolicy::KeepDecisions;
  std::vector<double> kept;  // times of the hand-edited beats that stay (sorted, as the beats are)
  for (const Beat& b : d.beats())
    if (keep_edited && b.edited) kept.push_back(b.time_s);
  d.remove_beats_if([&](const Beat& b) { return !(keep_edited && b.edited); });
  if (policy == MergePolicy::Overwrite) d.deleted_detected_beats().clear();
  std::vector<double> deleted = d.deleted_detected_beats();
  std::sort(deleted.begin(), deleted.end());
  for (double t : result.beats.times_s) {
    if (near_any(t, kept, window) || near_any(t, deleted, window)) continue;
    Beat b;
    b.time_s = t;
    b.detected_time_s = t;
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
  merge_detection(d, result, MergePolicy::Overwrite, 0.0, date);
  return d;
}

MergeReport merge_detection(AnnotationDocument& d, const AnalysisResult& result, MergePolicy policy,
                            double match_window_s, const std::string& date) {
  const double period = result.beats.period_s;
  const double window = match_window_s > 0 ? match_window_s : period > 0 ? period / 2 : 0.1;
  // Two beats closer than a quarter period are the same beat line.
  const double beat_window = period > 0 ? period / 4 : 0.05;

  MergeReport report;
  const auto kept_decision = [&](const KeyPose& k) {
    return policy == MergePolicy::KeepDecisions && k.reviewed();
  };
  // A new detection is the same key pose as a kept decision when it is near where that one is
  // now or where it was detected (a moved key pose may have travelled away from its detection).
  std::vector<double> kept_times;
  for (const KeyPose& k : d.key_poses()) {
    if (!kept_decision(k)) {
      ++report.replaced;
      continue;
    }
    ++report.kept;
    kept_times.push_back(k.time_s);
    if (k.detected_time_s) kept_times.push_back(*k.detected_time_s);
  }
  std::sort(kept_times.begin(), kept_times.end());
  d.remove_key_poses_if([&](const KeyPose& k) { return !kept_decision(k); });

  for (const KeyPoseDetection& detection : result.keyposes) {
    if (near_any(detection.time_s, kept_times, window)) {
      ++report.duplicates;
      continue;
    }
    KeyPose k;
    k.time_s = detection.time_s;
    k.parts = detection.parts;
    k.detected_time_s = detection.time_s;
    d.insert_key_pose(std::move(k));
    ++report.added;
  }
  replace_beats(d, result, policy, beat_window);
  if (period > 0) d.beat_period_s = period;
  d.provenance = provenance_of(result, date);
  return report;
}

}  // namespace kp
