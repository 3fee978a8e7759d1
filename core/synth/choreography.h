#pragma once
// The dance a synthetic performer executes: key poses on chosen beats, the movement between them
// (arm swings, weight shifts, steps, turns, walks), and the truth of what happens at every beat.
// Every hand, foot and the pelvis moves in minimum-jerk strokes (synth/minimum_jerk.h) that end
// in a stop at a key pose; the stop of each part strays from the beat by its own timing error.
// Time here is the audio clock (the beats' clock); the performance converts to the motion clock.
#include <array>
#include <string>
#include <vector>

#include "synth/minimum_jerk.h"
#include "synth/skeleton_rig.h"
#include "synth/synth_random.h"

namespace kp::synth {

struct DanceSettings {
  double jitter_s = 0.012;  // s.d. of each part's stop time about its beat (truncated 2.5 s.d.)
  double sloppy_probability = 0.1;  // chance that one arm keeps moving through a key pose
  int decoys = -1;                  // walking moments that look like key poses; -1 = one per 15 s
  double hold_max_s = 0.12;         // each key pose is held still for U(0, hold_max) about its beat
  double pause_probability = 0.3;   // chance per segment that one hand pauses on an off-beat
  int phrase_min_beats = 2;         // beats from one key pose to the next (walks take 4)
  int phrase_max_beats = 4;
  // A dancer who rarely stops (synth/continuous_dance.h) instead of one who stops at every key
  // pose; the fields below are for that dancer only.
  bool continuous = false;
  int stop_every_beats = 8;  // a phrase: the whole body stops at its end
  double bounce_m = 0.03;    // the pelvis dips by this much on every beat
  double dip_min = 0.15;     // at a boundary each part slows to this fraction of its mean speed
  double dip_max = 0.35;     // ... drawn up to this
};

// The candidate groups of the method's rule: "left_hand", "right_hand", "feet", "com".
struct TruthKeyPose {
  double time_s = 0.0;  // the beat it belongs to
  int beat_index = 0;
  std::vector<std::string> parts;  // groups that stop (or stay still) there
  // Centre of each group's stop, in the order of `parts` (a still group: the beat itself).
  std::vector<double> part_times_s;
  std::string sloppy_part;  // the hand that keeps moving, or ""
  double hold_s = 0.0;
};

struct TruthDecoy {
  double time_s = 0.0;
  int beat_index = 0;
  std::vector<std::string> still_parts;  // "left_hand", "right_hand", "feet"
};

enum class SegmentKind { Pickup, Arms, Step, Walk };
const char* segment_kind_key(SegmentKind kind);  // "pickup", "arms", "step", "walk"

struct DanceSegment {
  SegmentKind kind = SegmentKind::Arms;
  int first_beat = 0, last_beat = 0;  // beat indices of the key poses it joins
  double start_s = 0.0, end_s = 0.0;
};

struct Choreography {
  Trajectory pelvis;                       // world
  Trajectory bounce;                       // added to the pelvis (continuous dancer)
  Trajectory heading;                      // x = heading in radians
  std::array<Trajectory, 2> wrist;         // body frame, relative to the Hips joint
  std::array<Trajectory, 2> ankle;         // world
  std::array<Trajectory, 2> foot_heading;  // x = radians
  std::vector<TruthKeyPose> key_poses;
  std::vector<TruthDecoy> decoys;
  std::vector<DanceSegment> segments;

  RigPose pose_at(double t) const;
};

// Plans a dance on `beats` (ascending, audio clock). Deterministic for a given random source.
Choreography plan_choreography(const std::vector<double>& beats, double duration_s,
                               const DanceSettings& settings, const SkeletonRig& rig,
                               RandomSource& random);

}  // namespace kp::synth
