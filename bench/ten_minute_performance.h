#pragma once
// The 10-minute performance the interactive benchmarks share (bench_tuning, bench_timeline_drag;
// bench_ui makes the same one with `keypose synth --seed 11 --duration 600`): 600 s at 100 BPM,
// 44.1 kHz WAV and a 120 fps 39-marker C3D, written into `dir`.
#include <filesystem>

#include "synth/performance_synth.h"

inline kp::synth::WrittenFiles write_ten_minute_performance(const std::filesystem::path& dir) {
  kp::synth::SynthSettings s;
  s.seed = 11;
  s.duration_s = 600.0;
  s.bpm = 100.0;
  s.fps = 120.0;
  return kp::synth::write_performance(kp::synth::synthesize_performance(s), dir.string(),
                                      kp::synth::MotionFormat::C3d);
}
