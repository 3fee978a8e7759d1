#pragma once
// A dancer who rarely stops (the harder sets, bench/README.md "Harder sets"): the hands, the
// pelvis and the feet move all the time, the body bounces down on every beat, a step lands on
// every beat, and the whole body comes to rest only at the end of each phrase. Between phrase
// ends the motion is a chain of primitives of a few beats each; at the beat where one primitive
// gives way to the next, every part slows down (to a fraction of its speed) without stopping.
// The truth's key poses are those boundaries and the phrase-end stops.
#include <vector>

#include "synth/choreography.h"

namespace kp::synth {

// Plans such a dance on `beats` (audio clock). Uses settings.phrase_min_beats..phrase_max_beats
// for the primitives' lengths, settings.stop_every_beats for the phrases, settings.bounce_m,
// settings.dip_min/dip_max for how far each part slows at a boundary, jitter_s for each part's
// timing error, hold_max_s (at least 0.2 s) for the stops. Deterministic for a random source.
Choreography plan_continuous_dance(const std::vector<double>& beats, double duration_s,
                                   const DanceSettings& settings, const SkeletonRig& rig,
                                   RandomSource& random);

}  // namespace kp::synth
