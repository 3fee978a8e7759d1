// The tempo map: beats exactly where the integral of BPM says, for constant and changing tempo.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "synth/tempo_map.h"

namespace kp::synth {
namespace {

TEST(TempoMap, ConstantTempoPlacesBeatsEveryPeriodWithoutDrift) {
  const TempoMap map = TempoMap::constant(96.0);
  const auto beats = map.beat_times(1.5, 601.5);
  ASSERT_EQ(beats.size(), std::size_t(961));  // 600 s at 1.6 beats/s, both ends included
  for (std::size_t k = 0; k < beats.size(); ++k) EXPECT_NEAR(beats[k], 1.5 + k * 0.625, 1e-9);
}

TEST(TempoMap, LinearAccelerandoMatchesTheClosedForm) {
  // BPM(t) = 80 + 40 t / 60 over a minute: beats elapsed = (80 t + 40 t^2 / 120) / 60.
  const TempoMap map = TempoMap::ramp(80.0, 120.0, 0.0, 60.0);
  const auto beats = map.beat_times(0.0, 60.0);
  EXPECT_EQ(beats.size(), std::size_t(101));  // 100 beats elapse over the minute
  for (std::size_t k = 0; k < beats.size(); ++k) {
    const double t = beats[k];
    EXPECT_NEAR((80.0 * t + 40.0 * t * t / 120.0) / 60.0, double(k), 1e-9);
  }
  // Periods shrink as the music speeds up.
  EXPECT_GT(beats[1] - beats[0], beats[100] - beats[99]);
  EXPECT_NEAR(beats[1] - beats[0], 60.0 / 80.0, 0.01);
  EXPECT_NEAR(beats[100] - beats[99], 60.0 / 120.0, 0.01);
}

TEST(TempoMap, PiecewiseMapHoldsOutsideItsNodesAndInvertsItsIntegral) {
  const TempoMap map = TempoMap::parse("5:90,20:120,30:100");
  EXPECT_EQ(map.bpm_at(0.0), 90.0);
  EXPECT_EQ(map.bpm_at(40.0), 100.0);
  EXPECT_NEAR(map.bpm_at(12.5), 105.0, 1e-12);
  EXPECT_FALSE(map.is_constant());
  for (double from : {0.0, 4.0, 17.0, 29.0})
    for (double beats : {0.5, 3.0, 17.25, 60.0})
      EXPECT_NEAR(map.beats_between(from, map.time_after_beats(from, beats)), beats, 1e-9);
}

TEST(TempoMap, RejectsMalformedMaps) {
  EXPECT_THROW(TempoMap::parse(""), std::invalid_argument);
  EXPECT_THROW(TempoMap::parse("5:90,3:100"), std::invalid_argument);  // times go back
  EXPECT_THROW(TempoMap::parse("5:0"), std::invalid_argument);         // absurd BPM
  EXPECT_THROW(TempoMap::parse("5-90"), std::invalid_argument);        // no colon
  EXPECT_THROW(TempoMap::parse("5:90x"), std::invalid_argument);       // trailing text
  EXPECT_THROW(TempoMap::parse("nan:90"), std::invalid_argument);
}

}  // namespace
}  // namespace kp::synth
