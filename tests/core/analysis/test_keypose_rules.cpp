#include "analysis/key_pose_rules.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "speed_curve_builder.h"

namespace kp {
namespace {

using test::beats_every;
using test::SpeedCurveBuilder;

std::vector<double> times(const std::vector<KeyPoseDetection>& k) {
  std::vector<double> t;
  for (const auto& x : k) t.push_back(x.time_s);
  return t;
}

// A 12 s dance at 120 BPM: key poses at 1.0, 2.5, 4.0 and 5.0 s (the right arm is sloppy at 5.0
// and keeps moving), a hold to 6 s, then a walk (6-10 s: feet alternate, arms still in the body
// frame, the body travels), which looks like key poses to anything blind to the CoM, ending in a
// true stop at 10 s (the last step lands and the body comes to rest).
const std::vector<double> kDanceKeyPoses = {1.0, 2.5, 4.0, 5.0, 10.0};

SpeedCurveBuilder dance(double fps) {
  SpeedCurveBuilder b(12.0, fps);
  b.stops(Part::LeftHand, {0.2, 1.0, 2.5, 4.0, 5.0}, 0.6);
  b.stops(Part::RightHand, {0.2, 1.0, 2.5, 4.0}, 0.6).stroke(Part::RightHand, 4.25, 7.0, 0.8);
  b.stroke(Part::LeftFoot, 1.2, 2.3, 0.3).stroke(Part::LeftFoot, 2.7, 3.8, 0.3);
  b.stroke(Part::RightFoot, 4.2, 4.8, 0.3);
  b.stops(Part::Com, {0.2, 1.0, 2.5, 4.0, 5.0}, 0.15);
  b.constant(Part::Com, 6.0, 10.0, 0.5);
  for (int k = 0; k < 8; ++k)
    b.stroke(k % 2 ? Part::RightFoot : Part::LeftFoot, 6.0 + 0.5 * k, 6.5 + 0.5 * k, 0.5);
  return b;
}

AnalysisResult run(const SpeedCurves& s, const BeatTrack* beats, const Parameters& p,
                   Method method = Method::Music) {
  AnalysisResult r;
  run_rules(s, speed_scale(s, p.get("motion.reference_percentile")), beats, method, p, r);
  return r;
}

TEST(KeyposeRules, DefaultFindsTheKeyPosesAndNothingWhileWalking) {
  const BeatTrack beats = beats_every(0.5, 0.5, 11.5);
  for (double fps : {100.0, 120.0, 200.0}) {
    const auto b = dance(fps);
    const AnalysisResult r = run(b.curves(), &beats, Parameters());
    EXPECT_EQ(times(r.keyposes), kDanceKeyPoses) << fps;
    ASSERT_EQ(r.segments.size(), 4u);
    EXPECT_DOUBLE_EQ(r.segments[0].start_s, 1.0);
    EXPECT_DOUBLE_EQ(r.segments[2].end_s, 5.0);
    // The sloppy right arm does not support the key pose at 5 s.
    const auto& parts = r.keyposes[3].parts;
    EXPECT_EQ(std::count(parts.begin(), parts.end(), "right_hand"), 0);
    EXPECT_EQ(std::count(parts.begin(), parts.end(), "com"), 1);
    EXPECT_EQ(r.keyposes[1].frame, int(std::lround(2.5 * fps)));
  }
}

TEST(KeyposeRules, BaselineIsFooledByTheWalk) {
  const BeatTrack beats = beats_every(0.5, 0.5, 11.5);
  const auto b = dance(120);
  const AnalysisResult r = run(b.curves(), &beats, Parameters(), Method::Motion);
  int walking = 0;
  for (double t : times(r.keyposes)) walking += (t > 6.2 && t < 9.9);
  EXPECT_GE(walking, 5);  // double support at every step
  EXPECT_EQ(r.keyposes, r.keyposes_by_method[1]);
  EXPECT_EQ(times(r.keyposes_by_method[0]), kDanceKeyPoses);
}

TEST(KeyposeRules, NoisyCurvesStillGiveTheSameKeyPoses) {
  const BeatTrack beats = beats_every(0.5, 0.5, 11.5);
  auto b = dance(120);
  b.noise(0.01, 11);
  EXPECT_EQ(times(run(b.curves(), &beats, Parameters()).keyposes), kDanceKeyPoses);
}

TEST(KeyposeRules, PaperVariantLosesKeyPosesInLongStillness) {
  // Only the arms dance: the CoM is still throughout, with a little jitter, so the paper's rule
  // finds (almost) no CoM minimum near the beats, while the default counts the stillness.
  SpeedCurveBuilder b(8.0, 120.0);
  b.stops(Part::LeftHand, {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, 0.5);
  b.stops(Part::RightHand, {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, 0.5);
  b.constant(Part::Com, 0.0, 8.0, 0.002).noise(0.001, 3);
  const BeatTrack beats = beats_every(0.5, 0.5, 7.5);
  const auto robust = times(run(b.curves(), &beats, Parameters()).keyposes);
  EXPECT_EQ(robust, (std::vector<double>{2.0, 3.0, 4.0, 5.0, 6.0}));  // 1.0 only holds, no arrival
  const auto paper = times(run(b.curves(), &beats, Parameters::preset("paper")).keyposes);
  EXPECT_LE(paper.size(), 1u);
}

TEST(KeyposeRules, PaperVariantFindsCrispStopsOnTheBeat) {
  SpeedCurveBuilder b(6.0, 200.0);
  const std::vector<double> k = {1.0, 2.0, 3.5, 5.0};
  b.stops(Part::LeftHand, k, 0.5).stops(Part::RightHand, k, 0.5).stops(Part::Com, k, 0.2);
  // Keep each part moving before the first and after the last stop so they are true minima.
  for (Part p : {Part::LeftHand, Part::RightHand, Part::Com}) {
    b.stroke(p, 0.0, 1.0, 0.3).stroke(p, 5.0, 6.0, 0.3);
  }
  const BeatTrack beats = beats_every(0.5, 0.5, 5.5);
  EXPECT_EQ(times(run(b.curves(), &beats, Parameters::preset("paper")).keyposes), k);
  EXPECT_EQ(times(run(b.curves(), &beats, Parameters()).keyposes), k);
}

TEST(KeyposeRules, StopsOutsideTheBeatWindowDoNotCount) {
  // Stops 60 ms after each beat: inside ±t_rhythm/10 at 0.8 s beats, outside at 0.4 s beats.
  SpeedCurveBuilder b(8.0, 120.0);
  const std::vector<double> k = {1.66, 3.26, 4.86, 6.46};
  b.stops(Part::LeftHand, k, 0.5).stops(Part::RightHand, k, 0.5).stops(Part::Com, k, 0.2);
  for (Part p : {Part::LeftHand, Part::RightHand, Part::Com})
    b.stroke(p, 0.5, 1.66, 0.3).stroke(p, 6.46, 7.5, 0.3);
  const BeatTrack slow = beats_every(0.8, 0.0, 7.2), fast = beats_every(0.4, 0.0, 7.2);
  Parameters p = Parameters::preset("paper");
  EXPECT_EQ(run(b.curves(), &slow, p).keyposes.size(), 4u);
  EXPECT_EQ(run(b.curves(), &fast, p).keyposes.size(), 0u);
}

TEST(KeyposeRules, OneLimbIsNotEnoughUnlessAsked) {
  SpeedCurveBuilder b(6.0, 120.0);
  const std::vector<double> k = {1.0, 2.0, 3.0, 4.0};
  b.stops(Part::LeftHand, k, 0.5).stops(Part::Com, k, 0.2);
  b.constant(Part::RightHand, 0.0, 6.0, 0.8);  // never stops
  b.constant(Part::LeftFoot, 0.0, 6.0, 0.5).constant(Part::RightFoot, 0.0, 6.0, 0.5);
  const BeatTrack beats = beats_every(0.5, 0.5, 5.5);
  Parameters p;
  EXPECT_TRUE(run(b.curves(), &beats, p).keyposes.empty());
  p.set("rule.min_limbs", 1);
  EXPECT_EQ(times(run(b.curves(), &beats, p).keyposes), (std::vector<double>{2.0, 3.0, 4.0}));
}

TEST(KeyposeRules, LocalBeatPeriodKeepsTheWindowOnAnAcceleratingTempo) {
  // Beats from 1.0 s to 0.5 s apart; each stop lands 0.07 s late: inside ±local period/10 while
  // the tempo is slow, outside the paper's fixed ±median/10 = ±0.05 s everywhere.
  BeatTrack beats;
  double t = 0.5;
  for (int i = 0; i < 12; ++i) {
    const double period = 1.0 - 0.5 * i / 11.0;
    beats.times_s.push_back(t);
    beats.local_period_s.push_back(period);
    t += period;
  }
  beats.period_s = 0.5;  // a median dominated by the fast end
  std::vector<double> k;
  for (int i = 1; i < 12; i += 2) k.push_back(beats.times_s[i] + 0.07);
  SpeedCurveBuilder b(t + 1.0, 120.0);
  b.stops(Part::LeftHand, k, 0.5).stops(Part::RightHand, k, 0.5).stops(Part::Com, k, 0.2);
  const auto found = run(b.curves(), &beats, Parameters()).keyposes;
  ASSERT_GE(found.size(), 2u);
  for (const auto& kp : found)
    EXPECT_NE(std::find(k.begin(), k.end(), kp.time_s + 0.07), k.end()) << kp.time_s;
  EXPECT_TRUE(run(b.curves(), &beats, Parameters::preset("paper")).keyposes.empty());
}

TEST(KeyposeRules, SegmentsJoinConsecutiveKeyPoses) {
  std::vector<KeyPoseDetection> k = {{1.0, 0, {}, 1.0}, {2.0, 0, {}, 2.0}, {4.0, 0, {}, 4.0}};
  const auto s = segments_between(k);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].start_s, 2.0);
  EXPECT_EQ(s[1].end_s, 4.0);
  EXPECT_TRUE(segments_between({}).empty());
}

}  // namespace
}  // namespace kp
