// Processing: zero-phase filtering keeps stops in place, gap filling, long gaps, body frame,
// centre of mass and speeds in m/s, on synthetic motions with known answers and on real files.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/body_frame.h"
#include "motion/butterworth.h"
#include "motion/centre_of_mass.h"
#include "motion/gap_filling.h"
#include "motion/motion_file.h"
#include "motion/motion_processing.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

// Minimum-jerk position from 0 to 1 over [0, 1] (Flash & Hogan 1985).
double min_jerk(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * t * (10 - 15 * t + 6 * t * t);
}

// A standing stick figure facing +y whose left hand makes a minimum-jerk reach and stops at
// stop_s; the body walks along +y at walk_speed m/s.
MotionClip figure(double rate, double seconds, double stop_s, double walk_speed) {
  MotionClip clip;
  clip.frame_rate = rate;
  clip.frame_count = int(seconds * rate);
  clip.point_names = {"LFHD", "RFHD", "LSHO", "RSHO", "LFIN", "RFIN",
                      "LANK", "RANK", "LASI", "RASI", "LPSI", "RPSI"};
  // Facing +y, the person's left is -x.
  const float rest[12][3] = {{-0.08f, 0.0f, 1.7f}, {0.08f, 0.0f, 1.7f},  {-0.2f, 0, 1.45f},
                             {0.2f, 0, 1.45f},     {-0.25f, 0, 0.8f},    {0.25f, 0, 0.8f},
                             {-0.1f, 0, 0.08f},    {0.1f, 0, 0.08f},     {-0.12f, 0.1f, 1.0f},
                             {0.12f, 0.1f, 1.0f},  {-0.1f, -0.1f, 1.0f}, {0.1f, -0.1f, 1.0f}};
  for (int f = 0; f < clip.frame_count; ++f) {
    const double t = f / rate;
    for (int p = 0; p < 12; ++p) {
      float v[3] = {rest[p][0], rest[p][1] + float(walk_speed * t), rest[p][2]};
      if (p == 4) v[2] += float(0.6 * min_jerk((t - (stop_s - 0.8)) / 0.8));  // raise the left hand
      clip.xyz.insert(clip.xyz.end(), v, v + 3);
    }
  }
  return clip;
}

int first_still_frame(const SpeedCurve& c, int from, float threshold) {
  for (int f = from; f < int(c.speed.size()); ++f)
    if (c.speed[std::size_t(f)] < threshold) return f;
  return -1;
}

TEST(Processing, ZeroPhaseFilteringDoesNotMoveAStop) {
  const double rate = 120, stop = 2.0;
  MotionClip clip = figure(rate, 4.0, stop, 0.0);
  // Measurement noise, deterministic.
  for (std::size_t i = 0; i < clip.xyz.size(); ++i)
    clip.xyz[i] += 0.0015f * std::sin(float(i) * 12.9898f);
  const BodyModel body = BodyModel::detect(clip);
  const ProcessedMotion out = process_motion(clip, body, {});
  const SpeedCurve& hand = out.speeds[Part::LeftHand];
  // Minimum jerk: the hand's speed falls under 5 % of its peak (0.6 m / 0.8 s * 1.875 = 1.41 m/s)
  // 0.049 s before the stop's end in the unfiltered motion.
  const int expected = first_still_frame(
      process_motion(figure(rate, 4.0, stop, 0.0), body, {0.0, 2, 0.2, GapFillMethod::Pchip})
          .speeds[Part::LeftHand],
      int(1.5 * rate), 0.07f);
  const int filtered = first_still_frame(hand, int(1.5 * rate), 0.07f);
  ASSERT_GT(expected, 0);
  EXPECT_LE(std::abs(filtered - expected), 2) << "frames at 120 fps";

  // The same filter run causally (forward only) delays the stop by tens of milliseconds.
  ButterworthLowpass causal(2, 6.0, rate);
  std::vector<Eigen::Vector3f> raised(std::size_t(clip.frame_count));
  std::vector<float> track;
  for (int f = 0; f < clip.frame_count; ++f) track.push_back(clip.position(f, 4).z());
  std::vector<float> forward = track;
  {
    double z1 = forward[0] * (1 - causal.sections[0].b0),
           z2 = forward[0] * (causal.sections[0].b2 - causal.sections[0].a2);
    const auto& s = causal.sections[0];
    for (float& x : forward) {
      const double y = s.b0 * x + z1;
      z1 = s.b1 * x - s.a1 * y + z2;
      z2 = s.b2 * x - s.a2 * y;
      x = float(y);
    }
  }
  int causal_stop = -1;
  for (int f = int(1.5 * rate); f + 1 < clip.frame_count && causal_stop < 0; ++f)
    if (std::fabs(forward[std::size_t(f + 1)] - forward[std::size_t(f - 1)]) * rate / 2 < 0.07)
      causal_stop = f;
  EXPECT_GT((causal_stop - expected) / rate, 0.03) << "a causal filter's delay";
}

