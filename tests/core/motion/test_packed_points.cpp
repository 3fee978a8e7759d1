// The packed form of a clip's positions (core/motion/packed_points.h): every value back within
// half a step of 1/20 mm, gaps kept, wide ranges and infinities kept exactly as floats, and the
// reading paths (position, valid, read_frames, a cut, a written C3D) the same whether packed or
// not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "annotation/motion_export.h"
#include "motion/c3d_writer.h"
#include "motion/motion_file.h"
#include "motion/packed_points.h"
#include "motion_test_data.h"
#include "synth/performance_synth.h"

namespace kp {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A clip of `points` wandering points (a walk of up to 2 cm a frame around 1 m) with gaps.
MotionClip walking_clip(int frames, int points, unsigned seed) {
  MotionClip clip;
  clip.frame_rate = 120.0;
  clip.frame_count = frames;
  for (int p = 0; p < points; ++p) clip.point_names.push_back("P" + std::to_string(p));
  clip.xyz.resize(std::size_t(frames) * points * 3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> step(-0.02f, 0.02f);
  std::vector<float> at(std::size_t(points) * 3, 1.0f);
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < points * 3; ++i) {
      at[std::size_t(i)] += step(rng);
      clip.xyz[std::size_t(f) * points * 3 + i] = at[std::size_t(i)];
    }
  for (int f = 10; f < 30; ++f)  // a gap in point 1
    for (int a = 0; a < 3; ++a) clip.xyz[(std::size_t(f) * points + 1) * 3 + a] = kNaN;
  return clip;
}

TEST(PackedPoints, EveryValueComesBackWithinHalfAStep) {
  const MotionClip open = walking_clip(1000, 5, 1);
  MotionClip packed = open;
  packed.pack();
  ASSERT_TRUE(packed.xyz.empty());
  ASSERT_TRUE(packed.has_positions());
  EXPECT_LT(packed.packed.bytes(), open.xyz.size() * sizeof(float) * 6 / 10);
  float worst = 0.0f;
  for (int f = 0; f < open.frame_count; ++f)
    for (int p = 0; p < open.point_count(); ++p) {
      ASSERT_EQ(packed.valid(f, p), open.valid(f, p)) << f << " " << p;
      if (!open.valid(f, p)) {
        EXPECT_TRUE(std::isnan(packed.position(f, p).y()));
        continue;
      }
      worst = std::max(worst, (packed.position(f, p) - open.position(f, p)).cwiseAbs().maxCoeff());
    }
  EXPECT_LE(worst, PackedPoints::kMaxStepM / 2 * 1.01f);
  EXPECT_GT(worst, 0.0f);  // packing is not the identity: the test sees the quantisation
}

TEST(PackedPoints, ReadFramesAcrossBlocksMatchesPositions) {
  MotionClip clip = walking_clip(300, 4, 2);
  clip.pack();
  // From inside one block to inside another, two points from the middle.
  const int first = 50, frames = 100;
  std::vector<float> rows(std::size_t(frames) * 2 * 3);
  clip.read_frames(first, frames, 1, 2, rows.data());
  for (int f = 0; f < frames; ++f)
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3f want = clip.position(first + f, 1 + k);
      for (int a = 0; a < 3; ++a) {
        const float got = rows[(std::size_t(f) * 2 + k) * 3 + a];
        if (std::isnan(want(a)))
          EXPECT_TRUE(std::isnan(got));
        else
          EXPECT_EQ(got, want(a));
      }
    }
  MotionClip unpacked = clip;
  unpacked.unpack();
  ASSERT_TRUE(unpacked.packed.empty());
  ASSERT_TRUE(unpacked.has_positions());
  for (int f = 0; f < 300; f += 13)
    for (int p = 0; p < 4; ++p)
      if (clip.valid(f, p)) {
        EXPECT_EQ(unpacked.position(f, p), clip.position(f, p));
      }
  EXPECT_THROW(clip.read_frames(250, 51, 0, 1, rows.data()), std::out_of_range);
  EXPECT_THROW(clip.read_frames(0, 1, 3, 2, rows.data()), std::out_of_range);
}

