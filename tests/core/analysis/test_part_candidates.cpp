#include "analysis/part_candidates.h"

#include <gtest/gtest.h>

#include "speed_curve_builder.h"

namespace kp {
namespace {

using test::SpeedCurveBuilder;

const PartThresholds kHand{0.05, 0.2};

TEST(SpeedScale, IsThePercentileOfEachPartsValidSpeeds) {
  SpeedCurveBuilder b(10.0, 100.0);
  b.constant(Part::LeftHand, 0.0, 10.0, 0.5).constant(Part::LeftHand, 9.0, 10.0, 0.5);
  b.constant(Part::Com, 0.0, 10.0, 0.1).gap(Part::Com, 0.0, 5.0);
  const SpeedScale s = speed_scale(b.curves(), 95);
  EXPECT_FLOAT_EQ(s.reference[int(Part::LeftHand)], 1.0f);  // the top 10% run at 1.0 m/s
  EXPECT_FLOAT_EQ(s.reference[int(Part::Com)], 0.1f);       // gaps do not count
  EXPECT_EQ(s.reference[int(Part::RightFoot)], 0.0);
}

TEST(PartThresholds, FollowTheReferenceSpeedAboveTheNoiseFloor) {
  SpeedScale fast, slow;
  fast.reference.fill(2.0);
  slow.reference.fill(0.05);
  const Parameters p;
  const auto tf = part_thresholds(fast, p), ts = part_thresholds(slow, p);
  EXPECT_DOUBLE_EQ(tf[int(Part::LeftHand)].stop_speed, 2.0 * p.get("hands.stop_ratio"));
  EXPECT_DOUBLE_EQ(tf[int(Part::LeftHand)].peak_speed, 2.0 * p.get("hands.peak_ratio"));
  EXPECT_DOUBLE_EQ(ts[int(Part::LeftHand)].stop_speed, p.get("hands.stop_floor"));
  EXPECT_DOUBLE_EQ(tf[int(Part::LeftFoot)].stop_speed, 2.0 * p.get("feet.move_ratio"));
  EXPECT_GE(ts[int(Part::Com)].peak_speed, ts[int(Part::Com)].stop_speed);
}

TEST(FindStops, DefaultSpansCoverEachMinimumJerkStop) {
  SpeedCurveBuilder b(6.0, 120.0);
  b.stops(Part::LeftHand, {0.5, 1.5, 2.0, 3.5, 5.5}, 0.5);
  std::vector<Candidate> out;
  find_stops(b.curves(), Part::LeftHand, kHand, RuleVariant::Default, out);
  const std::vector<double> expected = {0.5, 1.5, 2.0, 3.5, 5.5};
  ASSERT_EQ(out.size(), expected.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_LE(out[i].start_s, expected[i]);
    EXPECT_GE(out[i].end_s, expected[i] - 1.0 / 120);
    if (i > 0 && i + 1 < out.size()) {  // inner stops: only the slow ends of the strokes
      EXPECT_NEAR(out[i].time_s, expected[i], 1.0 / 120 + 1e-9);
      EXPECT_LT(out[i].end_s - out[i].start_s, 0.35);
    }
  }
  EXPECT_DOUBLE_EQ(out.front().start_s, 0.0);  // still before the first stroke
}

TEST(FindStops, PaperKeepsOneMinimumPerStopAndDefaultIgnoresAWobble) {
  SpeedCurveBuilder b(4.0, 120.0);
  b.stops(Part::Com, {1.0, 2.0, 3.0}, 0.3);  // peaks of 0.56 m/s: three stops
  b.stroke(Part::Com, 3.2, 3.6, 0.012);  // a wobble to 0.056 m/s: over `stop`, under 1.25 × stop
  std::vector<Candidate> paper, robust;
  find_stops(b.curves(), Part::Com, kHand, RuleVariant::Paper, paper);
  find_stops(b.curves(), Part::Com, kHand, RuleVariant::Default, robust);
  // A minimum is where the speed turns up again: the last still frame before each stroke.
  ASSERT_EQ(paper.size(), 3u);
  EXPECT_NEAR(paper[0].time_s, 1.0, 1.0 / 120 + 1e-9);
  EXPECT_NEAR(paper[1].time_s, 2.0, 1.0 / 120 + 1e-9);
  EXPECT_GE(paper[2].time_s, 3.0);  // the wobble's foot: the zeros before it are not minima
  EXPECT_LE(paper[2].time_s, 3.2);
  EXPECT_EQ(paper[0].start_s, paper[0].end_s);
  ASSERT_EQ(robust.size(), 3u);  // hysteresis: the wobble stays inside the last stillness
  EXPECT_GT(robust[2].end_s, 3.9);
}

TEST(FindStops, LongStillnessIsOneSpanInDefaultAndAtMostOneMinimumInPaper) {
  SpeedCurveBuilder b(8.0, 100.0);
  b.stops(Part::Com, {0.5, 1.5}, 0.3).noise(0.01, 7);  // then still for 6.5 s, with jitter
  std::vector<Candidate> paper, robust;
  find_stops(b.curves(), Part::Com, kHand, RuleVariant::Paper, paper);
  find_stops(b.curves(), Part::Com, kHand, RuleVariant::Default, robust);
  ASSERT_EQ(robust.size(), 2u);
  EXPECT_LT(robust[1].start_s, 1.5);
  EXPECT_GT(robust[1].end_s, 7.9);
  ASSERT_EQ(paper.size(), 2u);  // jitter minima are one group: its lowest wanders anywhere
  EXPECT_GT(paper[1].time_s, 1.4);
}

TEST(FindStops, DefaultSpansEndWhenRealMotionStarts) {
  // A slow drift between two stops (never reaching the paper's peak threshold) is motion, not
  // stillness: the spans do not bridge it.
  SpeedCurveBuilder b(4.0, 100.0);
  b.stroke(Part::LeftHand, 1.0, 3.0, 0.25);  // peaks at 0.23 m/s: above stop, below peak
  std::vector<Candidate> out;
  find_stops(b.curves(), Part::LeftHand, {0.05, 0.3}, RuleVariant::Default, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_LT(out[0].end_s, 1.35);
  EXPECT_GT(out[1].start_s, 2.65);
}

TEST(FindStops, NoCandidateFromAGap) {
  SpeedCurveBuilder b(4.0, 100.0);
  b.stops(Part::LeftHand, {0.5, 2.0, 3.5}, 0.5).gap(Part::LeftHand, 1.8, 2.2);
  std::vector<Candidate> out;
  find_stops(b.curves(), Part::LeftHand, kHand, RuleVariant::Default, out);
  for (const auto& c : out) EXPECT_TRUE(c.end_s < 1.8 || c.start_s >= 2.2) << c.time_s;
  EXPECT_EQ(out.size(), 2u);
}

TEST(FootEvents, StartAndStopOfEachStepLongerThanTheMinimumDistance) {
  SpeedCurveBuilder b(5.0, 200.0);
  b.stroke(Part::LeftFoot, 1.0, 1.6, 0.4).stroke(Part::LeftFoot, 3.0, 3.2, 0.01);
  std::vector<Candidate> out;
  std::vector<uint8_t> still(std::size_t(b.curves().frame_count), 1);
  find_foot_events(b.curves(), Part::LeftFoot, 0.1, 0.05, out, &still);
  ASSERT_EQ(out.size(), 2u);  // the 1 cm shuffle is not a step
  EXPECT_EQ(out[0].kind, Candidate::Kind::Start);
  EXPECT_EQ(out[1].kind, Candidate::Kind::Stop);
  // v = 0.1 m/s is crossed where 30 τ²(1-τ)² · 0.4/0.6 = 0.1: τ ≈ 0.0776 (and 1 - that).
  EXPECT_NEAR(out[0].time_s, 1.0 + 0.0776 * 0.6, 0.002);
  EXPECT_NEAR(out[1].time_s, 1.6 - 0.0776 * 0.6, 0.002);
  EXPECT_EQ(still[int(1.3 * 200)], 0);
  EXPECT_EQ(still[int(3.1 * 200)], 1);
  std::vector<Candidate> spans;
  still_runs(b.curves(), still, spans);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_NEAR(spans[1].start_s, out[1].time_s, 0.01);
}

}  // namespace
}  // namespace kp
