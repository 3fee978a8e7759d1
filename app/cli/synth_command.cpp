// `keypose synth`: writes a synthetic performance (music, motion, truth), a demo session, or a
// whole generated set for measurements (bench/README.md, "Synthetic sets").
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "annotation/session_file.h"
#include "cli/cli.h"
#include "cli/cli_options.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "synth/performance_synth.h"
#include "synth/synthetic_set.h"
#include "synth/truth_file.h"

namespace kp::cli {
namespace {

namespace fs = std::filesystem;
using synth::SynthSettings;

constexpr const char* kName = "keypose synth";

struct SynthRequest {
  SynthSettings settings;
  std::string out;
  synth::MotionFormat format = synth::MotionFormat::Both;
  bool demo = false;
  bool quiet = false;
  int set_count = 0;
  bool seed_given = false;
  bool duration_given = false;
};

// The options whose text needs more than CLI11's conversion: parsed by `finish`.
struct RawOptions {
  long long seed = 0, gaps = 0, decoys = 0, set_count = 0;
  bool no_drums = false, no_offbeats = false;
  double accelerate_to_bpm = 0.0;
  std::string gap_length, phrase, intro_kind, format, phrase_moves, proportions;
  long long phrases = 0;
  double mirror = -1.0, timing_error = -1.0;
  bool second_dancer = false;
  const CLI::Option* phrases_option = nullptr;
  const CLI::Option* accelerate_option = nullptr;
  const CLI::Option* seed_option = nullptr;
  const CLI::Option* set_option = nullptr;
  const CLI::Option* duration_option = nullptr;
  const CLI::Option* gaps_option = nullptr;
  const CLI::Option* decoys_option = nullptr;
};

// "MIN:MAX" as two numbers.
std::pair<std::string, std::string> split_range(const std::string& option, const std::string& v,
                                                const char* unit) {
  const auto colon = v.find(':');
  if (colon == std::string::npos)
    throw UsageError(option + " needs MIN:MAX " + unit + ", not '" + v + "'");
  return {v.substr(0, colon), v.substr(colon + 1)};
}

double parse_number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw UsageError(option + " needs a number, not '" + text + "'");
  return v;
}

long long parse_integer(const std::string& option, const std::string& text) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end)
    throw UsageError(option + " needs a whole number, not '" + text + "'");
  return v;
}

