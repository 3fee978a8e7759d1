#pragma once
// The one mapping between the two clocks (docs/export-formats.md, `drift_ppm`): music and motion
// capture are recorded on different devices, so the audio clock is the motion clock shifted by an
// offset and running at a slightly different rate (a drift of up to a few hundred parts per million
// over a long recording):
//   audio time = offset + motion time * (1 + drift_ppm / 1e6).
// The analysis, playback, the timeline and every export convert through this and nothing else.
namespace kp {

// The farthest apart two clocks of one performance are taken to be: the command line's --offset
// and --drift, a batch manifest and a session file all refuse more.
inline constexpr double kMaxOffsetS = 3600.0;
inline constexpr double kMaxDriftPpm = 1000.0;

struct TimeMapping {
  double offset_s = 0.0;   // audio time at motion time 0
  double drift_ppm = 0.0;  // + : the audio clock runs fast against the motion clock

  double rate() const { return 1.0 + drift_ppm * 1e-6; }
  double audio_time(double motion_s) const { return offset_s + motion_s * rate(); }
  double motion_time(double audio_s) const { return (audio_s - offset_s) / rate(); }
  // Audio seconds per motion second is rate(); a motion-clock span maps to an audio-clock span
  // rate() times as long.
  bool operator==(const TimeMapping&) const = default;
};

}  // namespace kp
