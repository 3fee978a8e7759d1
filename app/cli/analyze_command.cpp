// `keypose analyze` (DESIGN.md, "Command-line contract"): music and/or motion in, the
// keypose.analysis/1 JSON out (stdout, or atomically to --out).
#include <future>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "analysis/analysis_json.h"
#include "analysis/pipeline.h"
#include "audio/audio_file.h"
#include "cli/cli.h"
#include "cli/cli_options.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "motion/body_model.h"
#include "motion/motion_file.h"

namespace kp::cli {
namespace {

constexpr const char* kName = "keypose analyze";
// Inputs longer than this report their progress on stderr.
constexpr double kProgressAfterSeconds = 60.0;

Parameters read_parameters(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  try {
    return Parameters::from_json(j);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, "", e.what());
  }
}

// Prints "keypose analyze: 40%" lines as the work passes each tenth.
ProgressCallback stderr_progress() {
  auto last = std::make_shared<int>(-1);
  return [last](double f) {
    const int tenth = int(f * 10.0);
    if (tenth > *last) {
      *last = tenth;
      std::cerr << kName << ": " << tenth * 10 << "%\n";
    }
  };
}

struct Request {
  AnalysisInputs inputs;
  AnalysisSources sources;
  Parameters parameters;
  std::string skeleton;
  std::string params_path;
  std::string out;
};

Request parse(const std::vector<std::string>& args) {
  const CommandOptions o(args, {"--audio", "--motion", "--skeleton", "--offset", "--method",
                                "--tempo", "--first-beat", "--params", "--out"});
  Request r;
  r.sources.audio_path = o.text("--audio").value_or("");
  r.sources.motion_path = o.text("--motion").value_or("");
  r.skeleton = o.text("--skeleton").value_or("");
  r.params_path = o.text("--params").value_or("");
  r.out = o.text("--out").value_or("");
  if (r.sources.audio_path.empty() && r.sources.motion_path.empty())
    throw UsageError("give --audio FILE, --motion FILE or both");
  if (!r.skeleton.empty() && r.sources.motion_path.empty())
    throw UsageError("--skeleton needs --motion");
  r.inputs.offset_s = o.number("--offset", -3600, 3600).value_or(0.0);
  const std::string method = o.text("--method").value_or("music");
  if (method != "music" && method != "motion")
    throw UsageError("--method must be music or motion, not '" + method + "'");
  r.inputs.method = method == "music" ? Method::Music : Method::Motion;
  if (r.inputs.method == Method::Motion && r.sources.motion_path.empty())
    throw UsageError("--method motion needs --motion");
  r.inputs.tempo_bpm = o.number("--tempo", 10, 400);
  r.inputs.first_beat_s = o.number("--first-beat", -3600, 36000);
  if (r.inputs.first_beat_s && !r.inputs.tempo_bpm) throw UsageError("--first-beat needs --tempo");
  return r;
}

}  // namespace

int analyze_command(const std::vector<std::string>& args) {
  Request r;
  try {
    r = parse(args);
  } catch (const UsageError& e) {
    std::cerr << kName << ": " << e.what() << " (try keypose --help)\n";
    return kExitBadArguments;
  }
  try {
    if (!r.params_path.empty()) r.parameters = read_parameters(r.params_path);
    // The two files load at the same time (they are independent, and both are large).
    std::future<std::shared_ptr<MotionClip>> motion;
    if (!r.sources.motion_path.empty()) {
      motion = std::async(std::launch::async, [&r] {
        MotionLoadOptions options;
        options.skeleton_path = r.skeleton;
        return std::make_shared<MotionClip>(load_motion(r.sources.motion_path, options));
      });
    }
    double duration = 0.0;
    if (!r.sources.audio_path.empty()) {
      auto audio = std::make_shared<AudioBuffer>(load_audio(r.sources.audio_path));
      duration = audio->duration_s();
      r.inputs.audio = std::move(audio);
    }
    if (motion.valid()) {
      auto clip = motion.get();
      if (clip->frame_count < 2)
        throw FileError(r.sources.motion_path, "", "has fewer than two frames");
      try {
        r.inputs.body = std::make_shared<BodyModel>(BodyModel::detect(*clip));
      } catch (const BodyModelError& e) {
        throw FileError(r.sources.motion_path, "", e.what());
      }
      duration = std::max(duration, clip->duration_s());
      r.inputs.motion = std::move(clip);
    }
    const ProgressCallback progress =
        duration > kProgressAfterSeconds ? stderr_progress() : ProgressCallback{};
    const AnalysisResult result = analyze(r.inputs, r.parameters, progress);
    const std::string text = analysis_to_json(result, r.sources).dump(2) + "\n";
    if (r.out.empty())
      std::cout << text << std::flush;
    else
      write_text_atomically(r.out, text);
  } catch (const FileError& e) {
    std::cerr << kName << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {  // e.g. a motion too degenerate for the body frame
    std::cerr << kName << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace kp::cli
