// `keypose analyze` (README.md, "Command line"): music and/or motion in, the
// keypose.analysis/1 JSON out (stdout, or atomically to --out).
#include <charconv>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "analysis/analysis_json.h"
#include "analysis/pipeline.h"
#include "analysis/tap_tempo.h"
#include "analysis/time_mapping.h"
#include "cli/analysis_run.h"
#include "cli/cli.h"
#include "cli/cli_options.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "common/path_json.h"

namespace kp::cli {
namespace {

constexpr const char* kName = "keypose analyze";
// Inputs longer than this report their progress on stderr.
constexpr double kProgressAfterSeconds = 60.0;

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
  std::string mapping_path;  // a body mapping file (docs/body-mapping.md)
  std::string params_path;
  std::string tap_times;  // a file of tap times (motion clock): the tempo and a beat from them
  std::string out;
  std::string method = "music";
  std::string offset = "0";  // seconds, or "auto": estimated from the stops and the music
  double drift_ppm = 0.0, tempo_bpm = 0.0, first_beat_s = 0.0, downbeat_s = 0.0;
  const CLI::Option* tempo = nullptr;
  const CLI::Option* first_beat = nullptr;
  const CLI::Option* downbeat = nullptr;
};

// What CLI11 cannot check: at least one input, and the options that need another.
void check(Request& r) {
  if (r.sources.audio_path.empty() && r.sources.motion_path.empty())
    throw UsageError("give --audio FILE, --motion FILE or both");
  if (!r.skeleton.empty() && r.sources.motion_path.empty())
    throw UsageError("--skeleton needs --motion");
  if (!r.mapping_path.empty() && r.sources.motion_path.empty())
    throw UsageError("--mapping needs --motion");
  if (r.offset == "auto") {
    if (r.sources.audio_path.empty() || r.sources.motion_path.empty())
      throw UsageError(
          "--offset auto needs --audio and --motion (it lines up the one with the other)");
    // The estimate is used for this analysis and written under "offset_estimate".
    r.inputs.estimate_offset = true;
    r.inputs.apply_estimated_offset = true;
  } else {
    std::from_chars(r.offset.data(), r.offset.data() + r.offset.size(), r.inputs.offset_s);
    // (CLI11's validator checked that it is a finite number in range)
  }
  r.inputs.drift_ppm = r.drift_ppm;
  r.inputs.method = r.method == "music" ? Method::Music : Method::Motion;
  if (r.inputs.method == Method::Motion && r.sources.motion_path.empty())
    throw UsageError("--method motion needs --motion");
  r.inputs.tempo_bpm = given(r.tempo, r.tempo_bpm);
  r.inputs.first_beat_s = given(r.first_beat, r.first_beat_s);
  if (r.inputs.first_beat_s && !r.inputs.tempo_bpm) throw UsageError("--first-beat needs --tempo");
  r.inputs.downbeat_s = given(r.downbeat, r.downbeat_s);
  if (!r.tap_times.empty() && r.tempo && r.tempo->count() > 0)
    throw UsageError("give --tempo or --tap-times, not both");
}

int run_analyze(Request& r) {
  try {
    check(r);
  } catch (const UsageError& e) {
    return usage_failure(kName, e.what());
  }
  try {
    if (!r.params_path.empty()) r.parameters = read_parameters_file(r.params_path, r.mapping_path);
    if (!r.tap_times.empty()) {
      const std::optional<TapTempo> tapped = tempo_from_taps(read_tap_times(r.tap_times));
      if (!tapped)
        throw FileError(r.tap_times, "",
                        "needs at least 3 taps about a beat apart (0.2 to 2 s) to give a tempo");
      r.inputs.tempo_bpm = tapped->bpm;
      r.inputs.first_beat_s = tapped->first_beat_s;
      std::cerr << kName << ": tapped tempo " << tapped->bpm << " BPM from " << tapped->taps_used
                << " taps\n";
    }
    const AnalysisFiles files{r.sources.audio_path, r.sources.motion_path, r.skeleton,
                              r.mapping_path};
    const AnalysisRun run = analyse_files(files, r.inputs, r.parameters, [](double duration) {
      return duration > kProgressAfterSeconds ? stderr_progress() : ProgressCallback{};
    });
    const AnalysisResult& result = run.result;
    for (const std::string& note : run.notes) std::cerr << kName << ": " << note << "\n";
    const std::string text = json_text(analysis_to_json(result, run.sources)) + "\n";
    if (r.out.empty())
      std::cout << text << std::flush;
    else
      write_text_atomically(r.out, text);
  } catch (const std::exception& e) {  // FileError names file, position and reason; or e.g. a
                                       // motion too degenerate for the body frame
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

Command add_analyze_command(CLI::App& keypose) {
  CLI::App* cmd = keypose.add_subcommand(
      "analyze",
      "Find the beats, the key poses and the motion primitives of a performance from its music "
      "and/or motion capture; writes the keypose.analysis/1 JSON.");
  cmd->footer(
      "At least one of --audio and --motion: music alone gives the beats; motion alone gives key "
      "poses from a rhythm estimated from the motion (or from --tempo). An AMC file finds its ASF "
      "beside it by CMU's naming (143_35.amc -> 143.asf) unless --skeleton names it. Times are "
      "seconds on the motion clock.");
  auto r = std::make_shared<Request>();
  cmd->add_option("--audio", r->sources.audio_path, "The music (WAV, FLAC, Ogg, ...)")
      ->type_name("FILE");
  cmd->add_option("--motion", r->sources.motion_path, "The motion capture (C3D, BVH, ASF/AMC)")
      ->type_name("FILE");
  cmd->add_option("--skeleton", r->skeleton, "The ASF skeleton of an AMC motion")
      ->type_name("FILE.asf");
  cmd->add_option("--mapping", r->mapping_path,
                  "Which markers are the hands, feet, waist, shoulders and head "
                  "(docs/body-mapping.md; keypose mapping suggests one)")
      ->type_name("MAP.json");
  cmd->add_option("--offset", r->offset,
                  "Seconds to add to motion times to get music times (-3600 to 3600, default 0), "
                  "or auto: estimated from where the dancer stops on the music's beats, with its "
                  "confidence in the analysis (offset_estimate)")
      ->type_name("S|auto")
      ->check(word_or_finite_in("auto", -kMaxOffsetS, kMaxOffsetS));
  cmd->add_option("--drift", r->drift_ppm,
                  "How fast the capture's clock runs against the music's, in parts per million "
                  "(-1000 to 1000, default 0): audio time = offset + motion time * (1 + PPM/1e6)")
      ->type_name("PPM")
      ->check(finite_in(-kMaxDriftPpm, kMaxDriftPpm));
  cmd->add_option("--method", r->method,
                  "music: key poses on the music's beats (default); motion: the motion-only "
                  "baseline")
      ->type_name("music|motion")
      ->check(one_of({"music", "motion"}));
  r->tempo =
      cmd->add_option("--tempo", r->tempo_bpm,
                      "A known tempo (10 to 400) instead of the estimated one: with --audio it "
                      "guides the music's tracker (the beats follow the music's tempo "
                      "changes), where the music bears it out within 5 %")
          ->type_name("BPM")
          ->check(finite_in(10, 400));
  r->first_beat =
      cmd->add_option("--first-beat", r->first_beat_s, "The time of a beat, with --tempo")
          ->type_name("S")
          ->check(finite_in(-3600, 36000));
  r->downbeat = cmd->add_option("--downbeat", r->downbeat_s,
                                "The time of a beat that starts a bar: the bars run through the "
                                "beat nearest it (with --tempo and no --first-beat, it is the "
                                "marked beat too)")
                    ->type_name("S")
                    ->check(finite_in(-3600, 36000));
  cmd->add_option("--tap-times", r->tap_times,
                  "Times tapped along with the beat, one per line (seconds, motion clock; an "
                  "Audacity label track reads too): the tempo and a beat, as --tempo and "
                  "--first-beat")
      ->type_name("T.txt");
  cmd->add_option("--params", r->params_path, "Detection parameters (JSON) to use")
      ->type_name("P.json");
  cmd->add_option("--out", r->out, "Where to write the analysis (default: stdout)")
      ->type_name("A.json");
  return {cmd, [r] { return run_analyze(*r); }};
}

}  // namespace kp::cli