TEST(Processing, ButterworthResponseAtAndBelowTheCutOff) {
  const double rate = 120;
  const ButterworthLowpass filter(2, 6.0, rate);
  std::vector<double> scratch;
  auto gain = [&](double hz) {
    std::vector<float> x(2400);
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = float(std::sin(2 * M_PI * hz * double(i) / rate));
    filter.filtfilt(x.data(), int(x.size()), 1, scratch);
    double peak = 0;
    for (std::size_t i = 600; i < 1800; ++i) peak = std::max(peak, double(std::fabs(x[i])));
    return peak;
  };
  EXPECT_NEAR(gain(0.5), 1.0, 0.01);
  EXPECT_NEAR(gain(6.0), 0.5, 0.02);  // -3 dB per pass, squared by the two passes
  EXPECT_LT(gain(30.0), 0.01);
}

TEST(Processing, ShortGapsFilledLongGapsMarkedAndNeverSmoothedOver) {
  const double rate = 100;
  const int frames = 400;
  std::vector<float> xyz;
  for (int f = 0; f < frames; ++f) {
    const float t = float(f / rate);
    xyz.insert(xyz.end(), {std::sin(t), std::cos(2 * t), 0.5f * t});
  }
  const std::vector<float> truth = xyz;
  for (int f = 50; f < 60; ++f) xyz[std::size_t(f) * 3] = NAN;        // 0.1 s: filled
  for (int f = 200; f < 300; ++f) xyz[std::size_t(f) * 3 + 1] = NAN;  // 1 s: left open
  std::vector<uint8_t> gap(frames, 0);
  for (GapFillMethod method : {GapFillMethod::Pchip, GapFillMethod::Cubic}) {
    std::vector<float> work = xyz;
    std::fill(gap.begin(), gap.end(), 0);
    const GapCounts counts = fill_gaps(work.data(), frames, 20, method, gap.data());
    EXPECT_EQ(counts.filled, 1);
    EXPECT_EQ(counts.left_open, 1);
    // Within a millimetre on a curve moving ~2 m/s; a straight line across this gap errs by
    // up to 6 mm (curvature 4 m/s^2 over 0.11 s).
    for (int f = 50; f < 60; ++f)
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(work[std::size_t(f) * 3 + std::size_t(a)],
                    truth[std::size_t(f) * 3 + std::size_t(a)], 1e-3);
    for (int f = 200; f < 300; ++f) {
      EXPECT_TRUE(std::isnan(work[std::size_t(f) * 3]));  // the whole point becomes a gap
      EXPECT_EQ(gap[std::size_t(f)], 1);
    }
    EXPECT_EQ(gap[199], 0);
    EXPECT_EQ(gap[300], 0);
  }
  // PCHIP never overshoots a step: the fill stays between the values on either side.
  std::vector<float> step;
  for (int f = 0; f < 20; ++f) step.insert(step.end(), {f < 10 ? 0.0f : 1.0f, 0.0f, 0.0f});
  for (int f = 8; f < 12; ++f) step[std::size_t(f) * 3] = NAN;
  std::vector<uint8_t> g(20, 0);
  fill_gaps(step.data(), 20, 10, GapFillMethod::Pchip, g.data());
  for (int f = 8; f < 12; ++f) {
    EXPECT_GE(step[std::size_t(f) * 3], 0.0f);
    EXPECT_LE(step[std::size_t(f) * 3], 1.0f);
  }
}

