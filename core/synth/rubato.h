#pragma once
// Expressive timing for the harder sets: the beats of a tempo map stretched and squeezed by a
// slowly wandering tempo (two slow waves of random phase) and a ritardando into every phrase
// end, as a folk singer or a solo player takes them.
#include <vector>

#include "synth/synth_random.h"

namespace kp::synth {

// `beats` ascending; `amount` the relative size of the tempo's wandering (0.08: about +-8 %);
// `phrase_beats` the beats of a phrase (its last two intervals lengthen by 1.5 x amount). Keeps
// the first beat and returns the beats that end by `last_s`.
std::vector<double> apply_rubato(const std::vector<double>& beats, double amount, int phrase_beats,
                                 double last_s, RandomSource& random);

}  // namespace kp::synth
