#include "analysis/motion_rhythm.h"

#include <cmath>

#include <gtest/gtest.h>

#include "speed_curve_builder.h"

namespace kp {
namespace {

using test::SpeedCurveBuilder;

// Every part stops on a 0.6 s pulse starting at 0.45 s; the hands also on half of the
// off-beats' neighbours, so the pulse is not the only periodicity.
SpeedCurveBuilder pulsed(double period, double first, double duration, double fps) {
  SpeedCurveBuilder b(duration, fps);
  std::vector<double> stops;
  for (double t = first; t < duration - 0.1; t += period) stops.push_back(t);
  b.stops(Part::LeftHand, stops, 0.4).stops(Part::RightHand, stops, 0.3);
  b.stops(Part::Com, stops, 0.08).stops(Part::LeftFoot, stops, 0.1);
  b.noise(0.005, 5);
  return b;
}

TEST(MotionRhythm, PeriodAndBeatsFromTheStops) {
  for (double fps : {100.0, 120.0, 200.0}) {
    const auto b = pulsed(0.6, 0.45, 30.0, fps);
    const SpeedScale scale = speed_scale(b.curves(), 95);
    const BeatTrack beats = beats_from_motion(b.curves(), scale, 60, 200);
    EXPECT_NEAR(beats.period_s, 0.6, 0.01) << fps;
    ASSERT_GT(beats.times_s.size(), 40u);
    int on_stop = 0;
    for (double t : beats.times_s) {
      const double k = std::round((t - 0.45) / 0.6);
      on_stop += std::fabs(t - (0.45 + 0.6 * k)) < 0.03;
    }
    EXPECT_GE(on_stop, int(beats.times_s.size()) - 2) << fps;
    EXPECT_EQ(beats.local_period_s.size(), beats.times_s.size());
  }
}

TEST(MotionRhythm, NoPulseNoBeats) {
  SpeedCurveBuilder b(20.0, 120.0);
  b.constant(Part::LeftHand, 0.0, 20.0, 0.5).constant(Part::Com, 0.0, 20.0, 0.2);
  const BeatTrack beats = beats_from_motion(b.curves(), speed_scale(b.curves(), 95), 60, 200);
  EXPECT_TRUE(beats.times_s.empty());
}

TEST(MotionRhythm, TypedTempoTakesItsPhaseFromTheStillness) {
  const auto b = pulsed(0.6, 0.45, 20.0, 120.0);
  const SpeedScale scale = speed_scale(b.curves(), 95);
  const StillnessCurve still = stillness_curve(b.curves(), scale);
  const BeatTrack typed = beats_from_tempo(100.0, std::nullopt, 0.0, 20.0, &still);
  ASSERT_FALSE(typed.times_s.empty());
  EXPECT_NEAR(typed.period_s, 0.6, 1e-12);
  EXPECT_NEAR(std::remainder(typed.times_s[0] - 0.45, 0.6), 0.0, 0.03);
  EXPECT_GE(typed.times_s[0], 0.0);
  EXPECT_LT(typed.times_s[0], 0.6);
  const BeatTrack given = beats_from_tempo(100.0, 2.0, 0.0, 20.0, &still);
  EXPECT_NEAR(given.times_s[0], 0.2, 1e-9);  // the grid through 2.0 s, continued backwards
  EXPECT_TRUE(beats_from_tempo(0.0, std::nullopt, 0.0, 20.0).times_s.empty());
}

}  // namespace
}  // namespace kp
