// C3D with key pose events, and one clip per motion primitive, read back with the motion readers.
#include <gtest/gtest.h>

#include "annotation/motion_export.h"
#include "common/file_error.h"
#include "export_fixture.h"
#include "motion/motion_file.h"

#include "shared_data.h"

namespace kp {
namespace {

MotionClip generated_clip() {
  MotionClip c;
  c.frame_rate = 100;
  c.frame_count = 600;
  c.point_names = {"A", "B", "C"};
  for (int f = 0; f < c.frame_count; ++f)
    for (int p = 0; p < 3; ++p)
      for (int a = 0; a < 3; ++a) c.xyz.push_back(float(0.001 * f + p + 0.1 * a));
  c.events.push_back({"Foot Strike", "Left", 0.25});
  return c;
}

void expect_same_frames(const MotionClip& cut, const MotionClip& original, int first, int count) {
  ASSERT_EQ(cut.frame_count, count);
  ASSERT_EQ(cut.point_count(), original.point_count());
  for (int f : {0, count / 2, count - 1})
    for (int p = 0; p < cut.point_count(); p += std::max(1, cut.point_count() / 5))
      if (original.valid(first + f, p)) {
        EXPECT_NEAR((cut.position(f, p) - original.position(first + f, p)).norm(), 0.0, 1e-4)
            << "frame " << f << " point " << p;
      }
}

TEST(MotionExport, C3dCarriesTheKeyPosesAsEvents) {
  KP_REQUIRE_SHARED_DATA();
  const auto dir = test::fresh_directory("c3d_events");
  const MotionClip clip = generated_clip();
  const AnnotationDocument d = test::reviewed_document();
  const std::string path = (dir / "会津磐梯山.c3d").string();
  write_c3d_with_key_poses(path, clip, d);
  const MotionClip back = load_motion(path);
  ASSERT_EQ(back.events.size(), 5u);  // the old event and the four active key poses
  EXPECT_EQ(back.events[0].label, "Foot Strike");
  const std::vector<double> expected = d.active_key_pose_times();
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(back.events[i + 1].label, kKeyPoseEventLabel);
    EXPECT_EQ(back.events[i + 1].context, "General");
    EXPECT_NEAR(back.events[i + 1].time_s, expected[i], 1e-5);
  }
  expect_same_frames(back, clip, 0, clip.frame_count);
  AnnotationDocument crowded;
  for (int i = 0; i < 300; ++i)
    crowded.insert_key_pose({0, 0.01 * i, KeyPoseStatus::Added, "", {}, {}});
  EXPECT_THROW(write_c3d_with_key_poses(path, clip, crowded), FileError);
}

TEST(MotionExport, CutClipKeepsFramesAndEventsInside) {
  const MotionClip clip = generated_clip();
  const MotionClip cut = cut_clip(clip, 20, 39);
  expect_same_frames(cut, clip, 20, 20);
  ASSERT_EQ(cut.events.size(), 1u);
  EXPECT_NEAR(cut.events[0].time_s, 0.05, 1e-12);
  EXPECT_TRUE(cut_clip(clip, 100, 200).events.empty());
}

TEST(MotionExport, PrimitivesOfARealBvhAreCutFromTheFile) {
  KP_REQUIRE_SHARED_DATA();
  const std::string bvh = std::string(KP_SHARED_DATA_DIR) +
                          "/bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh";
  MotionFileInfo info;
  const MotionClip clip = load_motion(bvh, {}, &info);
  const AnnotationDocument d = test::reviewed_document();  // active 0.512 1.216 2.624 3.1
  const auto dir = test::fresh_directory("clips_bvh") / "素片";
  const auto paths = write_primitive_clips(dir.string(), bvh, clip, d);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(std::filesystem::path(paths[0]).filename().string(),
            "dataset-1_dance-short_normal_001_primitive_01_0.512-1.216.bvh");
  const int first = int(std::lround(1.216 * clip.frame_rate)),
            last = int(std::lround(2.624 * clip.frame_rate));
  // The cut is read with the original's axes and units (a short excerpt may look different to the
  // reader's guess).
  MotionLoadOptions same;
  same.up_axis = info.up_axis;
  same.units_to_metres = info.units_to_metres;
  expect_same_frames(load_motion(paths[1], same), clip, first, last - first + 1);
}

TEST(MotionExport, PrimitivesOfARealC3dAreC3dClips) {
  KP_REQUIRE_SHARED_DATA();
  const std::string c3d =
      std::string(KP_SHARED_DATA_DIR) + "/c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d";
  const MotionClip clip = load_motion(c3d);
  AnnotationDocument d;
  for (double t : {1.0, 2.5, 4.0}) d.insert_key_pose({0, t, KeyPoseStatus::Accepted, "", {}, t});
  const auto paths =
      write_primitive_clips(test::fresh_directory("clips_c3d").string(), c3d, clip, d);
  ASSERT_EQ(paths.size(), 2u);
  const int first = int(std::lround(2.5 * clip.frame_rate)),
            last = int(std::lround(4.0 * clip.frame_rate));
  const MotionClip second = load_motion(paths[1]);
  EXPECT_DOUBLE_EQ(second.frame_rate, clip.frame_rate);
  expect_same_frames(second, clip, first, last - first + 1);
  EXPECT_THROW(write_primitive_clips("/proc/no/such", c3d, clip, d), FileError);
}

}  // namespace
}  // namespace kp
