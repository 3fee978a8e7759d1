#include "eval/key_pose_matching.h"

#include <gtest/gtest.h>

namespace kp {
namespace {

TEST(KeyPoseMatching, PaperTableOneCounts) {
  // Table 1's baseline row: 13 detected, 8 of 9 found, 5 false.
  std::vector<double> ref, det;
  for (int i = 0; i < 9; ++i) ref.push_back(2.0 * i + 1.0);
  for (int i = 0; i < 8; ++i) det.push_back(ref[i] + (i % 2 ? 0.05 : -0.05));
  for (int i = 0; i < 5; ++i) det.push_back(2.0 * i + 2.0);  // half-way between: false
  const KeyPoseScore s = score_keyposes(det, ref, 0.176);
  EXPECT_EQ(s.detected_count, 13);
  EXPECT_EQ(s.hits, 8);
  EXPECT_EQ(s.false_detections, 5);
  EXPECT_EQ(s.misses, 1);
  EXPECT_NEAR(s.detection_rate, 8.0 / 9.0, 1e-12);
  EXPECT_NEAR(s.precision, 8.0 / 13.0, 1e-12);
  EXPECT_NEAR(s.f1, 16.0 / 22.0, 1e-12);
  EXPECT_EQ(s.match[0], 0);
  EXPECT_EQ(s.match[8], -1);
}

TEST(KeyPoseMatching, OneToOneEvenWhenTwoDetectionsAreNearOneReference) {
  const KeyPoseScore s = score_keyposes({1.0, 1.05, 1.9}, {1.02, 2.0}, 0.15);
  EXPECT_EQ(s.hits, 2);
  EXPECT_EQ(s.false_detections, 1);
  // The best matching uses 1.0 for 1.02 and leaves 1.05 unmatched (1.9 takes 2.0).
  EXPECT_EQ(s.match[0], 0);
  EXPECT_EQ(s.match[1], -1);
  EXPECT_EQ(s.match[2], 1);
}

TEST(KeyPoseMatching, GreedyInTimeOrderIsMaximal) {
  // A nearest-first greedy would pair 1.1 with 1.0 and then miss 1.2; time order matches both.
  const KeyPoseScore s = score_keyposes({1.0, 1.2}, {1.1, 1.31}, 0.12);
  EXPECT_EQ(s.hits, 2);
}

TEST(KeyPoseMatching, ToleranceIsInclusiveAndEmptyInputsScoreZero) {
  EXPECT_EQ(score_keyposes({1.25}, {1.0}, 0.25).hits, 1);
  EXPECT_EQ(score_keyposes({1.2501}, {1.0}, 0.25).hits, 0);
  const KeyPoseScore e = score_keyposes({}, {}, 0.1);
  EXPECT_EQ(e.f1, 0.0);
  EXPECT_EQ(score_keyposes({}, {1.0}, 0.1).misses, 1);
  EXPECT_DOUBLE_EQ(default_keypose_tolerance(0.704), 0.176);
}

TEST(KeyPoseMatching, UnsortedInputsGiveTheSameScore) {
  const auto a = score_keyposes({3.0, 1.0, 2.0}, {2.05, 0.95}, 0.1);
  EXPECT_EQ(a.hits, 2);
  EXPECT_EQ(a.match[0], -1);
  EXPECT_EQ(a.match[1], 1);
  EXPECT_EQ(a.match[2], 0);
}

}  // namespace
}  // namespace kp
