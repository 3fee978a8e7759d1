#pragma once
// The generated sets the structure and comparison benchmarks run on (bench/README.md, "Structure
// and comparison"). Fixed before anything was tuned on them; tuning uses the tuning seeds only.
//  - phrase sets: choreographies of 3-4 repeated phrases of 2-3 movements, some repeats
//    mirrored, 60 s, 80-130 BPM, 100-200 fps, marker noise 0.3-1.0 mm, 2-4 gaps, 15 ms jitter;
//    the "steady" kind at a constant tempo, the "drifting" kind accelerating by 15 %;
//  - comparison pairs: a phrase performance (steady) and the same choreography danced by a
//    second dancer of other proportions (legs x1.08, arms x1.12, torso x1.05) with timing errors
//    of s.d. 30 ms (at most 60 ms) at every key pose.
#include <cstdint>
#include <utility>
#include <vector>

#include "synth/performance_synth.h"

namespace kp::synth {

inline constexpr uint64_t kStructureTuningFirstSeed = 500;     // tune on these
inline constexpr uint64_t kStructureSteadyFirstSeed = 3000;    // held out
inline constexpr uint64_t kStructureDriftingFirstSeed = 3100;  // held out
inline constexpr uint64_t kComparisonFirstSeed = 3200;         // held out
inline constexpr uint64_t kComparisonTuningFirstSeed = 600;    // tune on these

enum class PhraseSetKind { Steady, Drifting };

std::vector<SynthSettings> phrase_set(int count, uint64_t first_seed, PhraseSetKind kind,
                                      double duration_s = 60.0);

// (A, B): the same choreography, music and seed; B is the second dancer.
std::vector<std::pair<SynthSettings, SynthSettings>> comparison_set(int count, uint64_t first_seed,
                                                                    double duration_s = 60.0);

}  // namespace kp::synth
