// A whole performance: deterministic per seed, gaps and noise where asked and nowhere else, the
// same dance at every frame rate, beats where the tempo map says, and clear errors for settings
// out of range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

#include "synth/performance_synth.h"
#include "synth/synthetic_set.h"

namespace kp::synth {
namespace {

SynthSettings small(uint64_t seed) {
  SynthSettings s;
  s.seed = seed;
  s.duration_s = 12.0;
  s.fps = 100.0;
  s.sample_rate = 22050.0;
  s.noise_mm = 0.5;
  s.gaps = 4;
  return s;
}

TEST(Performance, SameSeedGivesTheSamePerformanceAndAnotherSeedDoesNot) {
  const Performance a = synthesize_performance(small(9));
  const Performance b = synthesize_performance(small(9));
  const Performance c = synthesize_performance(small(10));
  EXPECT_EQ(a.music.samples, b.music.samples);
  ASSERT_EQ(a.markers.xyz.size(), b.markers.xyz.size());
  EXPECT_EQ(0, std::memcmp(a.markers.xyz.data(), b.markers.xyz.data(),
                           a.markers.xyz.size() * sizeof(float)));
  EXPECT_EQ(a.bvh.values, b.bvh.values);
  EXPECT_NE(a.music.samples, c.music.samples);
  EXPECT_NE(a.bvh.values, c.bvh.values);
}

TEST(Performance, NoiseLeavesTheDanceAloneAndHasTheRequestedSpread) {
  SynthSettings clean = small(12);
  clean.noise_mm = 0.0;
  clean.gaps = 0;
  SynthSettings noisy = clean;
  noisy.noise_mm = 2.0;
  const Performance a = synthesize_performance(clean);
  const Performance b = synthesize_performance(noisy);
  EXPECT_EQ(a.bvh.values, b.bvh.values);  // the same dancer
  EXPECT_EQ(a.music.samples, b.music.samples);
  double sum = 0.0, sq = 0.0;
  for (std::size_t i = 0; i < a.markers.xyz.size(); ++i) {
    const double d = (double(b.markers.xyz[i]) - a.markers.xyz[i]) * 1000.0;
    sum += d;
    sq += d * d;
  }
  const double n = double(a.markers.xyz.size());
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sq / n), 2.0, 0.05);
}

TEST(Performance, GapsAreNaNExactlyWhereTheTruthSays) {
  SynthSettings s = small(13);
  s.gaps = 7;
  s.gap_min_s = 0.05;
  s.gap_max_s = 0.3;
  const Performance p = synthesize_performance(s);
  ASSERT_EQ(p.gaps.size(), std::size_t(7));
  std::vector<uint8_t> expected(std::size_t(p.markers.frame_count) * 39, 0);
  for (const TruthGap& g : p.gaps) {
    const int m = p.markers.find_point(g.marker);
    ASSERT_GE(m, 0);
    EXPECT_GE(g.frame_count, int(0.05 * s.fps) - 1);
    EXPECT_LE(g.frame_count, int(0.3 * s.fps) + 1);
    EXPECT_NEAR(g.end_s - g.start_s, g.frame_count / s.fps, 1e-9);
    for (int f = g.first_frame; f < g.first_frame + g.frame_count; ++f)
      expected[std::size_t(f) * 39 + m] = 1;
  }
  for (int f = 0; f < p.markers.frame_count; ++f)
    for (int m = 0; m < 39; ++m)
      EXPECT_EQ(!p.markers.valid(f, m), expected[std::size_t(f) * 39 + m] == 1);
  // The skeleton has no gaps.
  for (float v : p.joints.xyz) ASSERT_FALSE(std::isnan(v));
}

TEST(Performance, TheDanceIsTheSameAtEveryFrameRate) {
  SynthSettings s = small(14);
  s.noise_mm = 0.0;
  s.gaps = 0;
  s.fps = 100.0;
  const Performance a = synthesize_performance(s);
  s.fps = 200.0;
  const Performance b = synthesize_performance(s);
  ASSERT_EQ(b.markers.frame_count, 2 * a.markers.frame_count);
  for (int f = 0; f < a.markers.frame_count; f += 7)
    for (int m = 0; m < 39; ++m)
      EXPECT_LT((a.markers.position(f, m) - b.markers.position(2 * f, m)).norm(), 1e-6f);
  ASSERT_EQ(a.dance.key_poses.size(), b.dance.key_poses.size());
}