TEST(Processing, LongGapMakesSpeedsInvalidThere) {
  MotionClip clip = figure(100, 3.0, 1.5, 0.0);
  const int hand = clip.find_point("LFIN");
  for (int f = 100; f < 180; ++f) clip.xyz[(std::size_t(f) * 12 + std::size_t(hand)) * 3] = NAN;
  const BodyModel body = BodyModel::detect(clip);
  MotionProcessingParams params;
  params.max_gap_fill_s = 0.3;
  const ProcessedMotion out = process_motion(clip, body, params);
  EXPECT_EQ(out.long_gap_count, 1);
  EXPECT_TRUE(out.in_long_gap(120, hand));
  EXPECT_FALSE(out.in_long_gap(120, 0));
  const SpeedCurve& c = out.speeds[Part::LeftHand];
  for (int f = 100; f < 180; ++f) EXPECT_EQ(c.valid[std::size_t(f)], 0);
  EXPECT_EQ(c.valid[50], 1);
  EXPECT_EQ(out.speeds[Part::RightHand].valid[120], 1);
  // The same gap, short enough, is filled and everything stays valid.
  params.max_gap_fill_s = 1.0;
  const ProcessedMotion filled = process_motion(clip, body, params);
  EXPECT_EQ(filled.long_gap_count, 0);
  EXPECT_EQ(filled.speeds[Part::LeftHand].valid[120], 1);
}

TEST(Processing, BodyFrameAndSpeedsInMetresPerSecond) {
  const double walk = 1.2;
  const MotionClip clip = figure(100, 3.0, 10.0, walk);  // walking, hands still relative to body
  const BodyModel body = BodyModel::detect(clip);
  const ProcessedMotion out = process_motion(clip, body, {});
  const BodyFrame& b = out.body_frames[150];
  ASSERT_TRUE(b.valid());
  EXPECT_TRUE(b.axes.col(0).isApprox(Eigen::Vector3f(-1, 0, 0), 1e-4f));  // right -> left shoulder
  EXPECT_TRUE(b.axes.col(1).isApprox(Eigen::Vector3f(0, 1, 0), 1e-4f));   // forward
  EXPECT_TRUE(b.axes.col(2).isApprox(Eigen::Vector3f(0, 0, 1), 1e-4f));   // up
  for (int f = 20; f < 280; f += 20) {
    EXPECT_NEAR(out.speeds[Part::LeftHand].speed[std::size_t(f)], 0.0, 1e-3);   // body frame
    EXPECT_NEAR(out.speeds[Part::LeftFoot].speed[std::size_t(f)], walk, 1e-3);  // world frame
    EXPECT_NEAR(out.speeds[Part::Com].speed[std::size_t(f)], walk, 1e-3);
  }
  EXPECT_DOUBLE_EQ(out.speeds.frame_rate, 100.0);
  EXPECT_EQ(out.speeds.frame_count, clip.frame_count);
}

TEST(Processing, CentreOfMassSegmentModelAndSparseFallbackAgreeOnRealDance) {
  KP_REQUIRE_SHARED_DATA();
  const MotionClip clip = load_motion(test::shared("markers_csv/dance2_markers_mm.csv"));
  const BodyModel full = BodyModel::detect(clip);
  ASSERT_TRUE(has_segment_model(full));
  BodyModel sparse = full;
  for (int l = kRequiredLandmarkCount; l < kLandmarkCount; ++l)
    sparse.points[std::size_t(l)].clear();
  ASSERT_FALSE(has_segment_model(sparse));
  const std::vector<Eigen::Vector3f> a = centre_of_mass(clip, full),
                                     b = centre_of_mass(clip, sparse);
  double worst = 0;
  for (int f = 0; f < clip.frame_count; ++f) {
    // A standing dancer's CoM: inside the trunk, 0.8-1.2 m up, near the pelvis horizontally.
    EXPECT_GT(a[std::size_t(f)].z(), 0.75f);
    EXPECT_LT(a[std::size_t(f)].z(), 1.2f);
    const Eigen::Vector3f waist = full.landmark_position(clip, f, Landmark::Waist);
    EXPECT_LT((a[std::size_t(f)] - waist).head<2>().norm(), 0.2f);
    worst = std::max(worst, double((a[std::size_t(f)] - b[std::size_t(f)]).norm()));
  }
  EXPECT_LT(worst, 0.08);  // the fallback is within a few centimetres of the segment model
}

}  // namespace
}  // namespace kp
