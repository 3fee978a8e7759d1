// C3D writer: read back by the reader, checked byte by byte against the c3d.org layout, with
// gaps, events, more than 255 points and more than 65,535 frames.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "motion/c3d_format.h"
#include "motion/c3d_parameters.h"
#include "motion/c3d_writer.h"
#include "motion/file_bytes.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

// How far a position read back may be from the one written: float32 millimetres, and the packing
// of a loaded clip (motion/packed_points.h).
constexpr float kLoaded = PackedPoints::kMaxStepM / 2 + 1e-6f;

MotionClip synthetic(int frames, int points) {
  MotionClip clip;
  clip.frame_rate = 120;
  clip.frame_count = frames;
  for (int p = 0; p < points; ++p) clip.point_names.push_back("Dancer:M" + std::to_string(p));
  clip.xyz.resize(std::size_t(frames) * std::size_t(points) * 3);
  for (std::size_t i = 0; i < clip.xyz.size(); ++i)
    clip.xyz[i] = float(0.5 + 0.4 * std::sin(double(i % 977) * 0.37) + (i % 3 == 2 ? 0.5 : 0.0));
  return clip;
}

TEST(C3dWriter, RoundTripKeepsPointsGapsLabelsAndEvents) {
  MotionClip clip = synthetic(300, 300);  // 300 labels: POINT:LABELS and LABELS2
  clip.xyz[(5 * 300 + 7) * 3 + 1] = NAN;  // a gap
  clip.events = {{"Foot Strike", "Left", 0.5}, {"keypose", "General", 61.25}};
  const std::string path = test::temp_path("roundtrip.c3d");
  write_c3d(path, clip);
  MotionFileInfo info;
  const MotionClip back = load_motion(path, {}, &info);
  EXPECT_TRUE(info.units_stated);
  EXPECT_TRUE(info.up_axis_stated);
  EXPECT_TRUE(info.notes.empty()) << info.notes.front();
  ASSERT_EQ(back.point_names, clip.point_names);
  ASSERT_EQ(back.frame_count, clip.frame_count);
  EXPECT_DOUBLE_EQ(back.frame_rate, 120.0);
  EXPECT_FALSE(back.valid(5, 7));
  EXPECT_TRUE(back.valid(5, 8));
  // Within float32 millimetres and the packing of a loaded clip (motion/packed_points.h).
  for (int f = 0; f < clip.frame_count; ++f)
    for (int p = 0; p < clip.point_count(); ++p) {
      if (f == 5 && p == 7) continue;  // the gap: the whole point is invalid there
      ASSERT_LE((back.position(f, p) - clip.position(f, p)).cwiseAbs().maxCoeff(), kLoaded)
          << f << " " << p;
    }
  ASSERT_EQ(back.events.size(), 2u);
  EXPECT_EQ(back.events[1].label, "keypose");
  EXPECT_EQ(back.events[1].context, "General");
  EXPECT_NEAR(back.events[1].time_s, 61.25, 1e-4);
  EXPECT_EQ(back.events[0].context, "Left");
  std::remove(path.c_str());
}

TEST(C3dWriter, MoreThan65535FramesUseTrialFields) {
  const MotionClip clip = synthetic(70000, 2);
  const std::string path = test::temp_path("long.c3d");
  write_c3d(path, clip);
  const MotionClip back = load_motion(path);
  EXPECT_EQ(back.frame_count, 70000);
  EXPECT_NEAR(back.position(69999, 1).x(), clip.position(69999, 1).x(), kLoaded);
  std::remove(path.c_str());
}

TEST(C3dWriter, LayoutFollowsTheSpecification) {
  const MotionClip clip = synthetic(10, 3);
  const std::string path = test::temp_path("layout.c3d");
  write_c3d(path, clip);
  const std::string bytes = read_file_bytes(path);
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  using c3d::Processor;
  EXPECT_EQ(bytes.size() % 512, 0u);
  EXPECT_EQ(b[0], 2);                                   // parameters in block 2
  EXPECT_EQ(b[1], 0x50);                                // the C3D key
  EXPECT_EQ(c3d::u16(b + 2, Processor::Intel), 3);      // points
  EXPECT_EQ(c3d::u16(b + 6, Processor::Intel), 1);      // first frame
  EXPECT_EQ(c3d::u16(b + 8, Processor::Intel), 10);     // last frame
  EXPECT_LT(c3d::f32(b + 12, Processor::Intel), 0.0f);  // negative scale: float data
  EXPECT_FLOAT_EQ(c3d::f32(b + 20, Processor::Intel), 120.0f);
  EXPECT_EQ(b[512 + 1], 0x50);
  EXPECT_EQ(b[512 + 3], 84);  // Intel
  const std::size_t data_block = c3d::u16(b + 16, Processor::Intel);
  EXPECT_EQ(b[512 + 2], data_block - 2);  // parameter blocks
  const c3d::Parameters params = c3d::parse_parameters(path, bytes, 512);
  EXPECT_TRUE(params.notes.empty());
  EXPECT_EQ(params.number("POINT", "DATA_START"), double(data_block));
  EXPECT_EQ(params.number("POINT", "USED"), 3.0);
  EXPECT_EQ(params.strings("POINT", "UNITS"), std::vector<std::string>{"mm"});
  EXPECT_EQ(params.number("ANALOG", "USED"), 0.0);
  // Frame 0, point 1: x in mm as a float, then the residual word (non-negative = valid).
  const unsigned char* p = b + (data_block - 1) * 512 + 16;
  EXPECT_NEAR(c3d::f32(p, Processor::Intel), clip.position(0, 1).x() * 1000.0f, 1e-3);
  EXPECT_GE(c3d::f32(p + 12, Processor::Intel), 0.0f);
  std::remove(path.c_str());
}

TEST(C3dWriter, RealCaptureSurvivesAWriteReadCycle) {
  KP_REQUIRE_SHARED_DATA();
  const MotionClip clip = load_motion(test::shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  const std::string path = test::temp_path("cmu.c3d");
  write_c3d(path, clip);
  const MotionClip back = load_motion(path);
  ASSERT_EQ(back.frame_count, clip.frame_count);
  EXPECT_EQ(back.point_names, clip.point_names);
  int valid = 0;
  for (int f = 0; f < clip.frame_count; ++f)
    for (int p = 0; p < clip.point_count(); ++p) {
      ASSERT_EQ(back.valid(f, p), clip.valid(f, p));
      if (!clip.valid(f, p)) continue;
      ++valid;
      ASSERT_LE((back.position(f, p) - clip.position(f, p)).cwiseAbs().maxCoeff(), kLoaded);
    }
  EXPECT_GT(valid, clip.frame_count * clip.point_count() / 2);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace kp
