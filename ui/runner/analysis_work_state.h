#pragma once
// The worker thread's side of AnalysisRunner: the pipeline, whose stages publish immutable
// results with generation numbers, and the display data built from them (the spectrogram's
// pyramid, the timeline's curves), each remembered with the generation it was built from, so a
// threshold change rebuilds none of them and copies neither the spectrogram nor the speed
// curves. Nothing here decides what is stale besides those generations. Worker thread only.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "analysis/pipeline.h"
#include "analysis_snapshot.h"
#include "runner/analysis_job.h"
#include "runner/input_files.h"

namespace kp::ui {

class AnalysisWorkState {
public:
  // Returns null when `cancel` was set before the job finished. Throws FileError for unreadable
  // files and std::exception for any other failure.
  std::shared_ptr<const AnalysisSnapshot> run(const AnalysisJob& job, int generation,
                                              const std::function<void(double)>& progress,
                                              const std::atomic<bool>* cancel);

private:
  // Display data and the generation of the stage result it was built from.
  template <class T>
  struct Built {
    std::shared_ptr<const T> value;
    Generation from = 0;
  };

  AudioSource audio_source(const QString& path) const;

  // The body for a clip and mapping, kept while both stay the same (a new body would make the
  // pipeline run its motion stage again).
  void updateBody(const std::shared_ptr<const MotionClip>& clip,
                  const std::optional<BodyMapping>& mapping);

  InputFiles files_;
  AnalysisPipeline pipeline_;
  std::shared_ptr<const MotionClip> body_clip_;
  std::optional<BodyMapping> body_mapping_;
  std::shared_ptr<const BodyModel> body_;
  std::string body_problem_;
  Built<SpectrogramPyramid> pyramid_;  // from the audio stage
  Built<SpeedPlotData> speed_plot_;    // from the motion stage
  Built<OnsetPlotData> onset_plot_;    // from the audio stage, at onset_plot_.value->clocks
};

}  // namespace kp::ui