void add_synth_options(CLI::App& cmd, SynthRequest& r, RawOptions& raw) {
  SynthSettings& s = r.settings;
  const auto number = [&cmd](const char* name, double& target, const char* help, const char* unit,
                             const char* group) {
    return cmd.add_option(name, target, help)
        ->type_name(unit)
        ->check(finite_number())
        ->group(group);
  };
  cmd.add_option("--out", r.out, "The folder to write into, created (required)")->type_name("DIR");
  raw.seed_option =
      cmd.add_option("--seed", raw.seed, "The random seed (default 1)")->type_name("N");
  raw.duration_option =
      number("--duration", s.duration_s, "Length in seconds (default 30)", "S", "Options");
  number("--bpm", s.bpm, "Tempo at the start (default 100)", "X", "Options");
  number("--fps", s.fps, "Motion frame rate (default 120)", "F", "Options");

  raw.accelerate_option =
      number("--accelerate", raw.accelerate_to_bpm,
             "Speed up linearly from --bpm to this at the end", "TO_BPM", "Tempo");
  cmd.add_option("--tempo-map", s.tempo_map, "Tempo changes, overriding --bpm and --accelerate")
      ->type_name("TIME:BPM,...")
      ->group("Tempo");

  number("--sample-rate", s.sample_rate, "Music sample rate (default 44100)", "HZ", "Music");
  number("--intro", s.intro_s, "Time before the first beat (default 2)", "S", "Music");
  cmd.add_option("--intro-kind", raw.intro_kind, "What plays before the first beat (default drone)")
      ->type_name("drone|silence")
      ->check(one_of({"drone", "silence"}))
      ->group("Music");
  cmd.add_flag("--no-drums", raw.no_drums, "No drums")->group("Music");
  cmd.add_flag("--no-offbeats", raw.no_offbeats, "No notes between the beats")->group("Music");
  number("--offbeat-level", s.offbeat_level, "Loudness of the off-beat notes (default 0.6)", "X",
         "Music");
  cmd.add_flag("--stereo", s.stereo, "Two channels: strings left, drums right")->group("Music");

  number("--noise", s.noise_mm, "Marker noise, standard deviation (default 0)", "MM", "Motion");
  raw.gaps_option = cmd.add_option("--gaps", raw.gaps, "Missing-marker stretches in the C3D")
                        ->type_name("N")
                        ->group("Motion");
  cmd.add_option("--gap-length", raw.gap_length, "Range of gap lengths (default 0.03:0.15)")
      ->type_name("MIN:MAX")
      ->group("Motion");
  number("--jitter", s.dance.jitter_s, "Spread of each part's stop about its beat", "S", "Motion");
  number("--sloppy", s.dance.sloppy_probability,
         "Chance that one arm keeps moving through a key pose", "P", "Motion");
  raw.decoys_option =
      cmd.add_option("--decoys", raw.decoys, "Walking moments that look like key poses")
          ->type_name("N")
          ->group("Motion");
  number("--hold", s.dance.hold_max_s, "Longest hold of a key pose", "S", "Motion");
  number("--pauses", s.dance.pause_probability,
         "Chance per segment that one hand pauses on an off-beat", "P", "Motion");
  cmd.add_option("--phrase", raw.phrase, "Beats between key poses (default 2:4)")
      ->type_name("MIN:MAX")
      ->group("Motion");
  raw.phrases_option =
      cmd.add_option("--phrases", raw.phrases,
                     "A choreography of N repeated phrases (the true classes in truth.json)")
          ->type_name("N")
          ->group("Structure");
  cmd.add_option("--phrase-moves", raw.phrase_moves, "Primitives per phrase (default 2:3)")
      ->type_name("MIN:MAX")
      ->group("Structure");
  number("--mirror", raw.mirror, "Chance that a repeat is danced mirrored (default 0.35)", "P",
         "Structure");
  cmd.add_flag("--second-dancer", raw.second_dancer,
               "The same choreography danced by a second dancer of other proportions, late or "
               "early at each key pose by a known error (truth.json: timing_errors_s)")
      ->group("Structure");
  cmd.add_option("--proportions", raw.proportions,
                 "The second dancer's legs, arms and torso against the first (default "
                 "1.08:1.12:1.05)")
      ->type_name("LEGS:ARMS:TORSO")
      ->group("Structure");
  number("--timing-error", raw.timing_error,
         "The second dancer's timing error, standard deviation (default 0.03)", "S", "Structure");
  cmd.add_option("--format", raw.format, "Motion files to write (default both)")
      ->type_name("c3d|bvh|both")
      ->check(one_of({"c3d", "bvh", "both"}))
      ->group("Motion");

  number("--offset", s.offset_s, "Music clock minus motion clock at the start", "S", "Clocks");
  number("--drift", s.drift_ppm,
         "Capture clock rate error: audio = offset + motion * (1 + PPM / 1e6)", "PPM", "Clocks");

  cmd.add_flag("--demo", r.demo, "Also write DIR/demo-session.json")->group("Output");
  raw.set_option = cmd.add_option("--set", raw.set_count,
                                  "N (1 to 1000) performances in DIR/perf-01.. for measurements "
                                  "(seeds from --seed, default "
                                  "1000)")
                       ->type_name("N")
                       ->group("Output");
  cmd.add_flag("--quiet", r.quiet, "Print nothing on success")->group("Output");
}