TEST(Performance, BeatsFollowTheTempoMapOnBothClocks) {
  SynthSettings s = small(15);
  s.bpm = 80.0;
  s.accelerate_to_bpm = 120.0;
  s.intro_s = 1.0;
  s.offset_s = 0.25;
  s.duration_s = 30.0;
  const Performance p = synthesize_performance(s);
  const TempoMap map = TempoMap::ramp(80.0, 120.0, 1.0, 30.0);
  ASSERT_EQ(p.beats_audio_s.size(), p.beats_s.size());
  EXPECT_DOUBLE_EQ(p.beats_audio_s.front(), 1.0);
  for (std::size_t k = 0; k < p.beats_audio_s.size(); ++k) {
    EXPECT_NEAR(map.beats_between(1.0, p.beats_audio_s[k]), double(k), 1e-9);
    EXPECT_DOUBLE_EQ(p.beats_s[k], p.beats_audio_s[k] - 0.25);  // audio = motion + offset
  }
  EXPECT_LE(p.beats_audio_s.back(), 29.5 + 1e-9);
  // Key poses sit on beats of the motion clock.
  for (const TruthKeyPose& k : p.dance.key_poses)
    EXPECT_DOUBLE_EQ(p.motion_time(k.time_s), p.beats_s[std::size_t(k.beat_index)]);
}

TEST(Performance, SettingsOutOfRangeAreRejectedWithTheirName) {
  const auto message = [](SynthSettings s) {
    try {
      validate(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SynthSettings s;
  s.fps = 0.0;
  EXPECT_NE(message(s).find("frame rate"), std::string::npos);
  s = {};
  s.bpm = 1000.0;
  EXPECT_NE(message(s).find("BPM"), std::string::npos);
  s = {};
  s.intro_s = 40.0;
  EXPECT_NE(message(s).find("intro"), std::string::npos);
  s = {};
  s.tempo_map = "3:100,1:90";
  EXPECT_NE(message(s).find("tempo map"), std::string::npos);
  s = {};
  s.gap_min_s = 0.5;
  s.gap_max_s = 0.1;
  EXPECT_NE(message(s).find("gap"), std::string::npos);
  s = {};
  s.duration_s = 1200.0;
  s.fps = 1000.0;  // 1.2 million frames: more memory than a synthetic performance may take
  EXPECT_NE(message(s).find("frames"), std::string::npos);
  s = {};
  s.duration_s = 1200.0;
  s.sample_rate = 96000.0;
  EXPECT_NE(message(s).find("samples"), std::string::npos);
  EXPECT_EQ(message(SynthSettings{}), "");
}

TEST(SyntheticSet, SpansTheTempoAndFrameRateRangesWithBothTempoKinds) {
  const auto set = measurement_set(24);
  ASSERT_EQ(set.size(), std::size_t(24));
  double lo = 1e9, hi = 0;
  int accelerating = 0;
  std::set<double> rates;
  for (const SynthSettings& s : set) {
    EXPECT_NO_THROW(validate(s));
    EXPECT_GE(s.seed, kMeasurementFirstSeed);
    lo = std::min(lo, s.bpm);
    hi = std::max(hi, s.accelerate_to_bpm.value_or(s.bpm));
    accelerating += s.accelerate_to_bpm.has_value();
    rates.insert(s.fps);
    EXPECT_GT(s.gaps, 0);
    EXPECT_GT(s.noise_mm, 0.0);
  }
  EXPECT_LE(lo, 71.0);
  EXPECT_GE(hi, 139.0);
  EXPECT_LE(hi, 140.0 + 1e-9);
  EXPECT_EQ(accelerating, 12);
  EXPECT_EQ(rates, (std::set<double>{100.0, 120.0, 150.0, 200.0}));
}

}  // namespace
}  // namespace kp::synth
