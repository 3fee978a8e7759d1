#include "analysis/pipeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "audio/beat_tracker.h"
#include "clocked_performance.h"
#include "core/audio/synthetic_music.h"
#include "eval/beat_metrics.h"
#include "motion/motion_file.h"

#include "shared_data.h"

namespace kp {
namespace {

// CMU 143_35 (Macarena), motion only: /work/shared/data/asf_amc/cmu_dance/SOURCE.md.
std::shared_ptr<const MotionClip> macarena() {
  static const auto clip = std::make_shared<const MotionClip>(
      load_motion(std::string(KP_SHARED_DATA_DIR) + "/asf_amc/cmu_dance/143_35.amc"));
  return clip;
}

// Clicks (short decaying noise bursts) every `period` seconds from `first`.
std::shared_ptr<const AudioBuffer> clicks(double period, double first, double duration) {
  auto a = std::make_shared<AudioBuffer>();
  a->sample_rate = 22050;
  a->source_channels = 1;
  a->samples.assign(std::size_t(duration * a->sample_rate), 0.0f);
  unsigned state = 12345;
  for (double t = first; t < duration; t += period) {
    const auto start = std::size_t(t * a->sample_rate);
    for (std::size_t i = 0; i < 400 && start + i < a->samples.size(); ++i) {
      state = state * 1664525u + 1013904223u;
      const float noise = float(state >> 8) / float(1 << 24) * 2.0f - 1.0f;
      a->samples[start + i] = 0.8f * noise * std::exp(-float(i) / 80.0f);
    }
  }
  return a;
}

TEST(AnalysisPipeline, ARuleThresholdReRunsOnlyTheRules) {
  KP_REQUIRE_SHARED_DATA();
  AnalysisPipeline p;
  AnalysisInputs in;
  in.motion = macarena();
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 1, 1, 1}));
  ASSERT_NE(p.speeds(), nullptr);
  EXPECT_EQ(p.result().beat_source, "motion");

  Parameters params;
  params.set("hands.stop_ratio", 0.25);
  p.set_parameters(params);
  const std::size_t before = p.result().candidates[0].size();
  p.run();
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 1, 1, 2}));
  EXPECT_NE(p.result().candidates[0].size(), before);  // the threshold really changed something

  p.set_parameters(params);  // unchanged: nothing runs
  p.run();
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 1, 1, 2}));

  params.set("motion.lowpass_hz", 8.0);  // a motion parameter: motion, beats and rules
  p.set_parameters(params);
  p.run();
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 2, 2, 3}));

  in.offset_s = 0.25;  // moving the clocks: beats and rules only
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 2, 3, 4}));

  in.method = Method::Motion;
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 2, 3, 5}));
  EXPECT_EQ(p.result().keyposes, p.result().keyposes_by_method[1]);
}

TEST(AnalysisPipeline, PureAnalyzeEqualsTheStagedResult) {
  KP_REQUIRE_SHARED_DATA();
  AnalysisInputs in;
  in.motion = macarena();
  Parameters params = Parameters::preset("paper");
  AnalysisPipeline p;
  p.set_inputs(in);
  p.run();
  p.set_parameters(params);
  const AnalysisResult& staged = p.run();
  const AnalysisResult pure = analyze(in, params);
  EXPECT_EQ(pure.keyposes, staged.keyposes);
  EXPECT_EQ(pure.beats.times_s, staged.beats.times_s);
  EXPECT_EQ(pure.parameters, params.to_json());
  EXPECT_FALSE(pure.program_version.empty());
}

// A capture the motion stage reads itself (MotionSource), beside music: the same result as the
// clip given, read once while its identity stays, again when it changes, and what the reading
// throws comes out of run().
TEST(AnalysisPipeline, AMotionSourceIsReadByTheMotionStageOnceAndGivesTheSameResult) {
  KP_REQUIRE_SHARED_DATA();
  AnalysisInputs given;
  given.audio = clicks(0.5, 0.3, 20.0);
  given.motion = macarena();
  const AnalysisResult expected = analyze(given, Parameters{});

  int reads = 0;
  AnalysisInputs in;
  in.audio = given.audio;
  in.motion_source = {"143_35.amc", [&reads] {
                        ++reads;
                        return LoadedMotion{macarena(), nullptr};
                      }};
  AnalysisPipeline p;
  p.set_inputs(in);
  const AnalysisResult& result = p.run();
  EXPECT_EQ(reads, 1);
  EXPECT_EQ(result.keyposes, expected.keyposes);
  EXPECT_EQ(result.beats.times_s, expected.beats.times_s);
  ASSERT_NE(p.speeds(), nullptr);

  Parameters params;
  params.set("hands.stop_ratio", 0.25);  // the rules only: the capture is not read again
  p.set_parameters(params);
  p.run();
  EXPECT_EQ(reads, 1);
  EXPECT_EQ(p.stage_runs(), (StageRunCounts{1, 1, 1, 2}));

  in.motion_source.identity = "another take.amc";  // another file: read again
  p.set_inputs(in);
  p.run();
  EXPECT_EQ(reads, 2);
  EXPECT_EQ(p.stage_runs().motion, 2);

  in.motion_source = {"broken.amc", []() -> LoadedMotion {
                        throw std::runtime_error("broken.amc: line 3: not a frame number");
                      }};
  p.set_inputs(in);
  EXPECT_THROW(p.run(), std::runtime_error);
}

