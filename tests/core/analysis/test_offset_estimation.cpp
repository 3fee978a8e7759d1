// The clocks' mapping found from the recordings: generated performances with a known offset and
// drift (the synth's clocks: audio = offset + motion * (1 + drift)), their key poses accented in
// the music, are lined up to within 10 ms at their start and their end, and on the right beat.
// These pieces are 150 s long, to keep the test quick, but one: the drift is better determined
// over 10 minutes, and there the target is 5 ms (bench/bench_offset.cpp measures it on 40).
#include "analysis/offset_estimation.h"

#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "analysis/pipeline.h"
#include "clocked_performance.h"
#include "synth/performance_synth.h"

namespace kp {
namespace {

using test::clocked_performance;

// The audio and motion stages of the performance, as the estimate reads them.
struct Stages {
  AnalysisPipeline pipeline;
  explicit Stages(const synth::Performance& p, bool with_music = true) {
    AnalysisInputs in;
    if (with_music) in.audio = std::make_shared<AudioBuffer>(p.music);
    in.motion = std::make_shared<MotionClip>(p.markers);
    pipeline.set_inputs(in);
    pipeline.run();
  }
  OffsetEstimate estimate(const OffsetSearch& search = {}) const {
    const auto motion = pipeline.motion_stage();
    static const AudioAnalysis silence;
    const AudioAnalysis* music = pipeline.audio_analysis();
    return estimate_offset(music ? *music : silence, motion->motion.speeds, motion->scale, search);
  }
};

void expect_in_sync(const synth::Performance& p, const TimeMapping& m, double tolerance = 0.01) {
  const double end = p.markers.duration_s();
  EXPECT_NEAR(m.audio_time(0.0), p.audio_time(0.0), tolerance) << "at the start";
  EXPECT_NEAR(m.audio_time(end), p.audio_time(end), tolerance) << "at the end";
}

TEST(OffsetEstimation, FindsAKnownOffsetAndDrift) {
  for (auto [seed, bpm, offset, drift] :
       {std::tuple{3, 104.0, 1.7, 420.0}, std::tuple{4, 126.0, -2.2, -380.0}}) {
    SCOPED_TRACE(seed);
    const synth::Performance p = clocked_performance(std::uint64_t(seed), bpm, offset, drift);
    const OffsetEstimate e = Stages(p).estimate();
    ASSERT_TRUE(e.found);
    expect_in_sync(p, e.best.mapping);
    // The runner-up is at least a quarter beat away in the middle and fits the onsets worse,
    // though as many stops may fall on its beats (a beat early or late: the trap).
    const double mid = 0.5 * p.markers.duration_s();
    EXPECT_GT(std::abs(e.second.mapping.audio_time(mid) - e.best.mapping.audio_time(mid)),
              0.25 * 60.0 / bpm - 0.01);
    EXPECT_GT(e.confidence, 0.2);
    EXPECT_LT(e.second.score, 0.8);
    EXPECT_EQ(e.best.score, 1.0);
    EXPECT_GE(e.best.stops_on_beats, e.second.stops_on_beats);
    EXPECT_GT(e.best.stops_on_beats, e.stops / 3);
  }
}

// Two 10-minute performances (the clocks of bench_offset's development seeds 111 and 116, at this
// file's 22.05 kHz) that a stop placed at the centroid of the body's stillness put 7.6 and 9.9 ms
// off at the end; the stops of the parts themselves put them within about a millisecond. A
// regression test, not a measurement: bench/bench_offset.cpp measures on held-out seeds.
TEST(OffsetEstimation, TenMinutesLineUpToFiveMilliseconds) {
  for (auto [seed, bpm, offset, drift] :
       {std::tuple{111, 131.6, 2.401, -369.8}, std::tuple{116, 138.2, -0.703, -80.3}}) {
    SCOPED_TRACE(seed);
    const synth::Performance p = clocked_performance(std::uint64_t(seed), bpm, offset, drift, 600);
    const OffsetEstimate e = Stages(p).estimate();
    ASSERT_TRUE(e.found);
    expect_in_sync(p, e.best.mapping, 0.005);
  }
}

TEST(OffsetEstimation, OffsetOnlyWhenNoDriftIsSearched) {
  const synth::Performance p = clocked_performance(5, 96.0, 0.8, 0.0);
  OffsetSearch search;
  search.max_drift_ppm = 0.0;
  const OffsetEstimate e = Stages(p).estimate(search);
  ASSERT_TRUE(e.found);
  EXPECT_EQ(e.best.mapping.drift_ppm, 0.0);
  EXPECT_NEAR(e.best.mapping.offset_s, 0.8, 0.01);
}

TEST(OffsetEstimation, NothingToLineUpWithoutMusic) {
  const synth::Performance p = clocked_performance(7, 100.0, 0.5, 0.0, 30.0);
  const OffsetEstimate e = Stages(p, false).estimate();
  EXPECT_FALSE(e.found);
}

TEST(TimeMapping, StaysInSyncAtTheEndOfADriftedHour) {
  const TimeMapping m{1.25, 500.0};
  EXPECT_DOUBLE_EQ(m.audio_time(3600.0), 1.25 + 3600.0 * 1.0005);  // 1.8 s of drift
  EXPECT_NEAR(m.motion_time(m.audio_time(3600.0)), 3600.0, 1e-9);
  const TimeMapping slow{-0.5, -500.0};
  EXPECT_NEAR(slow.audio_time(3600.0), -0.5 + 3598.2, 1e-9);
  EXPECT_NEAR(slow.audio_time(slow.motion_time(3597.0)), 3597.0, 1e-9);
}

}  // namespace
}  // namespace kp
