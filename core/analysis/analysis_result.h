#pragma once
// What one analysis produces (docs/export-formats.md: the analysis JSON is its serialisation).
// Every time is seconds on the MOTION clock.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/offset_estimate.h"
#include "analysis/primitive_classes.h"
#include "analysis/time_mapping.h"
#include "audio/audio_analysis.h"
#include "motion/body_model.h"
#include "motion/speed_curves.h"

namespace kp {

enum class Method { Music, Motion };  // music-aware (the paper) or motion-only baseline ([8])

// Candidate groups of the rule: left hand, right hand, feet (both feet together), CoM.
enum class CandidateGroup : int { LeftHand = 0, RightHand, Feet, Com };
inline constexpr int kCandidateGroupCount = 4;
inline constexpr std::array<const char*, kCandidateGroupCount> kCandidateGroupKeys = {
    "left_hand", "right_hand", "feet", "com"};

struct Candidate {
  double time_s = 0.0;
  double speed = 0.0;  // m/s at the candidate (feet: 0 at a stop or start)
  enum class Kind { Stop, Start, Still } kind = Kind::Stop;
  // The time span the part is still (default variant: the whole flat-bottomed stop, or a long
  // stillness); equal to time_s for an instant (the paper's minima, a foot's start or stop).
  double start_s = 0.0;
  double end_s = 0.0;
};

struct KeyPoseDetection {
  double time_s = 0.0;
  int frame = 0;                   // nearest motion frame
  std::vector<std::string> parts;  // candidate group keys that supported it
  double beat_time_s = 0.0;        // the beat it was snapped to (== time_s for Music)
  // Which rule found it: "stop" (the paper's rule: limbs and CoM stop on the beat), "dip" (the
  // whole body slows on the beat without stopping, rule.body_dips), "baseline" (motion only).
  std::string rule = "stop";
  bool operator==(const KeyPoseDetection&) const = default;
};

struct Segment {
  double start_s = 0.0;
  double end_s = 0.0;
};

// Thresholds in physical units after scaling to the performance, per speed curve, for drawing.
struct PartThresholds {
  double stop_speed = 0.0;  // m/s: a stop must be slower than this
  double peak_speed = 0.0;  // m/s: the motion between two stops must exceed this
};

struct AnalysisResult {
  Method method = Method::Music;
  double offset_s = 0.0;   // the clocks as analysed (analysis/time_mapping.h): audio time =
  double drift_ppm = 0.0;  //   offset + motion time * (1 + drift_ppm / 1e6)
  // When asked for: the mapping the stops and the music suggest, and how sure that is.
  std::optional<OffsetEstimate> offset_estimate;
  // The rhythm the master gave (AnalysisInputs, motion clock): a tempo, a beat and a bar, each
  // absent when the analysis found its own. Kept so that the analysis can be run again as it was.
  std::optional<double> tempo_bpm;
  std::optional<double> first_beat_s;
  std::optional<double> downbeat_s;
  std::string beat_source;     // "music", "motion" (rhythm from the motion), "tempo" (typed in)
  BeatTrack beats;             // motion clock
  bool tempo_doubled = false;  // the half-tempo guard doubled the tracker's beats
  std::array<std::vector<Candidate>, kCandidateGroupCount> candidates;
  std::vector<KeyPoseDetection> keyposes;
  // Both methods' key poses, for side-by-side evaluation: [0] music-aware (empty without beats),
  // [1] the motion-only baseline. `keyposes` is the one `method` chose.
  std::array<std::vector<KeyPoseDetection>, 2> keyposes_by_method;
  std::vector<Segment> segments;
  std::array<PartThresholds, kPartCount> thresholds;
  nlohmann::json parameters;  // the Parameters that produced this (provenance)
  std::string program_version;
  // A partial body: per part (kAllParts order), the landmarks its speed curve needs that the body
  // model lacks (motion/rule_inputs.h); that curve has no candidates. All empty for a whole body.
  std::array<std::vector<Landmark>, kPartCount> missing_rule_inputs;
  DanceStructure structure;  // classes of the primitives `segments` (analysis/primitive_classes.h)

  TimeMapping clocks() const { return {offset_s, drift_ppm}; }
};

}  // namespace kp