TEST(AnalysisPipeline, TypedTempoGivesItsGridOnTheMotion) {
  KP_REQUIRE_SHARED_DATA();
  AnalysisInputs in;
  in.motion = macarena();
  in.tempo_bpm = 100.0;
  in.first_beat_s = 0.35;
  const AnalysisResult r = analyze(in, Parameters());
  EXPECT_EQ(r.beat_source, "tempo");
  ASSERT_GT(r.beats.times_s.size(), 5u);
  EXPECT_NEAR(r.beats.times_s[0], 0.35, 1e-9);
  EXPECT_NEAR(r.beats.times_s[3] - r.beats.times_s[2], 0.6, 1e-9);
  EXPECT_LE(r.beats.times_s.back(), macarena()->duration_s());
  for (const auto& k : r.keyposes)  // every key pose sits on a grid beat
    EXPECT_NEAR(std::remainder(k.time_s - 0.35, 0.6), 0.0, 1e-6) << k.time_s;
}

// With music, a typed tempo guides its tracker: the beats follow the music speeding up from 92
// to 108 BPM, where a grid at the typed 100 BPM would drift off within a few bars. A tempo that
// is none of the music's levels stays the master's own grid.
TEST(AnalysisPipeline, ATypedTempoGuidesTheMusicsTrackerWhereTheMusicBearsItOut) {
  const auto piece =
      kp::testing::make_piece(kp::testing::piece_spec(22050, 92, 108, true, 0.5, 0.0, 5, 30.0));
  AnalysisInputs in;
  in.audio = std::make_shared<AudioBuffer>(piece.audio);
  in.tempo_bpm = 100.0;
  const AnalysisResult guided = analyze(in, Parameters());
  EXPECT_EQ(guided.beat_source, "tempo");
  EXPECT_GE(beat_f_measure(piece.beats, guided.beats.times_s), 0.95);
  // Tapped at the start, where the music is at 92: the taps' tempo, far from the piece's median.
  in.tempo_bpm = 92.0;
  in.first_beat_s = piece.beats[2];
  EXPECT_GE(beat_f_measure(piece.beats, analyze(in, Parameters()).beats.times_s), 0.95);
  in.first_beat_s.reset();
  // Twice the music's tempo (every half beat) is one of its levels too, and followed as well.
  in.tempo_bpm = 200.0;
  std::vector<double> halves;
  for (std::size_t k = 0; k + 1 < piece.beats.size(); ++k)
    halves.insert(halves.end(), {piece.beats[k], 0.5 * (piece.beats[k] + piece.beats[k + 1])});
  EXPECT_GE(beat_f_measure(halves, analyze(in, Parameters()).beats.times_s), 0.95);

  const auto steady =
      kp::testing::make_piece(kp::testing::piece_spec(22050, 100, 100, true, 0.5, 0.0, 6, 30.0));
  in.audio = std::make_shared<AudioBuffer>(steady.audio);
  in.tempo_bpm = 80.0;  // 4:5 of the music
  in.first_beat_s = 1.0;
  const AnalysisResult counted = analyze(in, Parameters());
  EXPECT_EQ(counted.beat_source, "tempo");
  ASSERT_GT(counted.beats.times_s.size(), 5u);
  EXPECT_NEAR(counted.beats.times_s[4] - counted.beats.times_s[3], 0.75, 1e-9);
}

