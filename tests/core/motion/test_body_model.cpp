// Body model: the built-in name tables on every real file that has a body, subject prefixes,
// Mixamo's clavicle/arm naming, mapping files, and the error for what cannot be mapped.
#include <gtest/gtest.h>

#include <fstream>

#include "common/file_error.h"
#include "motion/body_model.h"
#include "motion/motion_file.h"
#include "motion_test_data.h"

#include "shared_data.h"

namespace kp {
namespace {

using test::shared;

std::string name_of(const MotionClip& clip, const BodyModel& body, Landmark l) {
  const std::vector<int>& ids = body[l];
  return ids.empty() ? std::string() : clip.point_names[std::size_t(ids[0])];
}

TEST(BodyModel, DetectsEveryRealFileWithABody) {
  KP_REQUIRE_SHARED_DATA();
  struct Case {
    const char* file;
    const char* convention;
    const char* left_hand;
    const char* waist;
  } cases[] = {
      {"c3d/cmu_08_01_excerpt_motionx/08_01.c3d", "Plug-in Gait", "steve:LFIN", "steve:LFWT"},
      {"markers_csv/dance1_markers_mm.csv", "MoCap Toolbox", "Finger_L", "Hip_FL"},
      {"bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh", "Bandai Namco", "Hand_L",
       "Hips"},
      {"bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh", "CMU BVH", "lHand", "hip"},
      {"asf_amc/cmu_dance/05_02.amc", "CMU ASF", "lhand", "root"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const MotionClip clip = load_motion(shared(c.file));
    const BodyModel body = BodyModel::detect(clip);
    EXPECT_NE(body.convention.find(c.convention), std::string::npos) << body.convention;
    EXPECT_EQ(name_of(clip, body, Landmark::LeftHand), c.left_hand);
    EXPECT_EQ(name_of(clip, body, Landmark::Waist), c.waist);
    for (int l = 0; l < kRequiredLandmarkCount; ++l) EXPECT_TRUE(body.has(Landmark(l)));
    EXPECT_GE(body.landmark_bones.size(), 10u);
    // Left is left: the left shoulder is nearer the left hand than the right shoulder is, on
    // average (arms cross sometimes, but not for most of a take).
    double nearer = 0;
    for (int f = 0; f < clip.frame_count; ++f) {
      const auto hand = body.landmark_position(clip, f, Landmark::LeftHand);
      nearer += (hand - body.landmark_position(clip, f, Landmark::LeftShoulder)).norm() <
                (hand - body.landmark_position(clip, f, Landmark::RightShoulder)).norm();
    }
    EXPECT_GT(nearer / clip.frame_count, 0.6);
    if (!clip.parent.empty()) {
      EXPECT_EQ(body.bones.size(), std::size_t(clip.point_count() - 1));
    }
  }
}

MotionClip named(std::vector<std::string> names) {
  MotionClip clip;
  clip.frame_rate = 100;
  clip.frame_count = 1;
  clip.point_names = std::move(names);
  clip.xyz.assign(clip.point_names.size() * 3, 0.0f);
  return clip;
}

TEST(BodyModel, MixamoShoulderIsTheArmJointNotTheClavicle) {
  const MotionClip clip = named(
      {"mixamorig:Hips", "mixamorig:Head", "mixamorig:LeftShoulder", "mixamorig:LeftArm",
       "mixamorig:RightShoulder", "mixamorig:RightArm", "mixamorig:LeftHand", "mixamorig:RightHand",
       "mixamorig:LeftFoot", "mixamorig:RightFoot", "mixamorig:LeftForeArm", "mixamorig:LeftLeg"});
  const BodyModel body = BodyModel::detect(clip);
  EXPECT_EQ(name_of(clip, body, Landmark::LeftShoulder), "mixamorig:LeftArm");
  EXPECT_EQ(name_of(clip, body, Landmark::LeftElbow), "mixamorig:LeftForeArm");
  EXPECT_EQ(name_of(clip, body, Landmark::LeftKnee), "mixamorig:LeftLeg");
}

TEST(BodyModel, PicksTheSubjectWhoseMarkersMapAndAveragesMarkerGroups) {
  MotionClip clip =
      named({"Box:LFHD", "Dancer:LFHD", "Dancer:RFHD", "Dancer:LBHD", "Dancer:RBHD", "Dancer:LSHO",
             "Dancer:RSHO", "Dancer:LFIN", "Dancer:RFIN", "Dancer:LANK", "Dancer:RANK",
             "Dancer:LASI", "Dancer:RASI", "Dancer:LPSI", "Dancer:RPSI"});
  for (int p = 11; p < 15; ++p) clip.xyz[std::size_t(p) * 3] = float(p);  // pelvis x = 11..14
  const BodyModel body = BodyModel::detect(clip);
  EXPECT_NE(body.convention.find("Dancer"), std::string::npos);
  EXPECT_EQ(body[Landmark::Head].size(), 4u);
  EXPECT_FLOAT_EQ(body.landmark_position(clip, 0, Landmark::Waist).x(), 12.5f);
  EXPECT_TRUE(body.landmark_bones.size() >= 8u);
}

TEST(BodyModel, UnmappableFileListsWhatIsMissing) {
  KP_REQUIRE_SHARED_DATA();
  const MotionClip clip = load_motion(shared("c3d/ezc3d_testfiles/Vicon.c3d"));  // one arm only
  try {
    BodyModel::detect(clip);
    FAIL() << "an upper-body marker set has no feet";
  } catch (const BodyModelError& e) {
    EXPECT_FALSE(e.missing().empty());
    EXPECT_NE(std::string(e.what()).find("left_foot"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Plug-in Gait"), std::string::npos);
  }
}

TEST(BodyModel, MappingFileForPhoenixChannels) {
  KP_REQUIRE_SHARED_DATA();
  const MotionClip clip = load_motion(shared("c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d"));
  EXPECT_THROW(BodyModel::detect(clip), BodyModelError);
  const std::string path = test::temp_path("phoenix.json");
  std::ofstream(path) << R"({"head": ["Channel101", "Channel102"], "left_shoulder": "Channel103",
    "right_shoulder": "channel104", "left_hand": "Channel109", "right_hand": "Channel110",
    "waist": ["Channel113", "Channel114"], "left_foot": "Channel117", "right_foot": "Channel118"})";
  const BodyModel body = BodyModel::from_json(path, clip);
  EXPECT_EQ(body.convention, "mapping file");
  EXPECT_EQ(body[Landmark::Head].size(), 2u);
  EXPECT_EQ(name_of(clip, body, Landmark::RightShoulder), "Channel104");  // case-insensitive

  std::ofstream(path) << R"({"head": "Channel101", "left_hand": "Nope"})";
  EXPECT_THROW(BodyModel::from_json(path, clip), FileError);
  std::ofstream(path) << R"({"head": "Channel101"})";
  try {
    BodyModel::from_json(path, clip);
    FAIL();
  } catch (const BodyModelError& e) {
    EXPECT_EQ(e.missing().size(), 7u);
  }
  std::ofstream(path) << R"({"head": )";
  EXPECT_THROW(BodyModel::from_json(path, clip), FileError);
  std::ofstream(path) << R"({"elbow_of_doom": "Channel101"})";
  EXPECT_THROW(BodyModel::from_json(path, clip), FileError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace kp
