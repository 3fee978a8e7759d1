// `keypose compare`: two performances of the same dance compared beat by beat
// (core/analysis/performance_comparison.h). Each side is a session (its music, motion, offset,
// parameters, clocks, rhythm, motion import answers and body mapping, and reviewed key poses) or
// an analysis written by `keypose analyze` (its inputs, rhythm, parameters and key poses); both
// are analysed again from their files for the motion.
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/analysis_json.h"
#include "analysis/performance_comparison.h"
#include "analysis/pipeline.h"
#include "annotation/analysis_import.h"
#include "annotation/session_file.h"
#include "audio/audio_file.h"
#include "audio/sample_source.h"
#include "cli/cli.h"
#include "cli/cli_options.h"
#include "cli/compare_command.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "common/path_json.h"
#include "motion/body_mapping.h"
#include "motion/body_model.h"
#include "motion/motion_file.h"

namespace kp::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kName = "keypose compare";

// One side of the comparison, analysed.
struct LoadedPerformance {
  std::shared_ptr<AnalysisPipeline> pipeline = std::make_shared<AnalysisPipeline>();
  std::shared_ptr<BodyModel> body;
  std::vector<double> key_poses_s;
  bool key_poses_given = false;  // from the file (reviewed), else the analysis's detection

  PerformanceView view() const {
    PerformanceView v;
    v.motion = pipeline->processed_motion();
    v.body = body.get();
    v.beats = &pipeline->result().beats;
    v.key_poses_s = key_poses_s;
    if (!key_poses_given)
      for (const KeyPoseDetection& k : pipeline->result().keyposes)
        v.key_poses_s.push_back(k.time_s);
    return v;
  }
};

std::string member_string(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

// A session as it is, or an analysis as the session it imports to (annotation/analysis_import.h):
// one reading of inputs, paths, parameters, rhythm and key poses for both kinds of file.
Session session_of(const std::string& path, bool& analysis) {
  const nlohmann::json j = read_json_file(path);
  const std::string schema = j.is_object() ? member_string(j, "schema") : "";
  analysis = schema == kAnalysisSchema;
  if (analysis) return session_from_analysis_file(path);
  if (schema.rfind("keypose.session/", 0) == 0) return read_session(path);
  throw FileError(path, "schema", "neither a session nor an analysis (keypose.analysis/1) file");
}

LoadedPerformance load_performance(const std::string& path) {
  bool analysis = false;
  const Session s = session_of(path, analysis);
  const std::string& music = s.music_path;
  const std::string& motion = s.motion_path;
  const MotionLoadOptions& motion_options = s.motion_options;
  AnalysisInputs inputs;
  inputs.offset_s = s.offset_s;
  inputs.drift_ppm = s.drift_ppm;
  inputs.method = s.method == "motion" ? Method::Motion : Method::Music;
  inputs.tempo_bpm = s.tempo_bpm;
  inputs.first_beat_s = s.first_beat_s;
  inputs.downbeat_s = s.downbeat_s;
  std::optional<BodyMapping> mapping;
  if (!s.body_mapping.is_null()) mapping = body_mapping_from_json(s.body_mapping);  // checked
  const Parameters& parameters = s.parameters;
  LoadedPerformance out;
  out.key_poses_s = s.annotations.active_key_pose_times();
  // An analysis's key poses are its detection, even when there are none; a session's are the
  // master's once there are any.
  out.key_poses_given = analysis || !s.annotations.key_poses().empty();
  if (motion.empty())
    throw FileError(path, "", "names no motion file: there is nothing to compare");
  std::future<std::shared_ptr<MotionClip>> clip_loading =
      std::async(std::launch::async, [&motion, &motion_options] {
        return std::make_shared<MotionClip>(load_motion(motion, motion_options));
      });
  if (!music.empty()) {
    std::shared_ptr<const SampleSource> samples = open_audio_samples(music);
    inputs.audio_source.identity = music;
    inputs.audio_source.open = [samples] { return samples; };
  }
  auto clip = clip_loading.get();
  if (clip->frame_count < 2) throw FileError(motion, "", "has fewer than two frames");
  try {
    out.body = std::make_shared<BodyModel>(body_for_analysis(*clip, mapping ? &*mapping : nullptr));
  } catch (const BodyModelError& e) {
    throw FileError(motion, "", e.what());
  } catch (const std::invalid_argument& e) {  // a mapped label the motion does not have
    throw FileError(path, analysis ? "inputs.body_mapping" : "motion_import.body_mapping",
                    e.what());
  }
  inputs.motion = std::move(clip);
  inputs.body = out.body;
  out.pipeline->set_inputs(inputs);
  out.pipeline->set_parameters(parameters);
  out.pipeline->run();
  if (out.pipeline->result().beats.times_s.size() < 2)
    throw FileError(path, "", "its performance has no beats to align by");
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int run_compare(const CompareRequest& r) {
  if (!r.given_a || !r.given_b) return usage_failure(kName, "give both --a and --b");
  try {
    // The two sides are independent: they load and analyse at the same time.
    auto b_loading = std::async(std::launch::async, [&r] { return load_performance(r.b); });
    const LoadedPerformance a = load_performance(r.a);
    const LoadedPerformance b = b_loading.get();
    const PerformanceComparison c = compare_performances(a.view(), b.view());
    nlohmann::json j = comparison_to_json(c);
    j["a"] = path_to_json(fs::absolute(r.a).string());
    j["b"] = path_to_json(fs::absolute(r.b).string());
    if (!r.differences_csv.empty())
      write_text_atomically(r.differences_csv, limb_differences_csv(c));
    if (r.out.empty()) {
      std::cout << json_text(j) << "\n" << std::flush;
    } else if (ends_with(r.out, ".csv")) {
      write_text_atomically(r.out, key_pose_matches_csv(c));
    } else {
      write_text_atomically(r.out, json_text(j) + "\n");
    }
    if (!r.out.empty())
      std::cout << "compared: " << c.hits << " of " << c.key_poses.size()
                << " key poses of A hit by B (aligned by " << c.alignment.method << "), mean |lag| "
                << int(std::lround(c.mean_abs_lag_s * 1000.0)) << " ms\n";
  } catch (const std::exception& e) {  // FileError names file, position and reason
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

Command add_compare_command(CLI::App& keypose) {
  CLI::App* cmd = keypose.add_subcommand(
      "compare",
      "Compare two performances of the same dance beat by beat: each key pose of A with B's, "
      "the lag between them and how each limb differs (docs/structure.md).");
  cmd->footer(
      "Each side is a session or an analysis; its reviewed key poses are used when it has them, "
      "else the detection. --out F.csv writes the key pose table, any other --out the JSON.");
  auto r = std::make_shared<CompareRequest>();
  const CLI::Option* a =
      cmd->add_option("--a", r->a, "The first performance (required)")->type_name("S1.json");
  const CLI::Option* b =
      cmd->add_option("--b", r->b, "The second performance (required)")->type_name("S2.json");
  cmd->add_option("--out", r->out, "Where to write the comparison (default: JSON on stdout)")
      ->type_name("C.json|C.csv");
  cmd->add_option("--differences", r->differences_csv,
                  "Also write the per-limb differences over time as CSV")
      ->type_name("D.csv");
  return {cmd, [r, a, b] {
            r->given_a = a->count() > 0;
            r->given_b = b->count() > 0;
            return run_compare(*r);
          }};
}

}  // namespace kp::cli
