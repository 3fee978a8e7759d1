#pragma once
// The periodicities of a dancer's body besides its stops (docs/method.md "No music"): the
// vertical bounce of the centre of mass and the steps of the feet. Real dancers (a tango, a
// cha-cha) move all the time and stop seldom, so their stops alone give a sparse, irregular pulse;
// the body's lowest points (the CoM at the bottom of its bounce, the feet down) recur on the beat.
#include <vector>

#include "motion/motion_processing.h"

namespace kp {

// Which periodicity a pulse or a tempo candidate comes from.
enum class BodyRhythm : int { Bounce = 0, Steps };
inline constexpr int kBodyRhythmCount = 2;

struct BodyPulse {
  BodyRhythm rhythm = BodyRhythm::Bounce;
  // The low points as a pulse on the stillness curve's samples (stillness_curve: the same block
  // length, rate and first time): the height below its mean over ±half a second, half-wave
  // rectified, at unit RMS.
  std::vector<float> values;
  // How periodic the height is: the largest normalised autocorrelation at a lag from one beat of
  // the fastest tempo to two beats of the slowest (at most 4 s). A body that only sways drifts
  // and scores low; a steady bounce scores 0.6-0.8 (the MoCap Toolbox dances).
  double periodicity = 0.0;
  // The tempo of its fundamental: the shortest lag with nearly the largest autocorrelation (0 when
  // none is in the range).
  double bpm = 0.0;
};

// What a body pulse is called in the analysis JSON's tempo_candidates ("bounce", "steps").
const char* body_rhythm_key(BodyRhythm rhythm);

// The bounce (the CoM's height) and the steps (the sum of both feet's heights: lowest when both
// are down), for the processed motion's frames grouped as stillness_curve groups them. A pulse is
// left out when the body has no such points, or is in a gap for more than a tenth of the time.
std::vector<BodyPulse> body_pulses(const ProcessedMotion& motion, double min_bpm, double max_bpm);

// How much a pulse of the given periodicity adds to the stop pulse in the rhythm read from the
// motion: nothing below kMinPeriodicity, fully from kFullPeriodicity.
double body_pulse_weight(double periodicity);

}  // namespace kp
