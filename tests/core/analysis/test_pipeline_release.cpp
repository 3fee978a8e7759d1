// Each stage publishes an immutable result with a generation number; memory is given back by
// dropping pointers: the decoded music is held only while the audio stage runs (when it comes
// from an AudioSource), the spectrogram's power only while its consumer looks at it.
#include <cmath>

#include <gtest/gtest.h>

#include "analysis/pipeline.h"
#include "common/file_error.h"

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

// A music "file" that counts its openings and remembers the last samples it gave.
struct CountingSource {
  int decodes = 0;
  bool gone = false;
  std::weak_ptr<const SampleSource> last;
  AudioSource source(const std::string& identity = "clicks.wav @1") {
    AudioSource s;
    s.identity = identity;
    s.open = [this] {
      if (gone) throw FileError("clicks.wav", "", "cannot read audio: no such file");
      ++decodes;
      auto samples = buffer_samples(clicks(20.0));
      last = samples;
      return samples;
    };
    return s;
  }
};

TEST(AnalysisPipelineRelease, SpectrogramPowerGoesToItsConsumerAndNoFurther) {
  AnalysisPipeline p;
  int consumed = 0;  // audio stage runs the consumer heard from
  std::vector<float> power;
  int frames = 0, bins = 0;
  p.set_spectrogram_consumer([&](const Spectrogram& s, const PowerChunk& chunk) {
    if (chunk.first == 0) ++consumed, power.clear();
    EXPECT_TRUE(s.power.empty());  // the chunks are all there is
    EXPECT_EQ(std::size_t(chunk.first) * std::size_t(s.bins), power.size());  // in order
    power.insert(power.end(), chunk.power, chunk.power + chunk.count * s.bins);
    frames = s.frames, bins = s.bins;
  });
  AnalysisInputs in;
  in.audio = clicks(20.0);
  p.set_inputs(in);
  p.run();
  ASSERT_EQ(consumed, 1);
  ASSERT_GT(frames, 100);
  ASSERT_EQ(power.size(), std::size_t(frames) * std::size_t(bins));
  ASSERT_NE(p.audio_analysis(), nullptr);
  const Spectrogram& kept = p.audio_analysis()->spectrogram;
  EXPECT_TRUE(kept.power.empty());
  EXPECT_EQ(kept.power.capacity(), 0u);  // really given back, not only cleared
  EXPECT_EQ(kept.frames, frames);
  EXPECT_EQ(kept.bins, bins);
  EXPECT_EQ(p.audio_analysis()->onset.values.size(), std::size_t(frames));
  const BeatTrack beats = p.result().beats;
  ASSERT_GT(beats.times_s.size(), 30u);
  const Generation audio_generation = p.audio_stage()->generation;

  // Moving the clocks re-runs beats and rules from the audio stage's result: the same beats,
  // shifted; the audio stage keeps its generation and the consumer hears nothing.
  in.offset_s = 0.1;
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(p.stage_runs().audio, 1);
  EXPECT_EQ(consumed, 1);
  EXPECT_EQ(p.audio_stage()->generation, audio_generation);
  ASSERT_EQ(p.result().beats.times_s.size(), beats.times_s.size());
  for (std::size_t i = 0; i < beats.times_s.size(); ++i)
    EXPECT_NEAR(p.result().beats.times_s[i], beats.times_s[i] - 0.1, 1e-12);

  // An audio parameter re-runs the audio stage, which computes the power values again.
  Parameters params;
  params.set("beats.min_bpm", 70.0);
  p.set_parameters(params);
  const std::vector<float> first = power;
  p.run();
  EXPECT_EQ(p.stage_runs().audio, 2);
  EXPECT_EQ(consumed, 2);
  EXPECT_EQ(power, first);
  EXPECT_GT(p.audio_stage()->generation, audio_generation);
}

TEST(AnalysisPipelineRelease, WithoutAConsumerNoPowerIsStored) {
  AnalysisInputs in;
  in.audio = clicks(20.0);
  AnalysisPipeline p;
  p.set_inputs(in);
  p.run();
  ASSERT_NE(p.audio_analysis(), nullptr);
  EXPECT_EQ(p.audio_analysis()->spectrogram.bins, 1);  // its shape in time, one bin
  EXPECT_TRUE(p.audio_analysis()->spectrogram.power.empty());
  // The beats do not depend on what is kept for drawing.
  AnalysisPipeline drawn;
  drawn.set_spectrogram_consumer([](const Spectrogram&, const PowerChunk&) {});
  drawn.set_inputs(in);
  drawn.run();
  EXPECT_EQ(drawn.result().beats.times_s, p.result().beats.times_s);
}

