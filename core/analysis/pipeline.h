#pragma once
// The staged analysis (DESIGN.md "One pure entry point"): audio -> beats; motion -> speeds;
// rules -> key poses. The pipeline caches each stage's output and re-runs only the stages whose
// inputs or parameters changed, so a rule threshold change costs only the rule stage.
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "analysis/analysis_result.h"
#include "analysis/parameters.h"
#include "analysis/part_candidates.h"
#include "audio/audio_analysis.h"
#include "audio/audio_buffer.h"
#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "motion/motion_processing.h"
#include "motion/speed_curves.h"

namespace kp {

struct AnalysisInputs {
  std::shared_ptr<const AudioBuffer> audio;  // may be null (motion-only)
  std::shared_ptr<const MotionClip> motion;  // may be null (beats only)
  std::shared_ptr<const BodyModel> body;     // null: BodyModel::detect(*motion)
  double offset_s = 0.0;                     // audio time = motion time + offset
  Method method = Method::Music;
  std::optional<double> tempo_bpm;     // typed-in tempo when there is no music
  std::optional<double> first_beat_s;  // with tempo_bpm, motion clock
  // A typed-in tempo wins over the music's; without either, the rhythm comes from the motion.
  // With a null `audio`: the music given before is unchanged, though its decoded samples are no
  // longer at hand (see AnalysisPipeline::release_audio). Its stage outputs stay valid; only an
  // audio parameter change needs the samples again, and run() then throws std::logic_error.
  bool same_audio_as_before = false;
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

class AnalysisPipeline {
public:
  void set_inputs(const AnalysisInputs& inputs);
  void set_parameters(const Parameters& parameters);

  // Runs the stale stages and returns the result. Thread-compatible: one thread at a time.
  const AnalysisResult& run(const ProgressCallback& progress = {},
                            const std::atomic<bool>* cancel = nullptr);

  // Stage outputs, available after run() (null when that stage had no input).
  const AudioAnalysis* audio_analysis() const;
  const SpeedCurves* speeds() const;
  const ProcessedMotion* processed_motion() const;
  const AnalysisResult& result() const { return result_; }
  const StageRunCounts& stage_runs() const { return runs_; }

  // Lets go of the decoded audio once the audio stage has used it (106 MB for 10 minutes of
  // 44.1 kHz): no later stage reads the samples. Later inputs say `same_audio_as_before` to keep
  // the audio stage's outputs without them. Does nothing while the audio stage still has to run.
  void release_audio();

  // Frees the spectrogram's power values (29 MB for a 10-minute piece) once the caller has drawn
  // what it wanted from them: no later stage reads them. The spectrogram keeps its shape; the
  // onsets and beats stay; the next run of the audio stage computes them all again.
  void release_spectrogram_power();

private:
  bool run_audio(const ProgressCallback& progress, const std::atomic<bool>* cancel);
  void run_motion();
  void run_beats();

  AnalysisInputs inputs_;
  Parameters parameters_;
  std::optional<AudioAnalysis> audio_;
  std::optional<ProcessedMotion> motion_;
  SpeedScale scale_;
  BeatTrack beats_;  // motion clock
  std::string beat_source_;
  AnalysisResult result_;
  StageRunCounts runs_;
  bool audio_stale_ = true, motion_stale_ = true, beats_stale_ = true, rules_stale_ = true;
  bool audio_given_ = false;       // the inputs have music (its samples may be released)
  double audio_duration_s_ = 0.0;  // of that music, kept when the samples are released
};

}  // namespace kp
