#pragma once
// The generated set the measurements run on (bench/README.md, "Synthetic sets"): performances
// spread over 70-140 BPM, 100-200 fps, constant and accelerating tempo, with and without drums,
// with intros, marker noise, gaps, sloppy stops and walking decoys. Seeds start at first_seed;
// the tests use seeds below 1000, so a set from 1000 up is never tuned on.
#include <cstdint>
#include <vector>

#include "synth/performance_synth.h"

namespace kp::synth {

inline constexpr uint64_t kMeasurementFirstSeed = 1000;

std::vector<SynthSettings> measurement_set(int count, uint64_t first_seed = kMeasurementFirstSeed,
                                           double duration_s = 45.0);

}  // namespace kp::synth
