// Choreographies of repeated phrases and the second dancer, measured on the generated joint clip:
// every repetition of a movement class is the same movement in the body frame (mirrored ones with
// left and right swapped), wherever the dancer stands; the truth's primitives tile the key poses;
// the second dancer's body is of other proportions and arrives at each key pose exactly as late
// as the truth says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "motion_measures.h"
#include "synth/performance_synth.h"
#include "synth/structure_set.h"

namespace kp::synth {
namespace {

using test::body_speed;
using test::in_body_frame;

SynthSettings phrase_settings(uint64_t seed) {
  SynthSettings s = phrase_set(1, seed, PhraseSetKind::Steady, 45.0).front();
  s.noise_mm = 0.0;
  s.gaps = 0;
  return s;
}

// Left and right wrist in the body frame at fraction u of the primitive, mirrored on request.
Eigen::Vector3d wrist_at(const Performance& p, const TruthPrimitive& q, double u, int side,
                         bool mirror) {
  const int frame = test::frame_at(p.joints, p.motion_time(q.start_s + u * (q.end_s - q.start_s)));
  const int s = mirror ? 1 - side : side;
  Eigen::Vector3d w = in_body_frame(p.joints, frame, s == 0 ? "LeftHand" : "RightHand");
  if (mirror) w.x() = -w.x();
  return w;
}

TEST(PhrasePerformance, PrimitivesTileTheKeyPosesAndMostClassesRecur) {
  const Performance p = synthesize_performance(phrase_settings(504));
  ASSERT_EQ(p.primitives.size() + 1, p.dance.key_poses.size());
  std::map<std::string, int> count;
  int mirrored = 0;
  for (std::size_t i = 0; i < p.primitives.size(); ++i) {
    EXPECT_EQ(p.primitives[i].first_beat, p.dance.key_poses[i].beat_index);
    EXPECT_EQ(p.primitives[i].last_beat, p.dance.key_poses[i + 1].beat_index);
    ++count[p.primitives[i].label];
    mirrored += p.primitives[i].mirrored;
  }
  // Phrases danced less often are likelier to come next, so most classes recur (a phrase first
  // danced near the end may not).
  EXPECT_GE(count.size(), std::size_t(4));
  std::size_t recurring = 0;
  for (const auto& [label, n] : count) recurring += n >= 2;
  EXPECT_GE(2 * recurring, count.size());
  EXPECT_GT(mirrored, 0);
  // Labels in order of first appearance, never mirrored the first time.
  std::map<std::string, bool> seen;
  char next = 'A';
  for (const TruthPrimitive& q : p.primitives) {
    if (seen.count(q.label)) continue;
    seen[q.label] = true;
    EXPECT_EQ(q.label, std::string(1, next++));
    EXPECT_FALSE(q.mirrored) << q.label;
  }
  EXPECT_EQ(structure_string(p.primitives).size(),
            p.primitives.size() * 2 - 1 + std::size_t(mirrored));
}

TEST(PhrasePerformance, RepeatsAreTheSameMovementInTheBodyFrameAndDifferentClassesAreNot) {
  const Performance p = synthesize_performance(phrase_settings(502));
  std::map<std::string, const TruthPrimitive*> first;
  double same_worst = 0.0;
  for (const TruthPrimitive& q : p.primitives) {
    const auto [it, added] = first.emplace(q.label, &q);
    if (added) continue;
    for (double u : {0.0, 0.5, 1.0})
      for (int side = 0; side < 2; ++side) {
        const Eigen::Vector3d a = wrist_at(p, *it->second, u, side, false);
        const Eigen::Vector3d b = wrist_at(p, q, u, side, q.mirrored);
        same_worst = std::max(same_worst, (a - b).norm());
      }
  }
  EXPECT_LT(same_worst, 0.08);  // jitter and holds move the samples a little, nothing more
  for (const auto& [la, a] : first)
    for (const auto& [lb, b] : first) {
      if (la >= lb) continue;
      double d = 0.0;
      for (int side = 0; side < 2; ++side)
        d += (wrist_at(p, *a, 1.0, side, false) - wrist_at(p, *b, 1.0, side, false)).norm() +
             (wrist_at(p, *a, 0.0, side, false) - wrist_at(p, *b, 0.0, side, false)).norm();
      EXPECT_GT(d, 0.3) << la << " and " << lb;
    }
}

TEST(PhrasePerformance, KeyPosesAreStops) {
  SynthSettings s = phrase_settings(503);
  s.dance.jitter_s = 0.0;
  const Performance p = synthesize_performance(s);
  for (const TruthKeyPose& k : p.dance.key_poses) {
    EXPECT_LT(body_speed(p.joints, p.motion_time(k.time_s), "LeftHand"), 0.02);
    EXPECT_LT(body_speed(p.joints, p.motion_time(k.time_s), "RightHand"), 0.02);
  }
}

TEST(SecondDancer, OtherProportionsAndArrivalsLateByTheTruthsErrors) {
  const auto [sa, sb] = comparison_set(1, 601, 30.0).front();
  const Performance a = synthesize_performance(sa);
  const Performance b = synthesize_performance(sb);
  ASSERT_EQ(a.dance.key_poses.size(), b.dance.key_poses.size());
  ASSERT_EQ(b.timing_errors_s.size(), b.dance.key_poses.size());
  EXPECT_EQ(a.music.samples, b.music.samples);  // the same music
  EXPECT_TRUE(a.timing_errors_s.empty());
  const auto length = [](const Performance& p, const char* x, const char* y) {
    return (test::point(p.joints, 0, x) - test::point(p.joints, 0, y)).norm();
  };
  EXPECT_NEAR(length(b, "LeftArm", "LeftForeArm") / length(a, "LeftArm", "LeftForeArm"), 1.12,
              1e-4);
  EXPECT_NEAR(length(b, "LeftUpLeg", "LeftLeg") / length(a, "LeftUpLeg", "LeftLeg"), 1.08, 1e-4);
  double largest = 0.0;
  for (std::size_t k = 0; k < a.dance.key_poses.size(); ++k) {
    const double e = b.timing_errors_s[k];
    largest = std::max(largest, std::abs(e));
    EXPECT_LE(std::abs(e), 2 * sb.second_dancer->timing_error_s + 1e-12);
    // B's wrist at (A's stop + e), scaled about the shoulder, is where A's is at A's stop.
    const TruthKeyPose& ka = a.dance.key_poses[k];
    const double ta = a.motion_time(ka.part_times_s[0]);
    EXPECT_NEAR(b.dance.key_poses[k].part_times_s[0] - ka.part_times_s[0], e, 1e-12);
    const int fa = test::frame_at(a.joints, ta);
    const int fb = test::frame_at(b.joints, a.joints.start_time_s + fa / sa.fps + e);
    const Eigen::Vector3d wa =
        in_body_frame(a.joints, fa, "LeftHand") - in_body_frame(a.joints, fa, "LeftArm");
    const Eigen::Vector3d wb =
        in_body_frame(b.joints, fb, "LeftHand") - in_body_frame(b.joints, fb, "LeftArm");
    EXPECT_LT((wa * 1.12 - wb).norm(), 0.01) << "key pose " << k;
  }
  EXPECT_GT(largest, 0.02);
}

// FNV-1a of an array's bytes.
template <class T>
uint64_t checksum(const std::vector<T>& v) {
  uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t i = 0; i < v.size() * sizeof(T); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

TEST(PhrasePerformance, PerformancesWithoutTheNewOptionsAreAsTheyWere) {
  // The held-out sets depend on every existing seed and setting generating exactly what it did:
  // these are the checksums of the performance below as generated before phrases and the second
  // dancer existed (the files `keypose synth --seed 5 --duration 12 --noise 0.5 --gaps 3` wrote
  // then and writes now are byte-identical).
  SynthSettings s;
  s.seed = 5;
  s.duration_s = 12.0;
  s.noise_mm = 0.5;
  s.gaps = 3;
  const Performance p = synthesize_performance(s);
  EXPECT_EQ(checksum(p.markers.xyz), 2749654918826113465ull);
  EXPECT_EQ(checksum(p.bvh.values), 17123780537302534319ull);
  EXPECT_EQ(checksum(p.music.samples), 6076841527770151949ull);
  EXPECT_TRUE(p.primitives.empty());
  EXPECT_TRUE(p.timing_errors_s.empty());
}

}  // namespace
}  // namespace kp::synth
