// The synthetic dancer, measured on the generated joint clip: key poses really are stops, decoys
// really are walking moments, sloppy stops and timing jitter are what the truth says, and no
// other beat looks like a key pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "motion_measures.h"
#include "synth/performance_synth.h"
#include "synth/skeleton_rig.h"

namespace kp::synth {
namespace {

using test::body_speed;
using test::com_speed;
using test::world_speed;

constexpr double kStill = 0.02;  // m/s

double feet_speed(const MotionClip& j, double t) {
  return std::max(world_speed(j, t, "LeftFoot"), world_speed(j, t, "RightFoot"));
}

SynthSettings exact_settings(uint64_t seed, double bpm, double fps) {
  SynthSettings s;
  s.seed = seed;
  s.duration_s = 40.0;
  s.bpm = bpm;
  s.fps = fps;
  s.dance.jitter_s = 0.0;
  s.dance.sloppy_probability = 0.0;
  s.dance.decoys = 2;
  return s;
}

class DancerAtTempo : public ::testing::TestWithParam<std::tuple<uint64_t, double, double>> {};

TEST_P(DancerAtTempo, KeyPosesAreStopsOfEveryPartWithMovementBetween) {
  const auto [seed, bpm, fps] = GetParam();
  const Performance p = synthesize_performance(exact_settings(seed, bpm, fps));
  const MotionClip& j = p.joints;
  ASSERT_GE(p.dance.key_poses.size(), std::size_t(8));
  for (const TruthKeyPose& k : p.dance.key_poses) {
    const double t = p.motion_time(k.time_s);
    EXPECT_EQ(k.parts.size(), std::size_t(4));
    EXPECT_LT(body_speed(j, t, "LeftHand"), kStill) << "key pose at " << t;
    EXPECT_LT(body_speed(j, t, "RightHand"), kStill) << "key pose at " << t;
    EXPECT_LT(feet_speed(j, t), kStill) << "key pose at " << t;
    EXPECT_LT(com_speed(j, t), kStill) << "key pose at " << t;
  }
  // Between two key poses each hand moves clearly (the paper's peak between two minima).
  for (std::size_t i = 0; i + 1 < p.dance.key_poses.size(); ++i) {
    const double a = p.motion_time(p.dance.key_poses[i].time_s);
    const double b = p.motion_time(p.dance.key_poses[i + 1].time_s);
    for (const char* hand : {"LeftHand", "RightHand"}) {
      double peak = 0.0;
      for (double t = a; t < b; t += 1.0 / fps) peak = std::max(peak, body_speed(j, t, hand));
      EXPECT_GT(peak, 0.15) << hand << " between " << a << " and " << b;
    }
  }
}

TEST_P(DancerAtTempo, DecoysKeepFeetAndBodyFrameHandsStillWhileTheBodyTravels) {
  const auto [seed, bpm, fps] = GetParam();
  const Performance p = synthesize_performance(exact_settings(seed, bpm, fps));
  ASSERT_EQ(p.dance.decoys.size(), std::size_t(2));
  for (const TruthDecoy& d : p.dance.decoys) {
    const double t = p.motion_time(d.time_s);
    EXPECT_LT(body_speed(p.joints, t, "LeftHand"), kStill);
    EXPECT_LT(body_speed(p.joints, t, "RightHand"), kStill);
    EXPECT_LT(feet_speed(p.joints, t), kStill);
    EXPECT_GT(com_speed(p.joints, t), 0.15) << "decoy at " << t;
    // The hands travel with the body in the world: still only in the body frame.
    EXPECT_GT(world_speed(p.joints, t, "LeftHand"), 0.15);
  }
}

TEST_P(DancerAtTempo, NoOtherBeatHasTwoStillLimbGroupsAndAStillCentreOfMass) {
  const auto [seed, bpm, fps] = GetParam();
  const Performance p = synthesize_performance(exact_settings(seed, bpm, fps));
  std::set<int> special;
  for (const TruthKeyPose& k : p.dance.key_poses) special.insert(k.beat_index);
  for (const TruthDecoy& d : p.dance.decoys) special.insert(d.beat_index);
  int checked = 0;
  for (std::size_t b = 0; b < p.beats_s.size(); ++b) {
    if (special.count(int(b))) continue;
    const double t = p.beats_s[b];
    const int still_groups = (body_speed(p.joints, t, "LeftHand") < 0.05) +
                             (body_speed(p.joints, t, "RightHand") < 0.05) +
                             (feet_speed(p.joints, t) < 0.05);
    const bool com_still = com_speed(p.joints, t) < 0.05;
    EXPECT_FALSE(still_groups >= 2 && com_still)
        << "beat " << b << " at " << t << " looks like a key pose";
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

INSTANTIATE_TEST_SUITE_P(Tempi, DancerAtTempo,
                         ::testing::Values(std::make_tuple(uint64_t(3), 70.0, 100.0),
                                           std::make_tuple(uint64_t(4), 100.0, 120.0),
                                           std::make_tuple(uint64_t(5), 140.0, 200.0)));

TEST(Dancer, KeyPosesAreStopsOnTheMotionClockWithOffsetAndDrift) {
  SynthSettings s = exact_settings(22, 110.0, 120.0);
  s.offset_s = 0.3;
  s.drift_ppm = 2000.0;  // 80 ms by the end of 40 s: several frames
  const Performance p = synthesize_performance(s);
  for (std::size_t k = 0; k < p.beats_s.size(); ++k)
    EXPECT_NEAR(p.beats_s[k], (p.beats_audio_s[k] - 0.3) / 1.002, 1e-12);
  for (const TruthKeyPose& k : p.dance.key_poses) {
    const double t = p.motion_time(k.time_s);
    EXPECT_LT(body_speed(p.joints, t, "LeftHand"), kStill) << t;
    EXPECT_LT(body_speed(p.joints, t, "RightHand"), kStill) << t;
    EXPECT_LT(com_speed(p.joints, t), kStill) << t;
  }
}

TEST(Dancer, SloppyStopsLeaveOneArmMovingThroughTheKeyPose) {
  SynthSettings s = exact_settings(21, 96.0, 120.0);
  s.dance.sloppy_probability = 1.0;
  const Performance p = synthesize_performance(s);
  int sloppy = 0;
  for (const TruthKeyPose& k : p.dance.key_poses) {
    if (k.sloppy_part.empty()) continue;
    ++sloppy;
    const double t = p.motion_time(k.time_s);
    const bool left = k.sloppy_part == "left_hand";
    EXPECT_GT(body_speed(p.joints, t, left ? "LeftHand" : "RightHand"), 0.1) << "at " << t;
    EXPECT_LT(body_speed(p.joints, t, left ? "RightHand" : "LeftHand"), kStill) << "at " << t;
    EXPECT_EQ(std::count(k.parts.begin(), k.parts.end(), k.sloppy_part), 0);
    EXPECT_EQ(k.parts.size(), std::size_t(3));
  }
  // Every key pose but the first and the last is sloppy.
  EXPECT_EQ(sloppy, int(p.dance.key_poses.size()) - 2);
}

TEST(Dancer, JitterMovesEachPartsStopByItsRecordedAmount) {
  SynthSettings s = exact_settings(31, 90.0, 200.0);
  s.dance.jitter_s = 0.03;
  s.dance.hold_max_s = 0.0;  // instantaneous stops: the speed minimum is the stop
  const Performance p = synthesize_performance(s);
  std::vector<double> errors;
  // The last key pose begins the final stillness, so it has no single speed minimum.
  for (std::size_t i = 0; i + 1 < p.dance.key_poses.size(); ++i) {
    const TruthKeyPose& k = p.dance.key_poses[i];
    for (std::size_t q = 0; q < k.parts.size(); ++q) {
      if (k.parts[q] != "left_hand" && k.parts[q] != "right_hand") continue;
      const char* joint = k.parts[q] == "left_hand" ? "LeftHand" : "RightHand";
      const double stop = p.motion_time(k.part_times_s[q]);
      // The speed minimum within +-0.1 s of the recorded stop is at the recorded stop.
      double best_t = stop, best = 1e9;
      for (double t = stop - 0.1; t <= stop + 0.1; t += 1.0 / s.fps) {
        const double v = body_speed(p.joints, t, joint);
        if (v < best) best = v, best_t = t;
      }
      EXPECT_NEAR(best_t, stop, 1.5 / s.fps);
      errors.push_back(stop - p.motion_time(k.time_s));
    }
  }
  ASSERT_GT(errors.size(), std::size_t(20));
  const double mean = std::accumulate(errors.begin(), errors.end(), 0.0) / double(errors.size());
  double var = 0.0;
  for (double e : errors) var += (e - mean) * (e - mean);
  const double sd = std::sqrt(var / double(errors.size()));
  EXPECT_GT(sd, 0.015);  // truncated at 2.5 s.d.: about 0.9 of 0.03
  EXPECT_LT(sd, 0.04);
  for (double e : errors) EXPECT_LE(std::abs(e), 2.5 * 0.03 + 1e-9);
}

TEST(Dancer, KeyPosesComeEveryPhraseOfTheChosenLength) {
  for (const auto& [shortest, longest] : {std::pair{3, 5}, std::pair{6, 8}, std::pair{1, 1}}) {
    SynthSettings s = exact_settings(61, 120.0, 100.0);
    s.dance.decoys = 0;
    s.dance.phrase_min_beats = shortest;
    s.dance.phrase_max_beats = longest;
    const Performance p = synthesize_performance(s);
    int outside = 0;
    for (std::size_t i = 1; i < p.dance.key_poses.size(); ++i) {
      const int beats = p.dance.key_poses[i].beat_index - p.dance.key_poses[i - 1].beat_index;
      outside += beats < shortest || beats > longest;
    }
    EXPECT_LE(outside, 1) << shortest << ":" << longest;  // only the last phrase may be cut
    for (const TruthKeyPose& k : p.dance.key_poses) {
      EXPECT_LT(body_speed(p.joints, p.motion_time(k.time_s), "LeftHand"), kStill);
      EXPECT_LT(com_speed(p.joints, p.motion_time(k.time_s)), kStill);
    }
  }
}

TEST(Dancer, TargetsStayWithinReachSoPlantedFeetNeverSlide) {
  const SkeletonRig rig;
  for (uint64_t seed = 40; seed < 52; ++seed) {
    SynthSettings s = exact_settings(seed, 70.0 + 6.0 * double(seed - 40), 100.0);
    s.duration_s = 60.0;
    s.dance.decoys = 4;
    s.dance.jitter_s = 0.02;
    s.dance.sloppy_probability = 0.2;
    const Performance p = synthesize_performance(s);
    int unreachable = 0;
    for (double t = 0.0; t < s.duration_s; t += 0.01)
      unreachable += rig.solve(p.dance.pose_at(t)).unreachable_targets;
    EXPECT_EQ(unreachable, 0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace kp::synth
