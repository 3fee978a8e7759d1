// `keypose evaluate`: an analysis against a reference annotation, printed like the paper's
// Tables 1-3 (総検出数, 検出率 (正解数/真値), 過検出数) with both methods side by side, plus F1.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/analysis_json.h"
#include "annotation/reference_import.h"
#include "cli/cli.h"
#include "cli/cli_options.h"
#include "common/file_error.h"
#include "common/path_json.h"
#include "eval/key_pose_matching.h"
#include "eval/key_pose_reference.h"

namespace kp::cli {
namespace {

constexpr const char* kName = "keypose evaluate";

std::string row(const char* label, const KeyPoseScore& s) {
  char buf[160];
  char rate[40];
  std::snprintf(rate, sizeof rate, "%5.1f%% (%d/%d)", 100.0 * s.detection_rate, s.hits,
                s.reference_count);
  std::snprintf(buf, sizeof buf, "%-28s %8d  %-18s %6d  %5.3f\n", label, s.detected_count, rate,
                s.false_detections, s.f1);
  return buf;
}

nlohmann::json score_json(const KeyPoseScore& s) {
  return {{"detected", s.detected_count},
          {"hits", s.hits},
          {"reference", s.reference_count},
          {"false_detections", s.false_detections},
          {"misses", s.misses},
          {"detection_rate", s.detection_rate},
          {"precision", s.precision},
          {"f1", s.f1}};
}

struct Request {
  std::string analysis_path, reference_path;
  double tolerance_s = 0.0;
  const CLI::Option* tolerance_option = nullptr;
  bool as_json = false;
};

int run_evaluate(const Request& r) {
  const std::string& analysis_path = r.analysis_path;
  const std::string& reference_path = r.reference_path;
  const std::optional<double> tolerance = given(r.tolerance_option, r.tolerance_s);
  const bool as_json = r.as_json;
  if (analysis_path.empty()) return usage_failure(kName, "--analysis is required");
  if (reference_path.empty()) return usage_failure(kName, "--reference is required");
  AnalysisSummary analysis;
  KeyPoseReference reference;
  try {
    analysis = read_analysis_summary(analysis_path);
    reference = read_reference_key_poses(reference_path);  // every format the studio imports
  } catch (const std::exception& e) {  // FileError names file, position and reason
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  const std::optional<double> period =
      analysis.beat_period_s ? analysis.beat_period_s : reference.beat_period_s;
  if (!tolerance && !period) {
    std::cerr << kName << ": neither file gives a beat period; give --tolerance S\n";
    return kExitBadArguments;
  }
  const double tol = tolerance ? *tolerance : default_keypose_tolerance(*period);

  // Both methods when the analysis carries them; otherwise only the one it chose.
  std::optional<std::vector<double>> music = analysis.music, motion = analysis.motion;
  if (!music && analysis.method == "music") music = analysis.keyposes;
  if (!motion && analysis.method == "motion") motion = analysis.keyposes;
  if (music && !analysis.beat_period_s) music.reset();  // no beats: the music method never ran

  std::optional<KeyPoseScore> baseline, proposed;
  if (motion) baseline = score_keyposes(*motion, reference.times_s, tol);
  if (music) proposed = score_keyposes(*music, reference.times_s, tol);

  if (as_json) {
    nlohmann::json j = {{"schema", "keypose.evaluation/1"},
                        {"analysis", path_to_json(analysis_path)},
                        {"reference", path_to_json(reference_path)},
                        {"tolerance_s", tol}};
    if (baseline) j["motion"] = score_json(*baseline);
    if (proposed) j["music"] = score_json(*proposed);
    std::cout << json_text(j) << "\n";
    return kExitOk;
  }
  std::cout << "Key poses of " << analysis_path << " against " << reference_path << " ("
            << reference.times_s.size() << " in the reference)\n";
  char line[160];
  if (tolerance)
    std::snprintf(line, sizeof line, "tolerance: +-%.3f s\n\n", tol);
  else
    std::snprintf(line, sizeof line,
                  "tolerance: +-%.3f s (a quarter of the beat period %.3f s)\n\n", tol, *period);
  std::cout << line;
  std::snprintf(line, sizeof line, "%-28s %8s  %-18s %6s  %5s\n", "method", "detected",
                "rate (hits/truth)", "false", "F1");
  std::cout << line;
  if (baseline)
    std::cout << row("motion only (baseline [8])", *baseline);
  else
    std::cout << "motion only (baseline [8])   (not in the analysis)\n";
  if (proposed)
    std::cout << row("music-aware (proposed)", *proposed);
  else
    std::cout << "music-aware (proposed)       (no beats in the analysis)\n";
  return kExitOk;
}

}  // namespace

Command add_evaluate_command(CLI::App& keypose) {
  CLI::App* cmd = keypose.add_subcommand(
      "evaluate",
      "Score an analysis's key poses against a reference annotation, like the paper's tables: "
      "detected, detection rate (hits/truth), false detections and F1, for both methods.");
  auto r = std::make_shared<Request>();
  cmd->add_option("--analysis", r->analysis_path,
                  "The analysis written by keypose analyze (required)")
      ->type_name("A.json");
  cmd->add_option("--reference", r->reference_path,
                  "The reference annotation (required): a session or key pose JSON, CSV/TSV, "
                  "Audacity labels")
      ->type_name("REF");
  r->tolerance_option = cmd->add_option("--tolerance", r->tolerance_s,
                                        "How far a detection may be from the reference (0 to 10; "
                                        "default: a quarter of the beat period)")
                            ->type_name("S")
                            ->check(finite_in(0.0, 10.0));
  cmd->add_flag("--json", r->as_json, "Print the scores as keypose.evaluation/1 JSON");
  return {cmd, [r] { return run_evaluate(*r); }};
}

}  // namespace kp::cli
