#pragma once
// Everything one analysis request needs, by value, so the worker thread owns its own copy: the
// files (loaded in the worker, never on the UI thread), the clocks' offset and the parameters.
#include <optional>

#include <QString>

#include "analysis/analysis_result.h"
#include "analysis/parameters.h"
#include "motion/body_mapping.h"
#include "motion/motion_file.h"

namespace kp::ui {

struct AnalysisJob {
  QString audio_path;                // empty: no music
  QString motion_path;               // empty: no motion
  MotionLoadOptions motion_options;  // the import dialog's answers (up axis, units, rate)
  // The user's body mapping (the mapping dialog); none: the name tables' automatic one.
  std::optional<BodyMapping> body_mapping;
  // The clocks (analysis/time_mapping.h): audio time = offset + motion time * (1 + drift).
  double offset_s = 0.0;
  double drift_ppm = 0.0;
  // Also estimate the clocks from the stops and the music (Analysis > Estimate offset): the
  // result's offset_estimate; the analysis itself still uses the clocks above.
  bool estimate_offset = false;
  Method method = Method::Music;
  std::optional<double> tempo_bpm;
  std::optional<double> first_beat_s;
  std::optional<double> downbeat_s;
  Parameters parameters;

  TimeMapping clocks() const { return {offset_s, drift_ppm}; }
  bool empty() const { return audio_path.isEmpty() && motion_path.isEmpty(); }
};

}  // namespace kp::ui
