#pragma once
// The staged analysis (docs/architecture.md): audio -> beats; motion -> speeds;
// rules -> key poses. Each stage publishes an immutable result (analysis/stage_results.h) that
// records what made it; a stage runs again only when what it would be made from now differs, so a
// rule threshold change costs only the rule stage. Nothing else tracks what is stale: a caller
// that keeps display data derived from a stage keys it on that stage's generation.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "analysis/analysis_result.h"
#include "analysis/offset_estimate.h"
#include "analysis/parameters.h"
#include "analysis/stage_results.h"
#include "audio/audio_analysis.h"
#include "audio/audio_buffer.h"
#include "audio/audio_source.h"
#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "motion/motion_processing.h"
#include "motion/speed_curves.h"

namespace kp {

// A motion capture the motion stage loads itself, when it has to run: at the same time as the
// music is analysed, rather than before.
struct LoadedMotion {
  std::shared_ptr<const MotionClip> clip;
  std::shared_ptr<const BodyModel> body;  // null: BodyModel::detect(*clip)
};
struct MotionSource {
  std::string identity;  // e.g. the file's path; empty: none
  // Reads the capture (and finds its body); throws FileError (naming the file) when it cannot.
  std::function<LoadedMotion()> load;

  explicit operator bool() const { return !identity.empty(); }
};

struct AnalysisInputs {
  // The music: decoded samples, or (when `audio` is null) a source the audio stage opens only
  // when it has to run and reads a block at a time (and the beat stage, with a typed-in tempo,
  // near the beats). Neither: no music (motion only).
  std::shared_ptr<const AudioBuffer> audio;
  AudioSource audio_source = {};
  std::shared_ptr<const MotionClip> motion;  // may be null (beats only)
  std::shared_ptr<const BodyModel> body;     // null: BodyModel::detect(*motion)
  // Read by the motion stage when `motion` is null (its body is the loaded one, not `body`); a
  // source is known by its identity: the same identity is not read again.
  MotionSource motion_source = {};
  // The clocks (analysis/time_mapping.h): audio time = offset + motion time * (1 + drift / 1e6).
  double offset_s = 0.0;
  double drift_ppm = 0.0;
  // Find the clocks' mapping from the stops and the music (analysis/offset_estimation.h): the
  // estimate is published (AnalysisResult::offset_estimate) and, with apply_estimated_offset and
  // when one was found, maps the clocks instead of offset_s and drift_ppm.
  bool estimate_offset = false;
  bool apply_estimated_offset = false;
  OffsetSearch offset_search;
  Method method = Method::Music;
  std::optional<double> tempo_bpm;     // a typed-in or tapped tempo (motion clock)
  std::optional<double> first_beat_s;  // with tempo_bpm, a beat the master marked (motion clock)
  // A beat the master marked as the start of a bar (motion clock): the bars (BeatTrack's
  // downbeats_s) run through the beat nearest it, every meter-th beat (the music's meter, or 4
  // where it has none); with tempo_bpm and no first_beat_s it is the marked beat too.
  std::optional<double> downbeat_s;
  // With music, a typed-in tempo guides its tracker as a prior (and the marked beat sets the
  // phase), so that the beat stage reads the music again; without music, beyond
  // beats.min_bpm-max_bpm, with the paper variant, or where the music's beats do not come within
  // 5 % of it, it makes a grid of its own. Without either, the rhythm comes from the motion.

  TimeMapping clocks() const { return {offset_s, drift_ppm}; }
};

// The pure entry point: everything from scratch.
AnalysisResult analyze(const AnalysisInputs& inputs, const Parameters& parameters,
                       const ProgressCallback& progress = {},
                       const std::atomic<bool>* cancel = nullptr);

// How many times each stage has run since the pipeline was made (the test of "a rule threshold
// change re-runs only the rules"). `beats` is putting the beats on the motion clock: shifting the
// music's beats by the offset, or reading a rhythm from the motion or a typed-in tempo.
struct StageRunCounts {
  int audio = 0, motion = 0, beats = 0, rules = 0;
  bool operator==(const StageRunCounts&) const = default;
};

// Receives the power spectrogram (bins up to 3 kHz, BeatTrackerParams::spectrogram_max_hz) a
// chunk of frames at a time, in order, each time the audio stage runs, on the thread running it
// (audio/audio_analysis.h, PowerSink). The pipeline keeps none of it: without a consumer only one
// bin a frame is made (the spectrogram's shape) and dropped, and with one the power is never all
// there at once.
using SpectrogramConsumer = PowerSink;

class AnalysisPipeline {
public:
  void set_inputs(const AnalysisInputs& inputs);
  void set_parameters(const Parameters& parameters);
  void set_spectrogram_consumer(SpectrogramConsumer consumer) {
    spectrogram_consumer_ = std::move(consumer);
  }
  // Forgets the audio stage, so that the next run makes it again (and feeds the consumer): for a
  // caller that lost what it was building from the spectrogram (cancelled half-way).
  void discard_audio_stage() { audio_.reset(); }