TEST(PackedPoints, WideRangesAndInfinitiesAreKeptExactly) {
  MotionClip open;
  open.frame_rate = 100.0;
  open.frame_count = 130;  // two full blocks and a short one
  open.point_names = {"A", "B"};
  open.xyz.assign(std::size_t(open.frame_count) * 2 * 3, 0.5f);
  // A: a jump of 40 m (a ghost marker) in the first block; B: an infinity in the third.
  open.xyz[(5 * 2 + 0) * 3 + 2] = 40.123457f;
  open.xyz[(129 * 2 + 1) * 3 + 0] = std::numeric_limits<float>::infinity();
  open.xyz[(100 * 2 + 1) * 3 + 1] = 1e-3f;
  MotionClip packed = open;
  packed.pack();
  EXPECT_EQ(packed.position(5, 0).z(), 40.123457f);
  EXPECT_EQ(packed.position(6, 0).z(), 0.5f);
  EXPECT_TRUE(std::isinf(packed.position(129, 1).x()));
  EXPECT_NEAR(packed.position(100, 1).y(), 1e-3f, PackedPoints::kMaxStepM / 2);
  EXPECT_NEAR(packed.position(64, 0).z(), 0.5f, 1e-7f);  // a constant block stays constant
}

TEST(PackedPoints, AnHourOfPointsWouldHoldHalfTheMemory) {
  const MotionClip open = walking_clip(PackedPoints::kBlockFrames * 40, 39, 3);
  MotionClip packed = open;
  packed.pack();
  const double ratio = double(packed.packed.bytes()) / double(open.xyz.size() * sizeof(float));
  EXPECT_LT(ratio, 0.56);  // 2 bytes a value and 12 a block's coding of 64 values
  EXPECT_GT(ratio, 0.5);
}

TEST(PackedPoints, ACopyOfAPackedClipReadsTheSameAfterTheOriginalIsGone) {
  const MotionClip open = walking_clip(PackedPoints::kBlockFrames * 3 + 5, 4, 4);
  auto original = std::make_unique<MotionClip>(open);
  original->pack();
  MotionClip copy = *original;
  copy.events.push_back({"Key pose", "General", 0.5});  // what the C3D export adds to a copy
  original.reset();
  ASSERT_TRUE(copy.has_positions());
  for (int f = 0; f < copy.frame_count; ++f)
    for (int p = 0; p < copy.point_count(); ++p) {
      ASSERT_EQ(copy.valid(f, p), open.valid(f, p)) << f << " " << p;
      if (!open.valid(f, p)) continue;
      EXPECT_NEAR((copy.position(f, p) - open.position(f, p)).norm(), 0.0, PackedPoints::kMaxStepM);
    }
}

TEST(PackedPoints, ALoadedClipIsPackedAndReadsAsTheFileWrote) {
  // A generated performance's markers written as a C3D, read back: packed, within half a step of
  // the floats written (in millimetres the C3D holds float32), and a cut and a rewritten C3D
  // made from the packed clip agree with it.
  synth::SynthSettings settings;
  settings.duration_s = 4.0;
  settings.gaps = 3;
  const synth::Performance perf = synth::synthesize_performance(settings);
  const std::string path = test::temp_path("packed.c3d");
  write_c3d(path, perf.markers);
  const MotionClip loaded = load_motion(path);
  ASSERT_TRUE(loaded.xyz.empty());
  ASSERT_TRUE(loaded.has_positions());
  ASSERT_EQ(loaded.frame_count, perf.markers.frame_count);
  float worst = 0.0f;
  for (int f = 0; f < loaded.frame_count; ++f)
    for (int p = 0; p < loaded.point_count(); ++p)
      if (perf.markers.valid(f, p))
        worst = std::max(
            worst, (loaded.position(f, p) - perf.markers.position(f, p)).cwiseAbs().maxCoeff());
  EXPECT_LE(worst, PackedPoints::kMaxStepM / 2 + 1e-5f);  // and the mm float round trip

  const MotionClip cut = cut_clip(loaded, 100, 199);
  ASSERT_EQ(cut.frame_count, 100);
  for (int f = 0; f < 100; f += 7)
    for (int p = 0; p < cut.point_count(); p += 5)
      if (loaded.valid(100 + f, p)) {
        EXPECT_EQ(cut.position(f, p), loaded.position(100 + f, p));
      }

  const std::string again = test::temp_path("packed_again.c3d");
  write_c3d(again, loaded);
  const MotionClip reread = load_motion(again);
  ASSERT_EQ(reread.frame_count, loaded.frame_count);
  for (int f = 0; f < loaded.frame_count; f += 11)
    for (int p = 0; p < loaded.point_count(); p += 3)
      if (loaded.valid(f, p)) {
        EXPECT_LE((reread.position(f, p) - loaded.position(f, p)).cwiseAbs().maxCoeff(),
                  PackedPoints::kMaxStepM);
      }
  std::remove(path.c_str());
  std::remove(again.c_str());
}

}  // namespace
}  // namespace kp