// The phrase choreography and the second dancer (bench/README.md, "Structure and comparison").
void finish_structure(SynthSettings& s, const RawOptions& raw) {
  const bool phrase_options = !raw.phrase_moves.empty() || raw.mirror >= 0.0;
  if (raw.phrases_option->count() > 0 || phrase_options) {
    synth::PhraseSettings p;
    if (raw.phrases_option->count() > 0) {
      if (raw.phrases < 1 || raw.phrases > 26)
        throw UsageError("--phrases needs a count between 1 and 26");
      p.phrase_count = int(raw.phrases);
    }
    if (!raw.phrase_moves.empty()) {
      const auto [min, max] = split_range("--phrase-moves", raw.phrase_moves, "primitives");
      p.moves_min = int(parse_integer("--phrase-moves", min));
      p.moves_max = int(parse_integer("--phrase-moves", max));
      if (p.moves_min < 1 || p.moves_max < p.moves_min || p.moves_max > 8)
        throw UsageError("--phrase-moves needs 1 <= MIN <= MAX <= 8");
    }
    if (raw.mirror >= 0.0) {
      if (raw.mirror > 1.0) throw UsageError("--mirror needs a chance between 0 and 1");
      p.mirror_probability = raw.mirror;
    }
    s.phrases = p;
  }
  const bool dancer_options = !raw.proportions.empty() || raw.timing_error >= 0.0;
  if (dancer_options && !raw.second_dancer)
    throw UsageError("--proportions and --timing-error need --second-dancer");
  if (!raw.second_dancer) return;
  synth::SecondDancerSettings d;
  if (!raw.proportions.empty()) {
    const auto [legs, rest] = split_range("--proportions", raw.proportions, "ratios");
    const auto [arms, torso] = split_range("--proportions", rest, "ratios");
    d.body = {parse_number("--proportions", legs), parse_number("--proportions", arms),
              parse_number("--proportions", torso)};
    for (double r : {d.body.legs, d.body.arms, d.body.torso})
      if (r < 0.5 || r > 2.0) throw UsageError("--proportions needs ratios between 0.5 and 2");
  }
  if (raw.timing_error >= 0.0) {
    if (raw.timing_error > 0.5) throw UsageError("--timing-error needs at most 0.5 s");
    d.timing_error_s = raw.timing_error;
  }
  s.second_dancer = d;
}

// The settings CLI11 could not set alone; UsageError for the first problem.
void finish(SynthRequest& r, const RawOptions& raw) {
  SynthSettings& s = r.settings;
  if (raw.accelerate_option->count() > 0) s.accelerate_to_bpm = raw.accelerate_to_bpm;
  if (raw.seed < 0) throw UsageError("--seed must not be negative");
  if (raw.set_option->count() > 0) {
    if (raw.set_count < 1 || raw.set_count > 1000)
      throw UsageError("--set needs a count between 1 and 1000");
    r.set_count = int(raw.set_count);
  }
  if (raw.seed_option->count() > 0) {
    s.seed = uint64_t(raw.seed);
    r.seed_given = true;
  }
  r.duration_given = raw.duration_option->count() > 0;
  if (raw.gaps_option->count() > 0) s.gaps = int(std::clamp(raw.gaps, -1ll, 1000000ll));
  if (raw.decoys_option->count() > 0) s.dance.decoys = int(std::clamp(raw.decoys, -2ll, 1000000ll));
  if (!raw.gap_length.empty()) {
    const auto [min, max] = split_range("--gap-length", raw.gap_length, "seconds");
    s.gap_min_s = parse_number("--gap-length", min);
    s.gap_max_s = parse_number("--gap-length", max);
  }
  if (!raw.phrase.empty()) {
    const auto [min, max] = split_range("--phrase", raw.phrase, "beats");
    s.dance.phrase_min_beats = int(std::clamp(parse_integer("--phrase", min), -1ll, 1000ll));
    s.dance.phrase_max_beats = int(std::clamp(parse_integer("--phrase", max), -1ll, 1000ll));
  }
  finish_structure(s, raw);
  if (!raw.intro_kind.empty())
    s.intro = raw.intro_kind == "drone" ? synth::IntroKind::Drone : synth::IntroKind::Silence;
  if (raw.no_drums) s.drums = false;
  if (raw.no_offbeats) s.offbeat_notes = false;
  if (raw.format == "c3d") r.format = synth::MotionFormat::C3d;
  if (raw.format == "bvh") r.format = synth::MotionFormat::Bvh;
  if (r.out.empty()) throw UsageError("--out DIR is required");
  if (r.demo && r.set_count > 0) throw UsageError("--demo and --set cannot be combined");
}

