#pragma once
// Where a dragged beat line lands. A master corrects a beat to where the music's attack is, so
// the strongest onset peak (a local maximum of D(t)) within the pointer's reach wins; otherwise
// the beat lands on the nearest analysis frame, the resolution the beats were found at (the
// onset function's frames with music, the motion frames without). Shift moves freely.
#include "analysis/time_mapping.h"
#include "audio/audio_analysis.h"

namespace kp::ui {

enum class BeatSnapKind { None, OnsetPeak, Frame };

struct BeatSnapTarget {
  double time_s = 0.0;  // motion clock
  BeatSnapKind kind = BeatSnapKind::None;
};

struct BeatSnapGrid {
  const OnsetFunction* onset = nullptr;  // null or empty without music
  TimeMapping clocks;                    // motion clock -> audio clock (the onsets' clock)
  float onset_peak = 0.0f;               // the largest value of D (peaks below a tenth are noise)
  double motion_rate = 0.0;              // motion frames per second (0: unknown)
  double motion_start_s = 0.0;
};

// The largest value of the onset function, for BeatSnapGrid::onset_peak.
float largest_onset(const OnsetFunction& onset);

// time_s: where the pointer puts the beat; tolerance_s: the grab distance in seconds.
BeatSnapTarget snap_beat(const BeatSnapGrid& grid, double time_s, double tolerance_s,
                         bool free_move);

}  // namespace kp::ui