TEST(AnalysisPipelineRelease, MusicFromASourceIsDecodedOnlyWhenItsStageRuns) {
  CountingSource music;
  AnalysisPipeline p;
  AnalysisInputs in;
  in.audio_source = music.source();
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(music.decodes, 1);
  EXPECT_TRUE(music.last.expired());  // nobody holds the music (or its file) any more
  const BeatTrack beats = p.result().beats;
  ASSERT_GT(beats.times_s.size(), 30u);

  // The same music (same identity): moving the clocks re-runs beats and rules only.
  in.offset_s = 0.2;
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(music.decodes, 1);
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 1, 2, 2}));
  ASSERT_EQ(p.result().beats.times_s.size(), beats.times_s.size());
  EXPECT_NEAR(p.result().beats.times_s.front(), beats.times_s.front() - 0.2, 1e-12);

  // A typed tempo without motion spans the music, whose length was kept. The beat stage reads the
  // music again to track it with the tempo as a prior (100 on these clicks at 120 is none of
  // their levels: the typed grid stays).
  in.tempo_bpm = 100.0;
  in.first_beat_s = 0.0;
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(music.decodes, 2);
  EXPECT_TRUE(music.last.expired());
  ASSERT_GT(p.result().beats.times_s.size(), 2u);
  EXPECT_NEAR(p.result().beats.times_s.back(), 20.0 - 0.2, 0.6 + 1e-9);  // within one beat

  // The offset moved with the marked beat moving along (as the application moves it): the same
  // prior on the music's clock, so the music is not read again; nor for a rule threshold.
  in.offset_s = 0.25;
  in.first_beat_s = -0.05;
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(music.decodes, 2);
  EXPECT_NEAR(p.result().beats.times_s.back(), 20.0 - 0.25, 0.6 + 1e-9);
  in.offset_s = 0.2;
  in.first_beat_s = 0.0;
  p.set_inputs(in);

  // The file gone: the clocks still move (the typed grid, without reading the music again).
  music.gone = true;
  in.offset_s = 0.3;
  p.set_inputs(in);
  EXPECT_NO_THROW(p.run());
  EXPECT_NEAR(p.result().beats.times_s.back(), 20.0 - 0.3, 0.6 + 1e-9);
  // An audio parameter needs the samples: one clear error naming the file and the published
  // results as they were.
  const auto audio_before = p.audio_stage();
  const auto result_before = p.rule_stage();
  Parameters params;
  params.set("beats.min_bpm", 70.0);
  p.set_parameters(params);
  try {
    p.run();
    ADD_FAILURE() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), "clicks.wav");
  }
  EXPECT_EQ(p.audio_stage(), audio_before);
  EXPECT_EQ(p.rule_stage(), result_before);
  // The file back: the audio stage runs.
  music.gone = false;
  in.tempo_bpm.reset();
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(music.decodes, 3);
  EXPECT_EQ(p.stage_runs().audio, 2);
  EXPECT_EQ(p.result().beats.times_s.size(), beats.times_s.size());

  // Other music (a new identity) is decoded.
  in.audio_source = music.source("clicks.wav @2");
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(music.decodes, 4);
}

TEST(AnalysisPipelineRelease, APublishedResultNeverChangesAndLivesWhileHeld) {
  AnalysisInputs in;
  in.audio = clicks(20.0);
  AnalysisPipeline p;
  p.set_inputs(in);
  p.run();
  const std::shared_ptr<const RuleStageResult> first = p.rule_stage();
  const std::vector<double> beats = first->result->beats.times_s;
  const Generation g = first->generation;
  std::weak_ptr<const AudioStageResult> audio = p.audio_stage();

  in.offset_s = 0.3;
  p.set_inputs(in);
  p.run();
  EXPECT_GT(p.rule_stage()->generation, g);
  EXPECT_EQ(first->result->beats.times_s, beats);  // the one held is as it was
  EXPECT_EQ(first->generation, g);
  EXPECT_EQ(p.rule_stage()->beats, p.beat_stage()->generation);  // records what made it
  EXPECT_EQ(p.beat_stage()->audio, p.audio_stage()->generation);

  // A new buffer is new music, even with the same samples.
  in.audio = clicks(20.0);
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(p.stage_runs().audio, 2);
  EXPECT_TRUE(audio.expired());  // the pipeline dropped the old result: its memory is free
}

}  // namespace
}  // namespace kp
