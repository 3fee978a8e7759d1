#pragma once
// truth.json: everything known about a synthetic performance (schema "keypose.synth-truth/1"):
// the generation settings, the tempo map, the beats, the key poses (time, the parts that stop,
// each part's own stop time, sloppy arm, hold), the decoys, the marker gaps and the files. Times
// are seconds on the MOTION clock unless a key ends in "_audio"
// (audio = offset_s + motion * (1 + drift_ppm / 1e6)).
// The "keyposes" array has the same {"time_s", "frame", "parts"} fields as `keypose analyze`
// output, so anything that reads a reference key pose list from JSON can read this file.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/performance_synth.h"

namespace kp::synth {

inline constexpr const char* kTruthSchema = "keypose.synth-truth/1";

nlohmann::json settings_to_json(const SynthSettings& settings);
nlohmann::json truth_to_json(const Performance& performance, const WrittenFiles& files);

// What a reader of truth.json gets back (motion clock).
struct SynthTruth {
  double offset_s = 0.0;
  double drift_ppm = 0.0;  // audio = offset_s + motion * (1 + drift_ppm / 1e6)
  double frame_rate = 0.0;
  double duration_s = 0.0;
  std::vector<TempoNode> tempo;
  std::vector<double> beats_s;
  std::vector<TruthKeyPose> key_poses;
  std::vector<TruthDecoy> decoys;
  std::vector<TruthGap> gaps;
  nlohmann::json generator;  // the settings, as settings_to_json wrote them
};

// Throws FileError (file, field, reason) for an unreadable, malformed or other-schema file.
SynthTruth read_synth_truth(const std::string& path);

}  // namespace kp::synth
