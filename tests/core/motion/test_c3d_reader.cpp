// C3D reader on the shared real files (c3d.org samples 01 and 13, CMU 08_01, ezc3d's Vicon.c3d).
#include <gtest/gtest.h>

#include <cmath>

#include "common/file_error.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

using test::shared;

const char* kVariants[] = {"Eb015pi.c3d", "Eb015pr.c3d", "Eb015si.c3d",
                           "Eb015sr.c3d", "Eb015vi.c3d", "Eb015vr.c3d"};

MotionClip variant(const char* name, MotionFileInfo* info = nullptr) {
  return load_motion(shared("c3d/c3d_org_sample01_format_variants/") + name, {}, info);
}

TEST(C3dReader, SixFormatVariantsDecodeToTheSamePoints) {
  KP_REQUIRE_SHARED_DATA();
  MotionFileInfo info;
  const MotionClip reference = variant(kVariants[0], &info);
  EXPECT_EQ(reference.point_count(), 26);
  EXPECT_EQ(reference.frame_count, 450);
  EXPECT_DOUBLE_EQ(reference.frame_rate, 50.0);
  EXPECT_TRUE(info.units_stated);
  for (const char* name : kVariants) {
    SCOPED_TRACE(name);
    const MotionClip clip = variant(name);
    ASSERT_EQ(clip.point_count(), reference.point_count());
    ASSERT_EQ(clip.frame_count, reference.frame_count);
    EXPECT_EQ(clip.point_names, reference.point_names);
    int valid = 0;
    double worst = 0;
    for (int f = 0; f < clip.frame_count; ++f)
      for (int p = 0; p < clip.point_count(); ++p) {
        ASSERT_EQ(clip.valid(f, p), reference.valid(f, p)) << "frame " << f << " point " << p;
        if (!clip.valid(f, p)) continue;
        ++valid;
        worst = std::max(
            worst, double((clip.position(f, p) - reference.position(f, p)).cwiseAbs().maxCoeff()));
      }
    EXPECT_GT(valid, clip.frame_count * clip.point_count() / 2);
    // Integer files round to POINT:SCALE (1/12 mm here); float files are exact copies; both are
    // packed within 1/40 mm (motion/packed_points.h).
    EXPECT_LT(worst, 0.0002) << "metres";
  }
}

TEST(C3dReader, PhoenixDanceGoodFileReadsAllMarkers) {
  KP_REQUIRE_SHARED_DATA();
  MotionFileInfo info;
  const MotionClip clip =
      load_motion(shared("c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d"), {}, &info);
  EXPECT_EQ(clip.point_count(), 40);
  EXPECT_NEAR(clip.frame_rate, 65.04, 0.05);
  EXPECT_GE(clip.frame_count, 498);
  EXPECT_EQ(clip.point_names[0], "Channel101");
  // POINT:Y_SCREEN says +Z, but the body stands along the file's x axis (c3d.org's readme: "does
  // not use the +Z orientation as the vertical axis"); the data wins, with a note.
  EXPECT_EQ(info.up_axis, "x");
  EXPECT_FALSE(info.notes.empty());
  double height = 0;
  for (int p = 0; p < clip.point_count(); ++p)
    for (int q = 0; q < clip.point_count(); ++q)
      if (clip.valid(0, p) && clip.valid(0, q))
        height = std::max(height, double(clip.position(0, p).z() - clip.position(0, q).z()));
  EXPECT_NEAR(height, 1.68, 0.2);
}

TEST(C3dReader, MalformedPhoenixDanceIsReadCarefullyWithNotes) {
  KP_REQUIRE_SHARED_DATA();
  MotionFileInfo good_info, bad_info;
  const MotionClip good =
      load_motion(shared("c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d"), {}, &good_info);
  const MotionClip bad =
      load_motion(shared("c3d/c3d_org_sample13_phoenix_dance/Dance.c3d"), {}, &bad_info);
  // POINT:DATA_START is 0 in Dance.c3d; the header's data start is used and said so.
  bool noted = false;
  for (const std::string& n : bad_info.notes)
    noted = noted || n.find("DATA_START") != std::string::npos;
  EXPECT_TRUE(noted);
  ASSERT_EQ(bad.point_count(), good.point_count());
  EXPECT_EQ(bad.point_names, good.point_names);
  // Same capture: the first frames' coordinates agree where both are valid.
  int compared = 0;
  for (int p = 0; p < good.point_count(); ++p)
    if (good.valid(10, p) && bad.valid(10, p)) {
      EXPECT_LT((good.position(10, p) - bad.position(10, p)).norm(), 0.2f);
      ++compared;
    }
  EXPECT_GT(compared, 20);
}

TEST(C3dReader, CmuViconKeepsSubjectPrefixedLabelsAndMillimetres) {
  KP_REQUIRE_SHARED_DATA();
  MotionFileInfo info;
  const MotionClip clip = load_motion(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"), {}, &info);
  EXPECT_EQ(clip.point_count(), 41);
  EXPECT_DOUBLE_EQ(clip.frame_rate, 120.0);
  EXPECT_GE(clip.find_point("steve:LFHD"), 0);
  EXPECT_EQ(info.units_label, "mm");
  EXPECT_TRUE(info.units_stated);
  // Head above ankles by a standing person's ~1.5 m, in metres, Z-up.
  const int head = clip.find_point("steve:LFHD"), ankle = clip.find_point("steve:LANK");
  ASSERT_TRUE(clip.valid(0, head) && clip.valid(0, ankle));
  EXPECT_NEAR(clip.position(0, head).z() - clip.position(0, ankle).z(), 1.55, 0.3);
}

TEST(C3dReader, ViconNexusAnalogChannelsAreSkipped) {
  KP_REQUIRE_SHARED_DATA();
  MotionFileInfo info;
  const MotionClip clip = load_motion(shared("c3d/ezc3d_testfiles/Vicon.c3d"), {}, &info);
  EXPECT_EQ(clip.point_count(), 51);
  EXPECT_EQ(clip.frame_count, 580);
  EXPECT_DOUBLE_EQ(clip.frame_rate, 100.0);
  // If the 760 analog values per frame were misread as points, markers would jump between frames;
  // real markers move at most a few centimetres in 10 ms.
  double largest_step = 0;
  for (int f = 1; f < clip.frame_count; ++f)
    for (int p = 0; p < clip.point_count(); ++p)
      if (clip.valid(f, p) && clip.valid(f - 1, p))
        largest_step =
            std::max(largest_step, double((clip.position(f, p) - clip.position(f - 1, p)).norm()));
  EXPECT_LT(largest_step, 0.05);
  EXPECT_TRUE(clip.events.empty());  // its EVENT group says USED = 0
}

TEST(C3dReader, RejectsWhatIsNotC3d) {
  KP_REQUIRE_SHARED_DATA();
  EXPECT_THROW(load_motion(shared("markers_csv/License.txt") + ".c3d"), FileError);
  EXPECT_THROW(
      load_motion(shared("c3d/c3d_org_sample01_format_variants/readme.txt").substr(0) + "x.c3d"),
      FileError);
}

}  // namespace
}  // namespace kp
