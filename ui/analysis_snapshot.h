#pragma once
// One finished analysis as the views see it: immutable, shared between threads by pointer, so a
// newer analysis replaces the whole snapshot and no view ever sees half of one. Its parts are the
// pipeline's stage results themselves (analysis/stage_results.h) or display data built from them,
// shared, never copied; a view that caches what it drew from a part compares that part's
// generation (equal generations: the very same result).
#include <memory>

#include "analysis/analysis_result.h"
#include "analysis/stage_results.h"
#include "audio/audio_analysis.h"
#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "motion/motion_file.h"
#include "motion/motion_processing.h"
#include "motion/speed_curves.h"
#include "runner/plot_curves.h"
#include "runner/spectrogram_pyramid.h"

namespace kp::ui {

struct AnalysisSnapshot {
  // Null without music. Its spectrogram keeps its shape (frames, bins, rates) but not its power
  // values, which would double the memory of a long piece: the views draw `spectrogram` instead.
  // `spectrogram` and `onset_plot` were built from this audio stage result.
  std::shared_ptr<const AudioAnalysis> audio;
  std::shared_ptr<const SpectrogramPyramid> spectrogram;  // null without music
  std::shared_ptr<const MotionClip> motion;               // the clip as loaded; null without motion
  std::shared_ptr<const MotionFileInfo> motion_info;  // what the motion file stated; null without
  // The body the motion was analysed with; null when no speed curve could be measured (the
  // markers are then shown raw and `body_problem` says which landmarks are missing).
  std::shared_ptr<const BodyModel> body;
  std::string body_problem;
  std::shared_ptr<const SpeedCurves> speeds;  // null without motion
  // The whole processed motion (the structure's primitives are sampled from it); null without.
  std::shared_ptr<const ProcessedMotion> processed;
  // The long curves ready for the timeline's graphs (built in the worker; see plot_curves.h).
  std::shared_ptr<const SpeedPlotData> speed_plot;  // null without motion
  std::shared_ptr<const OnsetPlotData> onset_plot;  // null without music
  std::shared_ptr<const AnalysisResult> result;     // always set once any analysis finished
  double duration_s = 0.0;  // motion clock: the longer of the music and the motion
  int generation = 0;       // which request produced it (AnalysisRunner counts them)
  // The generations of the stage results it holds: the audio stage's (`audio`, `spectrogram`,
  // `onset_plot`; also set without music), the motion stage's (`speeds`, `speed_plot`) and the
  // rule stage's (`result`).
  Generation audio_generation = 0, motion_generation = 0, result_generation = 0;
};

}  // namespace kp::ui
