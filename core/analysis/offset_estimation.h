#pragma once
// Finding the music <-> motion time mapping (analysis/time_mapping.h) from the recordings
// themselves: where a dancer's stops line up with the music. The stops are the peaks of the stop
// pulse (analysis/motion_tempo.h) on the motion clock, each placed at the mean over its hands, feet
// and CoM of the middle of each one's stop (between where sqrt(speed) on the way in and on the
// way out reaches zero); the music is its onset function D(t) and its beats on the audio clock.
//
// 1. Coarse: the recording is cut into windows of about 40 s; in each, the stops' pulse is
//    cross-correlated with a smoothed D(t) over every offset in the range (5 ms steps). An offset
//    and drift score the sum of the windows' correlations at the offset each window sees
//    (offset + drift * its time), so a drift of 500 ppm over an hour (1.8 s) costs nothing more.
// 2. Fine: the stops near a music beat under the best mapping pull it onto the beats by a line
//    fit of (beat - mapped stop) against time, each stop weighted by how likely it is to be on
//    its beat (a mixture of a normal spread and stops that are not on beats, by
//    expectation-maximisation), which gives the offset and the drift to a millisecond or two
//    over a long recording.
//
// A dancer who stops on beats at a steady tempo fits nearly as well one beat early or late: the
// best candidate away from the winner by at least a quarter of a beat is reported with its
// support, and the confidence says how clearly the winner beats it.
#include <vector>

#include "analysis/offset_estimate.h"
#include "analysis/part_candidates.h"
#include "audio/audio_analysis.h"
#include "motion/speed_curves.h"

namespace kp {

// `music`: its onset function and beats (audio clock). `speeds` and `scale`: the motion stage's
// speed curves and reference speeds (motion clock).
OffsetEstimate estimate_offset(const AudioAnalysis& music, const SpeedCurves& speeds,
                               const SpeedScale& scale, const OffsetSearch& search = {});

}  // namespace kp