// The session the application opens on the demo: the music, the motion, and the true key poses
// as the reference annotation to score against.
void write_demo_session(const synth::Performance& p, const synth::WrittenFiles& files) {
  Session session;
  session.music_path = fs::absolute(files.music).string();
  session.motion_path = fs::absolute(files.c3d.empty() ? files.bvh : files.c3d).string();
  session.offset_s = p.settings.offset_s;
  ReferenceAnnotation reference;
  reference.source_path = fs::absolute(files.truth).string();
  reference.format = "json";
  for (const synth::TruthKeyPose& k : p.dance.key_poses) {
    reference.times_s.push_back(p.motion_time(k.time_s));
    reference.labels.push_back(k.sloppy_part.empty() ? "key pose"
                                                     : "key pose (sloppy " + k.sloppy_part + ")");
  }
  session.annotations.reference = reference;
  session.annotations.frame_rate = p.settings.fps;
  session.annotations.duration_s = p.settings.duration_s;
  write_session((fs::path(files.directory) / "demo-session.json").string(), session);
}

std::string summary(const synth::Performance& p, const synth::WrittenFiles& files) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "wrote " << files.directory << ": music.wav (" << p.music.duration_s() << " s, "
      << p.music.sample_rate << " Hz" << (p.music_stereo.empty() ? "" : ", stereo") << ")";
  if (!files.c3d.empty())
    out << ", motion.c3d (" << p.markers.frame_count << " frames at " << p.settings.fps
        << " fps, 39 markers)";
  if (!files.bvh.empty()) out << ", motion.bvh (21 joints)";
  const double bpm = p.beats_s.size() > 1 ? 60.0 * double(p.beats_s.size() - 1) /
                                                (p.beats_s.back() - p.beats_s.front())
                                          : 0.0;
  out << ", truth.json: " << p.beats_s.size() << " beats (mean " << bpm << " BPM), "
      << p.dance.key_poses.size() << " key poses, " << p.dance.decoys.size() << " decoys, "
      << p.gaps.size() << " gaps\n";
  return out.str();
}

int write_set(const SynthRequest& r) {
  const uint64_t first = r.seed_given ? r.settings.seed : synth::kMeasurementFirstSeed;
  const auto set = r.duration_given
                       ? synth::measurement_set(r.set_count, first, r.settings.duration_s)
                       : synth::measurement_set(r.set_count, first);
  nlohmann::json index = nlohmann::json::array();
  for (std::size_t i = 0; i < set.size(); ++i) {
    std::ostringstream name;
    name << "perf-" << std::setw(2) << std::setfill('0') << (i + 1);
    const synth::Performance p = synth::synthesize_performance(set[i]);
    const synth::WrittenFiles files =
        synth::write_performance(p, (fs::path(r.out) / name.str()).string(), r.format);
    if (!r.quiet) std::cout << summary(p, files);
    index.push_back({{"folder", name.str()},
                     {"settings", synth::settings_to_json(set[i])},
                     {"key_poses", p.dance.key_poses.size()},
                     {"decoys", p.dance.decoys.size()}});
  }
  write_text_atomically((fs::path(r.out) / "index.json").string(), index.dump(2) + "\n");
  return kExitOk;
}

int run_synth(SynthRequest& request, const RawOptions& raw) {
  try {
    finish(request, raw);
    if (request.set_count == 0) synth::validate(request.settings);
  } catch (const std::invalid_argument& e) {
    return usage_failure(kName, e.what());
  } catch (const UsageError& e) {
    return usage_failure(kName, e.what());
  }
  try {
    if (request.set_count > 0) return write_set(request);
    const synth::Performance p = synth::synthesize_performance(request.settings);
    const synth::WrittenFiles files = synth::write_performance(p, request.out, request.format);
    if (request.demo) write_demo_session(p, files);
    if (!request.quiet) std::cout << summary(p, files);
  } catch (const FileError& e) {
    std::cerr << kName << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << kName << ": " << e.what() << "\n";
    return kExitBadArguments;
  }
  return kExitOk;
}

}  // namespace

Command add_synth_command(CLI::App& keypose) {
  CLI::App* cmd = keypose.add_subcommand(
      "synth",
      "Write a synthetic performance (music.wav, motion.c3d/.bvh and truth.json with the true "
      "beats and key poses), a demo session, or a whole generated set for measurements.");
  auto request = std::make_shared<SynthRequest>();
  auto raw = std::make_shared<RawOptions>();
  add_synth_options(*cmd, *request, *raw);
  return {cmd, [request, raw] { return run_synth(*request, *raw); }};
}

}  // namespace kp::cli
