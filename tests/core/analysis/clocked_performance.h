#pragma once
// A generated performance whose two clocks differ by a known offset and drift (audio = offset +
// motion * (1 + drift)), its key poses accented in the music and its stops irregular (no
// one-beat ambiguity), at 22.05 kHz to keep the tests quick.
#include <cstdint>

#include "synth/performance_synth.h"

namespace kp::test {

inline synth::Performance clocked_performance(std::uint64_t seed, double bpm, double offset_s,
                                              double drift_ppm, double duration_s = 150.0) {
  synth::SynthSettings s;
  s.seed = seed;
  s.duration_s = duration_s;
  s.bpm = bpm;
  s.offset_s = offset_s;
  s.drift_ppm = drift_ppm;
  s.accent_key_poses = true;
  s.dance.phrase_max_beats = 6;
  s.sample_rate = 22050;
  return synth::synthesize_performance(s);
}

}  // namespace kp::test
