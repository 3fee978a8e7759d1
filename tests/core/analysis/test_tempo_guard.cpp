#include "analysis/tempo_guard.h"

#include <gtest/gtest.h>

#include "speed_curve_builder.h"

namespace kp {
namespace {

using test::beats_every;
using test::SpeedCurveBuilder;

// Key poses on beats 0, 1, 3, 4, 5, 7, ... of a 0.5 s grid (odd and even beats alike); one hand
// also pauses alone on some off-beats (quarter past), as dancers do.
SpeedCurveBuilder dance() {
  SpeedCurveBuilder b(20.0, 120.0);
  std::vector<double> k;
  for (int i = 0; i < 36; ++i)
    if (i % 4 != 2) k.push_back(1.0 + 0.5 * i);
  b.stops(Part::LeftHand, k, 0.4).stops(Part::RightHand, k, 0.4).stops(Part::Com, k, 0.1);
  b.stops(Part::LeftFoot, k, 0.1);
  return b;
}

TEST(TempoGuard, DoublesABeatGridAtHalfTheTempo) {
  const auto b = dance();
  const SpeedScale scale = speed_scale(b.curves(), 95);
  bool doubled = false;
  const BeatTrack half = beats_every(1.0, 1.0, 18.0);
  const BeatTrack out = guard_half_tempo(b.curves(), scale, half, Parameters(), &doubled);
  EXPECT_TRUE(doubled);
  ASSERT_EQ(out.times_s.size(), 2 * half.times_s.size() - 1);
  EXPECT_DOUBLE_EQ(out.times_s[1], 1.5);
  EXPECT_DOUBLE_EQ(out.period_s, 0.5);
  EXPECT_DOUBLE_EQ(out.local_period_s[3], 0.5);
  EXPECT_DOUBLE_EQ(out.bpm, 120.0);
}

// The bars stay where the music has them: three music beats to the bar are six dance beats.
TEST(TempoGuard, ADoubledGridKeepsItsBars) {
  const auto b = dance();
  const SpeedScale scale = speed_scale(b.curves(), 95);
  BeatTrack half = beats_every(1.0, 1.0, 18.0);
  half.meter = 3;
  for (std::size_t k = 1; k < half.times_s.size(); k += 3)
    half.downbeats_s.push_back(half.times_s[k]);
  bool doubled = false;
  const BeatTrack out = guard_half_tempo(b.curves(), scale, half, Parameters(), &doubled);
  ASSERT_TRUE(doubled);
  EXPECT_EQ(out.meter, 6);
  EXPECT_EQ(out.downbeats_s, half.downbeats_s);
}

TEST(TempoGuard, KeepsTheRightTempoDespiteOffBeatPauses) {
  auto b = dance();
  for (double t = 1.25; t < 18.0; t += 2.0) b.stroke(Part::RightHand, t - 0.2, t, 0.05);
  const SpeedScale scale = speed_scale(b.curves(), 95);
  bool doubled = true;
  const BeatTrack right = beats_every(0.5, 1.0, 18.5);
  const BeatTrack out = guard_half_tempo(b.curves(), scale, right, Parameters(), &doubled);
  EXPECT_FALSE(doubled);
  EXPECT_EQ(out.times_s, right.times_s);
}

}  // namespace
}  // namespace kp
