#pragma once
// A rhythm for a capture without music (docs/method.md "No music"): read from the motion itself, or
// from a tempo the user typed in. Times are seconds on the motion clock.
#include <optional>

#include "analysis/body_pulses.h"
#include "analysis/part_candidates.h"
#include "audio/audio_analysis.h"
#include "motion/speed_curves.h"

namespace kp {

// How still the body is at each moment, sampled at about 100 Hz (motion_tempo.h): the sum over
// the hands, feet and CoM of (1 - v / (half the part's reference speed))², clipped at 0. It peaks
// where parts stop, so its period is the dance's pulse and its peaks are the stops (not the
// decelerations before them).
struct StillnessCurve {
  double rate = 0.0;          // samples per second
  double first_time_s = 0.0;  // time of sample 0
  std::vector<float> values;
};
StillnessCurve stillness_curve(const SpeedCurves& speeds, const SpeedScale& scale);

// Beats read from the stops: a local tempo from a tempogram of the stop pulse scored by a comb
// that knows a dancer stops on some beats only (motion_tempo.h), then the beats by dynamic
// programming over that tempo (dp_beat_frames, as the music's default tracker), each on its stop's
// peak. Follows a changing tempo. Empty when the motion shows no periodicity within
// [min_bpm, max_bpm]. The body's other pulses (body_pulses.h), when given, add to the stops' in
// proportion to how periodic they are (body_pulse_weight): a steady bounce or step carries the
// tempo and the beats through a dance that seldom stops.
BeatTrack beats_from_motion(const SpeedCurves& speeds, const SpeedScale& scale, double min_bpm,
                            double max_bpm, const std::vector<BodyPulse>& body = {});

// A typed-in tempo: beats every 60/bpm s over [start_s, end_s]. The phase is first_beat_s when
// given, else the phase at which the stillness curve (when given) is highest, else start_s.
// std::invalid_argument when that would be more than kMaxTypedBeats beats.
inline constexpr double kMaxTypedBeats = 1e7;
BeatTrack beats_from_tempo(double bpm, std::optional<double> first_beat_s, double start_s,
                           double end_s, const StillnessCurve* stillness = nullptr);

}  // namespace kp
