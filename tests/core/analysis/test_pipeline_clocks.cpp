// The clocks' mapping inside the analysis (analysis/pipeline.h): an estimate asked for is a stage
// of its own that thresholds do not re-run; applied, it maps the music's beats to the motion clock
// (offset and drift), as a given mapping does. The estimate itself is tested in
// test_offset_estimation.cpp.
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "analysis/offset_estimation.h"
#include "analysis/pipeline.h"
#include "clocked_performance.h"
#include "synth/performance_synth.h"

namespace kp {
namespace {

using test::clocked_performance;

AnalysisInputs inputs_of(const synth::Performance& p) {
  AnalysisInputs in;
  in.audio = std::make_shared<AudioBuffer>(p.music);
  in.motion = std::make_shared<MotionClip>(p.markers);
  in.estimate_offset = true;
  in.apply_estimated_offset = true;
  return in;
}

void expect_in_sync(const synth::Performance& p, const TimeMapping& m) {
  const double end = p.markers.duration_s();
  EXPECT_NEAR(m.audio_time(0.0), p.audio_time(0.0), 0.01) << "at the start";
  EXPECT_NEAR(m.audio_time(end), p.audio_time(end), 0.01) << "at the end";
}

TEST(PipelineClocks, FindsAKnownOffsetAndDrift) {
  for (auto [seed, bpm, offset, drift] :
       {std::tuple{3, 104.0, 1.7, 420.0}, std::tuple{4, 126.0, -2.2, -380.0}}) {
    SCOPED_TRACE(seed);
    const synth::Performance p = clocked_performance(std::uint64_t(seed), bpm, offset, drift);
    const AnalysisResult r = analyze(inputs_of(p), Parameters());
    ASSERT_TRUE(r.offset_estimate && r.offset_estimate->found);
    const OffsetEstimate& e = *r.offset_estimate;
    expect_in_sync(p, e.best.mapping);
    // The analysis ran on the estimate: its clocks and its beats are the music's, mapped.
    expect_in_sync(p, r.clocks());
    ASSERT_FALSE(r.beats.times_s.empty());
    EXPECT_NEAR(p.audio_time(r.beats.times_s.back()), p.beats_audio_s[p.beats_audio_s.size() - 1],
                0.03);
    // The runner-up is at least a quarter beat away and clearly worse.
    const double mid = 0.5 * p.markers.duration_s();
    EXPECT_GT(std::abs(e.second.mapping.audio_time(mid) - e.best.mapping.audio_time(mid)),
              0.25 * 60.0 / bpm - 0.01);
    EXPECT_GT(e.confidence, 0.2);
    EXPECT_GE(e.best.stops_on_beats, e.second.stops_on_beats);  // as many may fall on its beats
    EXPECT_GT(e.best.stops_on_beats, e.stops / 3);
  }
}

TEST(PipelineClocks, OffsetOnlyWhenNoDriftIsSearched) {
  const synth::Performance p = clocked_performance(5, 96.0, 0.8, 0.0);
  AnalysisInputs in = inputs_of(p);
  in.offset_search.max_drift_ppm = 0.0;
  const AnalysisResult r = analyze(in, Parameters());
  ASSERT_TRUE(r.offset_estimate && r.offset_estimate->found);
  EXPECT_EQ(r.offset_estimate->best.mapping.drift_ppm, 0.0);
  EXPECT_NEAR(r.offset_estimate->best.mapping.offset_s, 0.8, 0.005);
}

TEST(PipelineClocks, IsADerivedStageThatThresholdsDoNotRerun) {
  const synth::Performance p = clocked_performance(6, 110.0, -1.1, 250.0, 60.0);
  AnalysisPipeline pipeline;
  AnalysisInputs in = inputs_of(p);
  in.apply_estimated_offset = false;  // shown, not applied: the given clocks are used
  in.offset_s = 0.0;
  pipeline.set_inputs(in);
  pipeline.run();
  EXPECT_EQ(pipeline.offset_runs(), 1);
  EXPECT_EQ(pipeline.result().offset_s, 0.0);
  ASSERT_TRUE(pipeline.result().offset_estimate);
  const OffsetEstimate first = *pipeline.result().offset_estimate;
  Parameters params;
  params.set("hands.stop_ratio", 0.3);
  pipeline.set_parameters(params);
  pipeline.run();
  EXPECT_EQ(pipeline.offset_runs(), 1);
  EXPECT_EQ(*pipeline.result().offset_estimate, first);
  // Applying it is a change of the clocks: beats and rules again, the estimate as it was.
  in.offset_s = first.best.mapping.offset_s;
  in.drift_ppm = first.best.mapping.drift_ppm;
  pipeline.set_inputs(in);
  pipeline.run();
  EXPECT_EQ(pipeline.offset_runs(), 1);
  EXPECT_EQ(pipeline.result().clocks(), first.best.mapping);
  // Not asked for: none reported.
  in.estimate_offset = false;
  pipeline.set_inputs(in);
  pipeline.run();
  EXPECT_FALSE(pipeline.result().offset_estimate);
}

TEST(PipelineClocks, NothingToLineUpWithoutMusicOrMotion) {
  const synth::Performance p = clocked_performance(7, 100.0, 0.5, 0.0, 30.0);
  AnalysisInputs in = inputs_of(p);
  in.audio.reset();
  in.offset_s = 0.25;
  const AnalysisResult r = analyze(in, Parameters());
  ASSERT_TRUE(r.offset_estimate);
  EXPECT_FALSE(r.offset_estimate->found);
  EXPECT_EQ(r.offset_s, 0.25);  // the given clocks stay
}

TEST(PipelineClocks, StaysInSyncAtTheEndOfADriftedHour) {
  const TimeMapping m{1.25, 500.0};
  EXPECT_DOUBLE_EQ(m.audio_time(3600.0), 1.25 + 3600.0 * 1.0005);  // 1.8 s of drift
  EXPECT_NEAR(m.motion_time(m.audio_time(3600.0)), 3600.0, 1e-9);
  const TimeMapping slow{-0.5, -500.0};
  EXPECT_NEAR(slow.audio_time(3600.0), -0.5 + 3598.2, 1e-9);
  EXPECT_NEAR(slow.audio_time(slow.motion_time(3597.0)), 3597.0, 1e-9);
}

TEST(PipelineClocks, MusicBeatsReachTheMotionClockThroughIt) {
  // Music that starts an hour into the capture (offset -3600 s) with the capture's clock 500 ppm
  // slow: its beats land where the mapping says, 1.8 s from where the offset alone would put them.
  auto a = std::make_shared<AudioBuffer>();
  a->sample_rate = 22050;
  a->source_channels = 1;
  a->samples.assign(std::size_t(20.0 * a->sample_rate), 0.0f);
  unsigned state = 99;
  for (double t = 0.25; t < 19.5; t += 0.5)
    for (std::size_t i = 0; i < 400; ++i) {
      state = state * 1664525u + 1013904223u;
      a->samples[std::size_t(t * a->sample_rate) + i] =
          0.8f * (float(state >> 8) / float(1 << 24) * 2.0f - 1.0f) * std::exp(-float(i) / 80.0f);
    }
  AnalysisInputs in;
  in.audio = a;
  in.offset_s = -3600.0;
  in.drift_ppm = 500.0;
  AnalysisInputs same_clock;
  same_clock.audio = a;
  const AnalysisResult plain = analyze(same_clock, Parameters());
  const AnalysisResult r = analyze(in, Parameters());
  ASSERT_GT(r.beats.times_s.size(), 30u);
  ASSERT_EQ(r.beats.times_s.size(), plain.beats.times_s.size());
  for (std::size_t i = 0; i < r.beats.times_s.size(); ++i) {
    EXPECT_NEAR(r.beats.times_s[i], (plain.beats.times_s[i] + 3600.0) / 1.0005, 1e-9);
    EXPECT_NEAR(r.clocks().audio_time(r.beats.times_s[i]), plain.beats.times_s[i], 1e-9);
  }
  // The drift, not the offset alone (which would put it at the plain time + 3600 s).
  EXPECT_LT(r.beats.times_s.front(), plain.beats.times_s.front() + 3600.0 - 1.7);
  EXPECT_NEAR(r.beats.period_s, plain.beats.period_s / 1.0005, 1e-9);
}

}  // namespace
}  // namespace kp
