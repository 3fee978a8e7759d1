#pragma once
// Key poses of a dance that rarely stops (the `continuous` preset): a primitive boundary where
// the whole body slows down on a beat without coming to rest. The whole body's speed is the sum
// of the hands' and the centre of mass's speeds, each in units of its own reference speed (feet
// step on every beat in such dances, so they would mark every beat); a beat has a dip when that
// sum's lowest value within the beat's window is at most `depth` times the highest value on
// either side of it (within one local beat period).
#include <cstdint>
#include <vector>

#include "analysis/part_candidates.h"
#include "audio/audio_analysis.h"
#include "motion/speed_curves.h"

namespace kp {

// Sum over both hands and the CoM of speed / reference, one value per frame (0 where a curve is
// invalid).
std::vector<float> whole_body_speed(const SpeedCurves& speeds, const SpeedScale& scale);

// dip[i] = 1 when beat i has a dip (see above); half_windows[i] is beat i's window.
std::vector<uint8_t> beats_with_body_dip(const std::vector<float>& body, const SpeedCurves& speeds,
                                         const BeatTrack& beats,
                                         const std::vector<double>& half_windows, double depth);

}  // namespace kp
