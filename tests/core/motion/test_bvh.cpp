// BVH reading, forward kinematics, writing and frame ranges, on the shared real BVH files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/file_error.h"
#include "motion/bvh_document.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

using test::shared;
const std::string kBandai = "bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh";
const std::string kSalsa = "bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh";

TEST(Bvh, ReadsHierarchyChannelsAndEndSites) {
  KP_REQUIRE_SHARED_DATA();
  const BvhDocument doc = read_bvh_document(shared(kSalsa));
  ASSERT_EQ(doc.joints.size(), 43u);
  EXPECT_EQ(doc.frame_count, 1690);
  EXPECT_NEAR(doc.frame_time, 0.008333, 1e-9);
  EXPECT_EQ(doc.joints[0].name, "hip");
  EXPECT_EQ(doc.joints[0].parent, -1);
  // The root's rotation order differs from the other joints' (ZYX vs ZXY) in this file.
  ASSERT_EQ(doc.joints[0].channels.size(), 6u);
  EXPECT_EQ(doc.joints[0].channels[4], BvhChannel::Yrotation);
  ASSERT_EQ(doc.joints[1].channels.size(), 3u);
  EXPECT_EQ(doc.joints[1].channels[1], BvhChannel::Xrotation);
  EXPECT_EQ(doc.joints[1].parent, 0);
  EXPECT_EQ(doc.channel_count(), 6 + 42 * 3);
  EXPECT_EQ(doc.values.size(), std::size_t(1690 * doc.channel_count()));
  int end_sites = 0;
  for (const BvhJoint& j : doc.joints) end_sites += j.has_end_site;
  EXPECT_GT(end_sites, 5);
  EXPECT_NEAR(doc.values[0], -0.266984, 1e-9);
}

TEST(Bvh, ForwardKinematicsOfAHandBuiltChain) {
  // root at (1,2,3) rotated 90 degrees about Z; a child 1 unit along x; then a child with XYZ
  // order rotation 90 about X applied to an offset along y.
  BvhDocument doc;
  doc.frame_time = 0.01;
  doc.frame_count = 1;
  doc.joints.resize(3);
  doc.joints[0] = {
      "root",
      -1,
      {0, 0, 0},
      {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition, BvhChannel::Zrotation},
      false,
      {}};
  doc.joints[1] = {"a", 0, {1, 0, 0}, {BvhChannel::Xrotation}, false, {}};
  doc.joints[2] = {"b", 1, {0, 1, 0}, {}, true, {0, 0, 2}};
  doc.values = {1, 2, 3, 90, 90};
  BvhToClipOptions options;
  options.up_axis = 'z';
  options.include_end_sites = true;
  const MotionClip clip = bvh_to_clip(doc, options);
  ASSERT_EQ(clip.point_count(), 4);
  EXPECT_TRUE(clip.position(0, 1).isApprox(Eigen::Vector3f(1, 3, 3), 1e-5f));
  // b = a + Rz(90) Rx(90) (0,1,0) = a + Rz(90) (0,0,1) = a + (0,0,1)
  EXPECT_TRUE(clip.position(0, 2).isApprox(Eigen::Vector3f(1, 3, 4), 1e-5f));
  // end site: b + Rz Rx (0,0,2) = b + Rz (0,-2,0) = b + (2,0,0)
  EXPECT_TRUE(clip.position(0, 3).isApprox(Eigen::Vector3f(3, 3, 4), 1e-5f));
  // Y-up conversion: (x, y, z) -> (x, -z, y), scaled.
  options.up_axis = 'y';
  options.units_to_metres = 0.01;
  const MotionClip yup = bvh_to_clip(doc, options);
  EXPECT_TRUE(yup.position(0, 1).isApprox(Eigen::Vector3f(0.01f, -0.03f, 0.03f), 1e-5f));
}

TEST(Bvh, BandaiNamcoPositionChannelsAreLocalTranslations) {
  KP_REQUIRE_SHARED_DATA();
  MotionFileInfo info;
  const MotionClip clip = load_motion(shared(kBandai), {}, &info);
  EXPECT_EQ(clip.point_count(), 22);
  EXPECT_DOUBLE_EQ(clip.frame_rate, 30.0);
  EXPECT_EQ(info.units_label, "cm");
  EXPECT_FALSE(info.units_stated);
  EXPECT_EQ(info.up_axis, "y");
  // A standing dancer: head 1.3-1.7 m above the feet, the bones keep their lengths.
  const int head = clip.find_point("Head"), foot = clip.find_point("Foot_L");
  const int knee = clip.find_point("LowerLeg_L");
  ASSERT_GE(head, 0);
  EXPECT_NEAR(clip.position(0, head).z() - clip.position(0, foot).z(), 1.45, 0.25);
  const float shin0 = (clip.position(0, knee) - clip.position(0, foot)).norm();
  for (int f = 0; f < clip.frame_count; f += 97)
    EXPECT_NEAR((clip.position(f, knee) - clip.position(f, foot)).norm(), shin0, 0.01f);
}

TEST(Bvh, WriteReadRoundTripIsExactAndFrameRangesCut) {
  KP_REQUIRE_SHARED_DATA();
  const BvhDocument doc = read_bvh_document(shared(kSalsa));
  const std::string path = test::temp_path("roundtrip.bvh");
  write_bvh_document(path, doc);
  const BvhDocument back = read_bvh_document(path);
  ASSERT_EQ(back.joints.size(), doc.joints.size());
  for (std::size_t j = 0; j < doc.joints.size(); ++j) {
    EXPECT_EQ(back.joints[j].name, doc.joints[j].name);
    EXPECT_EQ(back.joints[j].parent, doc.joints[j].parent);
    EXPECT_EQ(back.joints[j].channels, doc.joints[j].channels);
    EXPECT_EQ(back.joints[j].offset, doc.joints[j].offset);
    EXPECT_EQ(back.joints[j].has_end_site, doc.joints[j].has_end_site);
  }
  EXPECT_EQ(back.values, doc.values);
  EXPECT_EQ(back.frame_time, doc.frame_time);

  write_bvh_document(path, doc, 100, 50);
  const BvhDocument cut = read_bvh_document(path);
  ASSERT_EQ(cut.frame_count, 50);
  const std::size_t c = std::size_t(doc.channel_count());
  EXPECT_TRUE(std::equal(cut.values.begin(), cut.values.end(), doc.values.begin() + long(100 * c)));
  EXPECT_THROW(write_bvh_document(path, doc, 1680, 50), FileError);
  std::remove(path.c_str());
}

TEST(Bvh, BadInputGivesOneClearError) {
  const std::string path = test::temp_path("bad.bvh");
  const std::string good =
      "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
      " End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n4 5 6\n";
  test::write_text(path, good);
  EXPECT_EQ(read_bvh_document(path).frame_count, 2);
  const std::pair<std::string, std::string> cases[] = {
      {"Frames: 2", "Frames: 3"},             // fewer values than promised
      {"Frames: 2", "Frames: 999999999999"},  // absurd count: refused before allocating
      {"Frames: 2", "Frames: -1"},
      {"4 5 6", "4 nan 6"},
      {"4 5 6", "4 inf 6"},
      {"4 5 6", "4 5 6 7"},
      {"CHANNELS 3", "CHANNELS 9"},
      {"Xposition Yposition", "Xposition Wposition"},
      {"Frame Time: 0.1", "Frame Time: 0"},
      {"OFFSET 0 1 0", "OFFSET 0 x 0"},
  };
  for (const auto& [from, to] : cases) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    test::expect_file_error(path, text, [](const std::string& p) { read_bvh_document(p); });
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace kp
