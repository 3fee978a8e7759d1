// The rule for dances that rarely stop (analysis/body_dips.h, the `continuous` preset): a key pose
// where the whole body slows on a beat without coming to rest; the default rule is unchanged.
#include "analysis/body_dips.h"

#include <gtest/gtest.h>

#include "analysis/key_pose_rules.h"
#include "speed_curve_builder.h"

namespace kp {
namespace {

using test::beats_every;
using test::SpeedCurveBuilder;

// 120 BPM, beats every 0.5 s from 0.5 s. The hands and the CoM never stop: a steady speed plus
// one stroke per movement, the movements changing at 1.5, 2.5, 4.0, 5.0 and 6.5 s (the
// boundaries); a foot lands on every beat. At 8 s the whole body comes to rest (a real stop).
const std::vector<double> kBoundaries = {1.5, 2.5, 4.0, 5.0, 6.5};

SpeedCurves flowing_dance() {
  SpeedCurveBuilder b(10.0, 100.0);
  const std::vector<double> cuts = {0.5, 1.5, 2.5, 4.0, 5.0, 6.5, 8.0};
  b.stops(Part::LeftHand, cuts, 0.7).stops(Part::RightHand, cuts, 0.6).stops(Part::Com, cuts, 0.2);
  b.constant(Part::LeftHand, 0.5, 7.5, 0.25).constant(Part::RightHand, 0.5, 7.5, 0.2);
  b.constant(Part::Com, 0.5, 7.5, 0.12);
  for (int k = 0; k < 15; ++k)
    b.stroke(k % 2 ? Part::RightFoot : Part::LeftFoot, 0.5 + 0.5 * k + 0.15, 1.0 + 0.5 * k, 0.25);
  return b.curves();
}

std::vector<KeyPoseDetection> detect(const SpeedCurves& s, const Parameters& p) {
  const SpeedScale scale = speed_scale(s, p.get("motion.reference_percentile"));
  const BeatTrack beats = beats_every(0.5, 0.5, 9.5);
  AnalysisResult r;
  run_rules(s, scale, &beats, Method::Music, p, r);
  return r.keyposes;
}

TEST(BodyDips, WholeBodySpeedDipsOnlyAtTheBoundaries) {
  const SpeedCurves s = flowing_dance();
  const SpeedScale scale = speed_scale(s, 95);
  const BeatTrack beats = beats_every(0.5, 0.5, 7.5);
  const std::vector<double> w(beats.times_s.size(), 0.05);
  const auto dip = beats_with_body_dip(whole_body_speed(s, scale), s, beats, w, 0.5);
  for (std::size_t i = 0; i < beats.times_s.size(); ++i) {
    const double t = beats.times_s[i];
    const bool boundary = std::find_if(kBoundaries.begin(), kBoundaries.end(), [&](double b) {
                            return std::abs(b - t) < 1e-6;
                          }) != kBoundaries.end();
    EXPECT_EQ(bool(dip[i]), boundary) << "beat " << t;
  }
}

TEST(BodyDips, TheContinuousPresetFindsTheBoundariesAndSaysWhichRule) {
  const SpeedCurves s = flowing_dance();
  Parameters continuous = Parameters::preset("continuous");
  EXPECT_EQ(continuous.get("rule.body_dips"), 1.0);
  continuous.set("rule.dip_depth", 50);  // these curves' boundaries slow to about 40 %
  const auto flowing = detect(s, continuous);
  std::vector<double> dips, stops;
  for (const auto& k : flowing) (k.rule == "dip" ? dips : stops).push_back(k.time_s);
  ASSERT_EQ(dips.size(), kBoundaries.size());
  for (std::size_t i = 0; i < dips.size(); ++i) EXPECT_NEAR(dips[i], kBoundaries[i], 1e-6);
  ASSERT_EQ(stops.size(), 1u);  // the rest at 8 s
  EXPECT_NEAR(stops[0], 8.0, 1e-6);
  // The default finds the stop only: never a boundary where nothing stops.
  const auto plain = detect(s, Parameters());
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].rule, "stop");
  EXPECT_NEAR(plain[0].time_s, 8.0, 1e-6);
}

}  // namespace
}  // namespace kp
