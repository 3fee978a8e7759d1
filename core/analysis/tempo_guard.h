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

}  // namespace kp
