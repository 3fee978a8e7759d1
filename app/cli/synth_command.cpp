// `keypose synth`: writes a synthetic performance (music, motion, truth), a demo session, or a
// whole generated set for measurements (bench/README.md, "Synthetic sets").
#include <charconv>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "annotation/session_file.h"
#include "cli/cli.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "synth/performance_synth.h"
#include "synth/synthetic_set.h"
#include "synth/truth_file.h"

namespace kp::cli {
namespace {

namespace fs = std::filesystem;
using synth::SynthSettings;

constexpr const char* kSynthUsage =
    "usage: keypose synth --out DIR [--seed N] [--duration S] [--bpm X] [--fps F]\n"
    "         tempo:  [--accelerate TO_BPM] [--tempo-map TIME:BPM,TIME:BPM,...]\n"
    "         music:  [--sample-rate HZ] [--intro S] [--intro-kind drone|silence] [--no-drums]\n"
    "                 [--no-offbeats] [--offbeat-level X] [--stereo]\n"
    "         motion: [--noise MM] [--gaps N] [--gap-length MIN:MAX] [--jitter S] [--sloppy P]\n"
    "                 [--decoys N] [--hold S] [--pauses P] [--phrase MIN:MAX] (beats between\n"
    "                 key poses) [--format c3d|bvh|both]\n"
    "         clocks: [--offset S] [--drift PPM] (audio = offset + motion * (1 + PPM / 1e6))\n"
    "         output: [--demo] (also write DIR/demo-session.json) [--set N] (N performances in\n"
    "                 DIR/perf-01.. for measurements, seeds from --seed, default 1000) [--quiet]\n";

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

class BadArguments : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

double parse_number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw BadArguments(option + " needs a number, not '" + text + "'");
  return v;
}

long long parse_integer(const std::string& option, const std::string& text) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end)
    throw BadArguments(option + " needs a whole number, not '" + text + "'");
  return v;
}

