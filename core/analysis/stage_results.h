#pragma once
// What each stage of the analysis publishes (docs/architecture.md, "Data flow"): an immutable
// result shared by pointer, with a generation number that is new whenever the result is, and the
// inputs and parameters that made it (Sonic Visualiser's derived models record how they were
// made). A stage is stale exactly when what it would be made from now differs from what its
// published result records; whoever keeps a result's pointer keeps its memory, and dropping the
// pointer frees it.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "analysis/analysis_result.h"
#include "analysis/offset_estimate.h"
#include "analysis/part_candidates.h"
#include "audio/audio_analysis.h"
#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "motion/motion_processing.h"

namespace kp {

// 0 is "never made"; a pipeline numbers its results 1, 2, 3, ... across all its stages.
using Generation = std::uint64_t;

// The parameter values a stage reads, by key (Parameters' keys; "variant" is 1 for "paper").
using StageParameters = std::map<std::string, double>;

struct AudioStageResult {
  Generation generation = 0;
  std::string music;           // the music's identity (AudioSource::identity)
  StageParameters parameters;  // beats.* and the variant
  // Onsets and beats on the audio clock. The spectrogram keeps its shape (frames, bins, rates)
  // but no power values: those go to the pipeline's SpectrogramConsumer, if any, and no further.
  AudioAnalysis analysis;
  double duration_s = 0.0;  // of the music
};

struct MotionStageResult {
  Generation generation = 0;
  std::shared_ptr<const MotionClip> clip;  // the clip it was made from
  std::shared_ptr<const BodyModel> body;   // as given (null: detected from the clip)
  std::string source;                      // MotionSource::identity, when it was loaded from one
  StageParameters parameters;              // motion.*
  ProcessedMotion motion;
  SpeedScale scale;  // the reference speeds (motion.reference_percentile)
};

// Where the motion's stops line up with the music (analysis/offset_estimation.h).
struct OffsetStageResult {
  Generation generation = 0;
  Generation audio = 0, motion = 0;
  OffsetSearch search;
  OffsetEstimate estimate;  // not found without music or motion
};

// The music tracked again with a typed tempo as its prior, on the music's clock, and the prior
// that made it (audio clock): a later run with the same prior on the same music (an offset moved
// with the marked beat moving along, a threshold changed) takes these beats instead of reading
// the music again.
struct GuidedBeats {
  double prior_bpm = 0.0;
  double prior_beat_s = -1.0;      // -1: no marked beat
  std::optional<BeatTrack> beats;  // none: the music does not bear the tempo out
};

// The beats on the motion clock: the music's mapped through the clocks, a typed-in tempo's grid,
// or a rhythm read from the motion.
struct BeatStageResult {
  Generation generation = 0;
  Generation audio = 0, motion = 0;  // the stage results it was made from (0: none)
  TimeMapping clocks;                // the mapping used (given, or the estimate applied)
  std::optional<double> tempo_bpm, first_beat_s, downbeat_s;
  StageParameters parameters;  // beats.*
  BeatTrack beats;
  std::string source;                 // "music", "motion", "tempo" or empty (no beats)
  std::optional<GuidedBeats> guided;  // with a typed tempo and music, unless it could not be read
};

struct RuleStageResult {
  Generation generation = 0;
  Generation beats = 0, motion = 0;
  Generation offset = 0;  // the offset estimate it reports (0: none asked for)
  Method method = Method::Music;
  StageParameters parameters;  // every parameter (the result records them all)
  std::shared_ptr<const AnalysisResult> result;
};

}  // namespace kp
