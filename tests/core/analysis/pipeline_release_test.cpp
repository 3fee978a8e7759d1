// Releasing the spectrogram's power values or the decoded audio after a run frees them, changes
// nothing the later stages compute, and a new run of the audio stage needs or brings them back.
#include <cmath>

#include <gtest/gtest.h>

#include "analysis/pipeline.h"

namespace kp {
namespace {

// A click (a short decaying noise burst) every half second: 120 BPM.
std::shared_ptr<const AudioBuffer> clicks(double duration_s) {
  auto a = std::make_shared<AudioBuffer>();
  a->sample_rate = 22050;
  a->source_channels = 1;
  a->samples.assign(std::size_t(duration_s * a->sample_rate), 0.0f);
  unsigned state = 777;
  for (double t = 0.25; t < duration_s; t += 0.5) {
    const auto start = std::size_t(t * a->sample_rate);
    for (std::size_t i = 0; i < 400 && start + i < a->samples.size(); ++i) {
      state = state * 1664525u + 1013904223u;
      a->samples[start + i] =
          0.8f * (float(state >> 8) / float(1 << 24) * 2.0f - 1.0f) * std::exp(-float(i) / 80.0f);
    }
  }
  return a;
}

TEST(AnalysisPipelineRelease, SpectrogramPowerGoesAndComesBackWithTheAudioStage) {
  AnalysisPipeline p;
  AnalysisInputs in;
  in.audio = clicks(20.0);
  p.set_inputs(in);
  p.run();
  ASSERT_NE(p.audio_analysis(), nullptr);
  const Spectrogram shape = p.audio_analysis()->spectrogram;
  ASSERT_GT(shape.frames, 100);
  ASSERT_EQ(shape.power.size(), std::size_t(shape.frames) * std::size_t(shape.bins));
  const BeatTrack beats = p.result().beats;
  ASSERT_GT(beats.times_s.size(), 30u);

  p.release_spectrogram_power();
  const Spectrogram& released = p.audio_analysis()->spectrogram;
  EXPECT_TRUE(released.power.empty());
  EXPECT_EQ(released.power.capacity(), 0u);  // really given back, not only cleared
  EXPECT_EQ(released.frames, shape.frames);
  EXPECT_EQ(released.bins, shape.bins);
  EXPECT_EQ(p.audio_analysis()->onset.values.size(), std::size_t(shape.frames));

  // Moving the clocks re-runs beats and rules from what was kept: the same beats, shifted.
  in.offset_s = 0.1;
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(p.stage_runs().audio, 1);
  ASSERT_EQ(p.result().beats.times_s.size(), beats.times_s.size());
  for (std::size_t i = 0; i < beats.times_s.size(); ++i)
    EXPECT_NEAR(p.result().beats.times_s[i], beats.times_s[i] - 0.1, 1e-12);

  // An audio parameter re-runs the audio stage, which computes the power values again.
  Parameters params;
  params.set("beats.min_bpm", 70.0);
  p.set_parameters(params);
  p.run();
  EXPECT_EQ(p.stage_runs().audio, 2);
  EXPECT_EQ(p.audio_analysis()->spectrogram.power, shape.power);
}

TEST(AnalysisPipelineRelease, ReleasedAudioKeepsItsStageOutputsUntilAnAudioParameterChanges) {
  AnalysisPipeline p;
  AnalysisInputs in;
  in.audio = clicks(20.0);
  const std::weak_ptr<const AudioBuffer> samples = in.audio;
  p.set_inputs(in);
  p.run();
  const BeatTrack beats = p.result().beats;
  ASSERT_GT(beats.times_s.size(), 30u);

  p.release_audio();
  in.audio.reset();
  EXPECT_TRUE(samples.expired());  // nobody holds the decoded samples any more

  // The same music, not at hand: moving the clocks re-runs beats and rules only.
  AnalysisInputs same;
  same.same_audio_as_before = true;
  same.offset_s = 0.2;
  p.set_inputs(same);
  p.run();
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 1, 2, 2}));
  ASSERT_EQ(p.result().beats.times_s.size(), beats.times_s.size());
  EXPECT_NEAR(p.result().beats.times_s.front(), beats.times_s.front() - 0.2, 1e-12);

  // A typed tempo without motion spans the music, whose length was kept.
  same.tempo_bpm = 100.0;
  same.first_beat_s = 0.0;
  p.set_inputs(same);
  p.run();
  ASSERT_GT(p.result().beats.times_s.size(), 2u);
  EXPECT_NEAR(p.result().beats.times_s.back(), 20.0 - 0.2, 0.6 + 1e-9);  // within one beat

  // An audio parameter needs the samples: without them, one clear error and nothing half done.
  Parameters params;
  params.set("beats.min_bpm", 70.0);
  p.set_parameters(params);
  EXPECT_THROW(p.run(), std::logic_error);
  // Given again, the audio stage runs.
  same.same_audio_as_before = false;
  same.tempo_bpm.reset();
  same.audio = clicks(20.0);
  p.set_inputs(same);
  p.run();
  EXPECT_EQ(p.stage_runs().audio, 2);
  EXPECT_EQ(p.result().beats.times_s.size(), beats.times_s.size());

  // Saying "the same music" without any before is a caller's mistake.
  AnalysisPipeline fresh;
  AnalysisInputs nothing_before;
  nothing_before.same_audio_as_before = true;
  EXPECT_THROW(fresh.set_inputs(nothing_before), std::invalid_argument);
}

}  // namespace
}  // namespace kp
