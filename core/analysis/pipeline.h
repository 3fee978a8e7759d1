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
#include "audio/audio_analysis.h"
#include "audio/audio_buffer.h"
#include "motion/motion_clip.h"
#include "motion/speed_curves.h"

namespace kp {

struct AnalysisInputs {
  std::shared_ptr<const AudioBuffer> audio;   // may be null (motion-only)
  std::shared_ptr<const MotionClip> motion;   // may be null (beats only)
  double offset_s = 0.0;                      // audio time = motion time + offset
  Method method = Method::Music;
  std::optional<double> tempo_bpm;            // typed-in tempo when there is no music
  std::optional<double> first_beat_s;         // with tempo_bpm, motion clock
};

// The pure entry point: everything from scratch.
AnalysisResult analyze(const AnalysisInputs& inputs, const Parameters& parameters,
                       const ProgressCallback& progress = {},
                       const std::atomic<bool>* cancel = nullptr);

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
  const AnalysisResult& result() const { return result_; }

private:
  AnalysisInputs inputs_;
  Parameters parameters_;
  std::optional<AudioAnalysis> audio_;
  std::optional<SpeedCurves> speeds_;
  AnalysisResult result_;
  bool audio_stale_ = true, motion_stale_ = true, rules_stale_ = true;
};

}  // namespace kp
