#pragma once
// The harder generated sets (bench/README.md, "Harder sets"), frozen before any tuning on them:
//  - harder music: off-beats louder than the beats (with and without drums), syncopation, swing,
//    3/4, 6/8, a folk voice over a shamisen without drums, and the same with rubato;
//  - continuous dancers: a dancer who moves all the time, bounces and steps on every beat and
//    stops only at phrase ends (synth/continuous_dance.h), over plucked, folk and waltz music;
//  - seldom-stopping dancers: the same dancer at a ballroom couple's tempi (110-140 BPM), stopping
//    once in 32 beats (24 in 3/4), with shallower slow-downs and looser timing, so that the
//    stops alone hardly tell the tempo and the bounce and the steps must.
// Each list is a pure function of (count, first seed, duration). Held-out seeds (never looked at
// while tuning): music from kHarderMusicHeldOutSeed, dancers from kContinuousHeldOutSeed and
// kSeldomStopHeldOutSeed. The
// development seeds for tuning are the *DevSeed ones.
#include <cstdint>
#include <vector>

#include "synth/performance_synth.h"

namespace kp::synth {

inline constexpr uint64_t kHarderMusicHeldOutSeed = 20000;
inline constexpr uint64_t kHarderMusicDevSeed = 21000;
inline constexpr uint64_t kContinuousHeldOutSeed = 22000;
inline constexpr uint64_t kContinuousDevSeed = 23000;
inline constexpr uint64_t kSeldomStopHeldOutSeed = 24000;
inline constexpr uint64_t kSeldomStopDevSeed = 25000;

// Kind i % 8 of the harder music set, for reports: "loud off-beats", "loud off-beats, no drums",
// "syncopated", "swing", "3/4", "6/8, no drums", "folk voice", "folk voice, rubato".
const char* harder_music_kind(int index);

std::vector<SynthSettings> harder_music_set(int count,
                                            uint64_t first_seed = kHarderMusicHeldOutSeed,
                                            double duration_s = 45.0);
std::vector<SynthSettings> continuous_dance_set(int count,
                                                uint64_t first_seed = kContinuousHeldOutSeed,
                                                double duration_s = 45.0);
std::vector<SynthSettings> seldom_stopping_set(int count,
                                               uint64_t first_seed = kSeldomStopHeldOutSeed,
                                               double duration_s = 45.0);

}  // namespace kp::synth
