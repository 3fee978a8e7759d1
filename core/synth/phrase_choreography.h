#pragma once
// A choreography built from repeated phrases, so that the dance's structure is known: a small
// library of phrases, each a few movements (primitives) from a home pose back to it, danced
// several times in a random order, some repeats mirrored (left and right swapped). Every
// repetition of a movement is the same movement in the body frame, wherever the dancer stands and
// whichever way she faces (phrases step and turn), at whatever the tempo is there; only the
// timing jitter of each stop and the holds differ, as they do when a person repeats a movement.
// The truth labels each primitive (the span between two consecutive key poses) with its class
// and whether it is danced mirrored.
#include <string>
#include <vector>

#include "synth/choreography.h"

namespace kp::synth {

struct PhraseSettings {
  int phrase_count = 3;              // distinct phrases in the choreography
  int moves_min = 2, moves_max = 3;  // primitives per phrase
  double mirror_probability = 0.35;  // chance that a repeat (never a first time) is mirrored
};

// One true primitive: the movement from one key pose to the next.
struct TruthPrimitive {
  double start_s = 0.0, end_s = 0.0;  // the beats of its two key poses (audio clock)
  int first_beat = 0, last_beat = 0;
  std::string label;      // its movement class: "A", "B", ... in order of first appearance
  bool mirrored = false;  // danced with left and right swapped (written "A'")
  int phrase = 0;         // which phrase of the library (0-based), and
  int move = 0;           // which movement of that phrase
};

// Plans a dance of repeated phrases on `beats` (ascending, audio clock); beats between key poses
// come from settings.phrase_min_beats..phrase_max_beats (at least 2). Deterministic for a given
// random source. The choreography has no decoys and no sloppy stops.
Choreography plan_phrase_choreography(const std::vector<double>& beats,
                                      const DanceSettings& settings, const PhraseSettings& phrases,
                                      const SkeletonRig& rig, RandomSource& random,
                                      std::vector<TruthPrimitive>& primitives);

// "A B A' C": the labels in time order, a prime for a mirrored one.
std::string structure_string(const std::vector<TruthPrimitive>& primitives);

}  // namespace kp::synth
