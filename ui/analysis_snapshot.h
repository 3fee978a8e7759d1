#pragma once
// One finished analysis as the views see it: immutable, shared between threads by pointer, so a
// newer analysis replaces the whole snapshot and no view ever sees half of one.
#include <memory>

#include "analysis/analysis_result.h"
#include "audio/audio_analysis.h"
#include "motion/motion_clip.h"
#include "motion/speed_curves.h"

namespace kp::ui {

struct AnalysisSnapshot {
  std::shared_ptr<const AudioAnalysis> audio;    // null without music
  std::shared_ptr<const MotionClip> motion;      // gap-filled, filtered clip; null without motion
  std::shared_ptr<const SpeedCurves> speeds;     // null without motion
  std::shared_ptr<const AnalysisResult> result;  // always set once any analysis finished
};

}  // namespace kp::ui
