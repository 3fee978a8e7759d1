#pragma once
// A synthetic performance written to a temporary folder for the UI tests: music, motion (C3D)
// and the truth the synthesizer knows (tempo, beats, key poses), so tests check real answers.
#include <QDir>
#include <QString>
#include <QTemporaryDir>

#include "synth/performance_synth.h"

struct SyntheticPerformance {
  QTemporaryDir dir;
  kp::synth::Performance truth;
  QString music, motion;

  explicit SyntheticPerformance(double duration_s = 20.0, double bpm = 100.0,
                                std::uint64_t seed = 3)
      : SyntheticPerformance(settings(duration_s, bpm, seed)) {}

  explicit SyntheticPerformance(const kp::synth::SynthSettings& s) {
    truth = kp::synth::synthesize_performance(s);
    const auto files =
        kp::synth::write_performance(truth, dir.path().toStdString(), kp::synth::MotionFormat::C3d);
    music = QString::fromStdString(files.music);
    motion = QString::fromStdString(files.c3d);
  }

  static kp::synth::SynthSettings settings(double duration_s, double bpm, std::uint64_t seed) {
    kp::synth::SynthSettings s;
    s.seed = seed;
    s.duration_s = duration_s;
    s.bpm = bpm;
    return s;
  }
};
