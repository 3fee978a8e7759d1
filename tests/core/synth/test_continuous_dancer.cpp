// The dancer who rarely stops (synth/continuous_dance.h), measured on the generated joints: the
// hands keep moving on every beat except at phrase ends, slow down (without stopping) at the
// primitive boundaries of the truth, the pelvis dips on the beats, and a foot lands on each beat.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "motion_measures.h"
#include "synth/performance_synth.h"

namespace kp::synth {
namespace {

using test::body_speed;
using test::point;

SynthSettings continuous(uint64_t seed) {
  SynthSettings s;
  s.seed = seed;
  s.duration_s = 24.0;
  s.fps = 100.0;
  s.sample_rate = 22050.0;
  s.bpm = 100.0;
  s.dance.continuous = true;
  s.dance.decoys = 0;
  s.dance.hold_max_s = 0.4;
  s.dance.jitter_s = 0.0;
  return s;
}

TEST(ContinuousDancer, StopsOnlyAtPhraseEndsAndSlowsAtTheOtherBoundaries) {
  const Performance p = synthesize_performance(continuous(31));
  const auto& keys = p.dance.key_poses;
  ASSERT_GE(keys.size(), 8u);
  int stops = 0, dips = 0;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const bool last = i + 1 == keys.size();  // may be cut short by the end of the music
    const int beats = keys[i].beat_index - keys[i - 1].beat_index;
    if (!last) {
      EXPECT_GE(beats, 2);
    }
    EXPECT_LE(beats, 8);
    const double t = p.motion_time(keys[i].time_s);
    const double hands = body_speed(p.joints, t, "LeftHand") + body_speed(p.joints, t, "RightHand");
    if (keys[i].hold_s > 0) {
      ++stops;
      EXPECT_LT(hands, 0.02) << "stop at " << t;
      if (!last) {
        EXPECT_EQ((keys[i].beat_index - keys[0].beat_index) % 8, 0);
      }
    } else {
      ++dips;
      EXPECT_GT(hands, 0.02) << "dip at " << t << " must not be a stop";
    }
  }
  EXPECT_GE(stops, 2);
  EXPECT_GE(dips, stops);
  // Between boundaries the hands move on every beat.
  std::vector<int> boundary(p.beats_s.size(), 0);
  for (const auto& k : keys) boundary[std::size_t(k.beat_index)] = 1;
  int moving = 0, inner = 0;
  for (int b = keys.front().beat_index + 1; b < keys.back().beat_index; ++b) {
    if (boundary[std::size_t(b)]) continue;
    ++inner;
    const double t = p.beats_s[std::size_t(b)];
    moving += body_speed(p.joints, t, "LeftHand") + body_speed(p.joints, t, "RightHand") > 0.3;
  }
  EXPECT_GT(inner, 5);
  EXPECT_GE(moving, inner - 1);
}

TEST(ContinuousDancer, ThePelvisDipsOnTheBeatAndAFootLandsOnEachBeat) {
  const Performance p = synthesize_performance(continuous(32));
  const auto& keys = p.dance.key_poses;
  int lower = 0, checked = 0, landed = 0;
  for (int b = keys.front().beat_index + 2; b + 2 < keys.back().beat_index; ++b) {
    const double t = p.beats_s[std::size_t(b)], next = p.beats_s[std::size_t(b) + 1];
    const int f = test::frame_at(p.joints, t), g = test::frame_at(p.joints, 0.5 * (t + next));
    ++checked;
    lower += point(p.joints, f, "Hips").z() < point(p.joints, g, "Hips").z() - 0.005;
    const double feet =
        test::world_speed(p.joints, t, "LeftFoot") + test::world_speed(p.joints, t, "RightFoot");
    const double mid =
        test::world_speed(p.joints, 0.5 * (t + next) + 0.1 * (next - t), "LeftFoot") +
        test::world_speed(p.joints, 0.5 * (t + next) + 0.1 * (next - t), "RightFoot");
    landed += feet < 0.3 * mid;
  }
  EXPECT_GT(checked, 10);
  EXPECT_GE(lower, checked * 3 / 4);
  EXPECT_GE(landed, checked * 3 / 4);
}

TEST(ContinuousDancer, SameSeedSameDance) {
  const Performance a = synthesize_performance(continuous(33));
  const Performance b = synthesize_performance(continuous(33));
  EXPECT_EQ(a.markers.xyz, b.markers.xyz);
}

}  // namespace
}  // namespace kp::synth
