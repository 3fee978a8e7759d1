#pragma once
// Guard against a beat tracker locked to half the tempo (docs/method.md: guard against
// half/double tempo). Measured on the synthetic sets: at fast tempi (> ~120 BPM) the music's
// beats sometimes come out at half the tempo, and every key pose on an odd beat is then lost.
// The motion tells: if the key pose rule finds about as many key poses halfway between the beats
// as on them, the dancer is stopping on beats the tracker skipped, and the grid is doubled.
#include "analysis/parameters.h"
#include "analysis/part_candidates.h"
#include "audio/audio_analysis.h"
#include "motion/speed_curves.h"

namespace kp {

// Returns `beats` with a beat inserted halfway between each pair when the rule (with all three
// limbs required) finds at least a quarter as many key poses (and at least three) on those
// midpoints as on the beats themselves, both judged with windows of the doubled tempo; otherwise
// returns `beats` unchanged.
// `doubled` (when given) says which happened.
BeatTrack guard_half_tempo(const SpeedCurves& speeds, const SpeedScale& scale,
                           const BeatTrack& beats, const Parameters& parameters,
                           bool* doubled = nullptr);

// How strongly the music sounds halfway between its beats against on them: the median over the
// beats with sound of the onset function's peak (within 50 ms) at each midpoint, over the median
// peak at the beats (`beats_s` on the onset function's clock). A tracker at half the tempo has
// the skipped beats' onsets at its midpoints (about 1); the music's own off-beats are weaker.
double midpoint_onset_ratio(const OnsetFunction& onset, const std::vector<double>& beats_s);

// Below this midpoint_onset_ratio the music's beats are not doubled by the guard. The demo's
// music (`keypose synth --demo`) is at 0.075, the harder generated sets'
// pieces at 0 to 5.8 (off-beats louder than beats); none of the benchmark sets doubles a music
// grid at the right clocks either way (bench/README.md, "Half-tempo guard").
inline constexpr double kSkippedBeatOnsetRatio = 0.3;

}  // namespace kp