  // Runs the stale stages and returns the result. Thread-compatible: one thread at a time. When
  // cancelled, or when a stage throws, the results published before stay as they were.
  const AnalysisResult& run(const ProgressCallback& progress = {},
                            const std::atomic<bool>* cancel = nullptr);

  // The published stage results (null before their stage first ran). A result's pointer stays
  // valid, unchanged, for as long as its holder keeps it.
  std::shared_ptr<const AudioStageResult> audio_stage() const { return audio_; }
  std::shared_ptr<const MotionStageResult> motion_stage() const { return motion_; }
  std::shared_ptr<const OffsetStageResult> offset_stage() const { return offset_; }
  std::shared_ptr<const BeatStageResult> beat_stage() const { return beats_; }
  std::shared_ptr<const RuleStageResult> rule_stage() const { return rules_; }

  // Shorthands for the stage outputs: null when that stage had no input or has not run.
  const AudioAnalysis* audio_analysis() const;
  const SpeedCurves* speeds() const;
  const ProcessedMotion* processed_motion() const;
  const AnalysisResult& result() const;
  const StageRunCounts& stage_runs() const { return runs_; }
  int offset_runs() const { return offset_runs_; }  // offset estimates made

private:
  // What each stage would be made from now.
  std::string music_identity() const;
  StageParameters audio_parameters() const;
  StageParameters motion_parameters() const;
  bool audio_stale() const;
  bool motion_stale() const;
  bool offset_stale() const;
  TimeMapping clocks_for_beats() const;
  bool beats_stale() const;
  bool rules_stale() const;

  // Each makes its stage's new result (its generation still 0); run() numbers and publishes it.
  // run_audio returns null when cancelled. run_audio and run_motion may run at the same time.
  std::shared_ptr<const SampleSource> open_music() const;
  BeatTrackerParams beat_tracker_params() const;
  // The beat that sets a typed tempo's phase: the one marked, else the marked downbeat.
  std::optional<double> marked_beat() const;
  // The music's beats tracked again with the typed-in tempo as a prior (audio clock), or the
  // last beat stage's when its prior was the same; no beats when the tempo is out of the
  // tracker's range, the paper variant is asked for, or the beats' tempo (at the marked beat,
  // else overall) is more than 5 % from it; nothing at all when the music cannot be read again.
  std::optional<GuidedBeats> music_beats_from_tempo(const AudioAnalysis& music,
                                                    const TimeMapping& clocks) const;
  std::shared_ptr<AudioStageResult> run_audio(const ProgressCallback& progress,
                                              const std::atomic<bool>* cancel) const;
  std::shared_ptr<MotionStageResult> run_motion() const;
  std::shared_ptr<OffsetStageResult> run_offset() const;
  std::shared_ptr<BeatStageResult> run_beats() const;
  std::shared_ptr<RuleStageResult> run_rules() const;

  AnalysisInputs inputs_;
  std::uint64_t buffer_serial_ = 0;  // numbers each new `audio` buffer given (its identity)
  Parameters parameters_;
  SpectrogramConsumer spectrogram_consumer_;
  Generation last_generation_ = 0;
  std::shared_ptr<const AudioStageResult> audio_;
  std::shared_ptr<const MotionStageResult> motion_;
  std::shared_ptr<const OffsetStageResult> offset_;  // null until an estimate is asked for
  std::shared_ptr<const BeatStageResult> beats_;
  std::shared_ptr<const RuleStageResult> rules_;
  StageRunCounts runs_;
  int offset_runs_ = 0;
};

}  // namespace kp