TEST(AnalysisPipeline, AMarkedDownbeatStartsTheBarsAndLeavesTheBeats) {
  AnalysisInputs in;
  in.audio = clicks(0.5, 0.25, 12.0);
  AnalysisPipeline p;
  p.set_inputs(in);
  p.run();
  const BeatTrack found = p.result().beats;
  ASSERT_GT(found.times_s.size(), 12u);
  const double marked = found.times_s[5];
  in.downbeat_s = marked + 0.04;  // a click near the beat, as the cursor rarely sits on it
  p.set_inputs(in);
  p.run();
  const BeatTrack& bars = p.result().beats;
  EXPECT_EQ(bars.times_s, found.times_s);  // the beats stay; only the bars move
  const int meter = found.meter > 0 ? found.meter : 4;
  EXPECT_EQ(bars.meter, meter);
  ASSERT_GE(bars.downbeats_s.size(), 2u);
  EXPECT_TRUE(std::find(bars.downbeats_s.begin(), bars.downbeats_s.end(), marked) !=
              bars.downbeats_s.end());
  for (std::size_t k = 0; k + 1 < bars.downbeats_s.size(); ++k)
    EXPECT_NEAR(bars.downbeats_s[k + 1] - bars.downbeats_s[k], 0.5 * meter, 0.02);
  EXPECT_LT(bars.downbeats_s.front(), found.times_s[std::size_t(meter)]);
  EXPECT_EQ(p.stage_runs().audio, 1);  // the music is not read again for a mark
  EXPECT_EQ(p.stage_runs().beats, 2);
  // With a typed tempo and no marked beat, the downbeat sets the grid's phase too (no music).
  AnalysisInputs grid;
  grid.motion =
      std::make_shared<MotionClip>(test::clocked_performance(3, 100.0, 0.0, 0.0, 20.0).joints);
  grid.tempo_bpm = 120.0;
  grid.downbeat_s = 3.1;
  const AnalysisResult r = analyze(grid, Parameters());
  ASSERT_GT(r.beats.times_s.size(), 8u);
  EXPECT_NEAR(r.beats.times_s[nearest_index(r.beats.times_s, 3.1)], 3.1, 1e-9);
  EXPECT_EQ(r.beats.meter, 4);
  EXPECT_NEAR(r.beats.downbeats_s[1] - r.beats.downbeats_s[0], 2.0, 1e-9);
}

// Music at 150 BPM whose tracker gives half of it (75): the dancer stops on the skipped beats as
// often as on the tracked ones, and the half-tempo guard doubles the music's grid (synth seeds
// 1-4 at 150 BPM are all tracked at 75; without the guard key pose F1 is 0.50-0.68).
TEST(AnalysisPipeline, TheGuardDoublesMusicTrackedAtHalfItsTempo) {
  synth::SynthSettings settings;
  settings.seed = 2;
  settings.bpm = 150.0;
  settings.duration_s = 40.0;
  const synth::Performance perf = synth::synthesize_performance(settings);
  AnalysisInputs in;
  in.audio = std::make_shared<AudioBuffer>(perf.music);
  in.motion = std::make_shared<MotionClip>(perf.joints);
  const AnalysisResult r = analyze(in, Parameters());
  EXPECT_EQ(r.beat_source, "music");
  EXPECT_TRUE(r.tempo_doubled);
  EXPECT_NEAR(r.beats.bpm, 150.0, 2.0);
}

// A typed tempo the music does not bear out (below the tracker's range) gives the master's grid,
// none of its beats in the silence before the first note.
TEST(AnalysisPipeline, ATypedGridStartsWithTheMusic) {
  AnalysisInputs in;
  in.audio = clicks(0.5, 3.0, 15.0);
  in.tempo_bpm = 40.0;
  const AnalysisResult r = analyze(in, Parameters());
  EXPECT_EQ(r.beat_source, "tempo");
  ASSERT_GT(r.beats.times_s.size(), 5u);
  EXPECT_NEAR(r.beats.times_s.front(), 3.0, 1e-9);  // the grid from 0 s, its intro left out
  EXPECT_NEAR(r.beats.times_s[1] - r.beats.times_s[0], 1.5, 1e-9);
  EXPECT_GT(r.beats.times_s.back(), 13.0);
  // A bar marked in the intro counts its beats on: 0 s starts a bar, so 6 s does, not 3 s.
  in.downbeat_s = 0.0;
  const AnalysisResult bars = analyze(in, Parameters());
  ASSERT_FALSE(bars.beats.downbeats_s.empty());
  EXPECT_NEAR(bars.beats.downbeats_s.front(), 6.0, 1e-9);
}

TEST(AnalysisPipeline, MusicBeatsMoveToTheMotionClockByTheOffset) {
  AnalysisInputs in;
  in.audio = clicks(0.5, 0.25, 12.0);
  const AnalysisResult a = analyze(in, Parameters());
  EXPECT_EQ(a.beat_source, "music");
  ASSERT_GT(a.beats.times_s.size(), 10u);
  EXPECT_NEAR(a.beats.period_s, 0.5, 0.01);
  in.offset_s = 0.1;
  const AnalysisResult b = analyze(in, Parameters());
  ASSERT_EQ(a.beats.times_s.size(), b.beats.times_s.size());
  for (std::size_t i = 0; i < a.beats.times_s.size(); ++i)
    EXPECT_NEAR(b.beats.times_s[i], a.beats.times_s[i] - 0.1, 1e-9);
  EXPECT_TRUE(a.keyposes.empty());  // no motion, no key poses
}

TEST(AnalysisPipeline, CancelStopsBeforeTheRules) {
  KP_REQUIRE_SHARED_DATA();
  AnalysisInputs in;
  in.motion = macarena();
  std::atomic<bool> cancel{true};
  AnalysisPipeline p;
  p.set_inputs(in);
  p.run({}, &cancel);
  EXPECT_EQ(p.stage_runs().rules, 0);
  cancel = false;
  p.run({}, &cancel);
  EXPECT_EQ(p.stage_runs().rules, 1);
}

}  // namespace
}  // namespace kp