SynthRequest parse_request(const std::vector<std::string>& args) {
  SynthRequest r;
  SynthSettings& s = r.settings;
  using Setter = std::function<void(const std::string&, const std::string&)>;
  const std::map<std::string, Setter> with_value = {
      {"--out", [&](auto&, auto& v) { r.out = v; }},
      {"--seed",
       [&](auto& o, auto& v) {
         const long long seed = parse_integer(o, v);
         if (seed < 0) throw BadArguments("--seed must not be negative");
         s.seed = uint64_t(seed);
         r.seed_given = true;
       }},
      {"--duration",
       [&](auto& o, auto& v) {
         s.duration_s = parse_number(o, v);
         r.duration_given = true;
       }},
      {"--bpm", [&](auto& o, auto& v) { s.bpm = parse_number(o, v); }},
      {"--accelerate", [&](auto& o, auto& v) { s.accelerate_to_bpm = parse_number(o, v); }},
      {"--tempo-map", [&](auto&, auto& v) { s.tempo_map = v; }},
      {"--fps", [&](auto& o, auto& v) { s.fps = parse_number(o, v); }},
      {"--sample-rate", [&](auto& o, auto& v) { s.sample_rate = parse_number(o, v); }},
      {"--intro", [&](auto& o, auto& v) { s.intro_s = parse_number(o, v); }},
      {"--intro-kind",
       [&](auto&, auto& v) {
         if (v != "drone" && v != "silence")
           throw BadArguments("--intro-kind is drone or silence, not '" + v + "'");
         s.intro = v == "drone" ? synth::IntroKind::Drone : synth::IntroKind::Silence;
       }},
      {"--offbeat-level", [&](auto& o, auto& v) { s.offbeat_level = parse_number(o, v); }},
      {"--noise", [&](auto& o, auto& v) { s.noise_mm = parse_number(o, v); }},
      {"--gaps",
       [&](auto& o, auto& v) { s.gaps = int(std::clamp(parse_integer(o, v), -1ll, 1000000ll)); }},
      {"--gap-length",
       [&](auto& o, auto& v) {
         const auto colon = v.find(':');
         if (colon == std::string::npos)
           throw BadArguments("--gap-length needs MIN:MAX seconds, not '" + v + "'");
         s.gap_min_s = parse_number(o, v.substr(0, colon));
         s.gap_max_s = parse_number(o, v.substr(colon + 1));
       }},
      {"--jitter", [&](auto& o, auto& v) { s.dance.jitter_s = parse_number(o, v); }},
      {"--sloppy", [&](auto& o, auto& v) { s.dance.sloppy_probability = parse_number(o, v); }},
      {"--decoys",
       [&](auto& o, auto& v) {
         s.dance.decoys = int(std::clamp(parse_integer(o, v), -2ll, 1000000ll));
       }},
      {"--hold", [&](auto& o, auto& v) { s.dance.hold_max_s = parse_number(o, v); }},
      {"--phrase",
       [&](auto& o, auto& v) {
         const auto colon = v.find(':');
         if (colon == std::string::npos)
           throw BadArguments("--phrase needs MIN:MAX beats, not '" + v + "'");
         s.dance.phrase_min_beats =
             int(std::clamp(parse_integer(o, v.substr(0, colon)), -1ll, 1000ll));
         s.dance.phrase_max_beats =
             int(std::clamp(parse_integer(o, v.substr(colon + 1)), -1ll, 1000ll));
       }},
      {"--pauses", [&](auto& o, auto& v) { s.dance.pause_probability = parse_number(o, v); }},
      {"--offset", [&](auto& o, auto& v) { s.offset_s = parse_number(o, v); }},
      {"--drift", [&](auto& o, auto& v) { s.drift_ppm = parse_number(o, v); }},
      {"--format",
       [&](auto&, auto& v) {
         if (v == "c3d")
           r.format = synth::MotionFormat::C3d;
         else if (v == "bvh")
           r.format = synth::MotionFormat::Bvh;
         else if (v == "both")
           r.format = synth::MotionFormat::Both;
         else
           throw BadArguments("--format is c3d, bvh or both, not '" + v + "'");
       }},
      {"--set",
       [&](auto& o, auto& v) {
         const long long n = parse_integer(o, v);
         if (n < 1 || n > 1000) throw BadArguments("--set needs a count between 1 and 1000");
         r.set_count = int(n);
       }},
  };
  const std::map<std::string, std::function<void()>> flags = {
      {"--no-drums", [&] { s.drums = false; }}, {"--no-offbeats", [&] { s.offbeat_notes = false; }},
      {"--stereo", [&] { s.stereo = true; }},   {"--demo", [&] { r.demo = true; }},
      {"--quiet", [&] { r.quiet = true; }},
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (auto f = flags.find(a); f != flags.end()) {
      f->second();
    } else if (auto w = with_value.find(a); w != with_value.end()) {
      if (i + 1 >= args.size()) throw BadArguments(a + " needs a value");
      w->second(a, args[++i]);
    } else {
      throw BadArguments("unknown option '" + a + "' (try keypose synth --help)");
    }
  }
  if (r.out.empty()) throw BadArguments("--out DIR is required");
  if (r.demo && r.set_count > 0) throw BadArguments("--demo and --set cannot be combined");
  return r;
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

}  // namespace

int synth_command(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << kSynthUsage;
      return kExitOk;
    }
  SynthRequest request;
  try {
    request = parse_request(args);
    if (request.set_count == 0) synth::validate(request.settings);
  } catch (const std::invalid_argument& e) {
    std::cerr << "keypose synth: " << e.what() << "\n";
    return kExitBadArguments;
  } catch (const BadArguments& e) {
    std::cerr << "keypose synth: " << e.what() << "\n";
    return kExitBadArguments;
  }
  try {
    if (request.set_count > 0) return write_set(request);
    const synth::Performance p = synth::synthesize_performance(request.settings);
    const synth::WrittenFiles files = synth::write_performance(p, request.out, request.format);
    if (request.demo) write_demo_session(p, files);
    if (!request.quiet) std::cout << summary(p, files);
  } catch (const FileError& e) {
    std::cerr << "keypose synth: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "keypose synth: " << e.what() << "\n";
    return kExitBadArguments;
  }
  return kExitOk;
}

}  // namespace kp::cli
