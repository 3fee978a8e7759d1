// Golden files: every text exporter's output for a fixed document, byte for byte. To regenerate
// after a deliberate format change: KP_UPDATE_GOLDEN=1 ./test_annotation, then review the diff.
#include <clocale>
#include <cstdlib>
#include <locale>

#include <gtest/gtest.h>

#include "annotation/key_pose_sheet.h"
#include "annotation/motion_export.h"
#include "common/version.h"
#include "export_fixture.h"
#include "motion/bvh_document.h"
#include "motion/motion_file.h"

namespace kp {
namespace {

const std::filesystem::path kGolden =
    std::filesystem::path(KP_SOURCE_DIR) / "tests/core/annotation/golden";
constexpr const char* kVersionToken = "@PROGRAM_VERSION@";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

void expect_golden(const std::string& name, const std::string& actual) {
  const auto path = kGolden / name;
  if (std::getenv("KP_UPDATE_GOLDEN")) {
    std::ofstream(path, std::ios::binary) << replaced(actual, kProgramVersion, kVersionToken);
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const std::string expected = replaced(test::read_file(path), kVersionToken, kProgramVersion);
  EXPECT_EQ(actual, expected) << "golden file " << path;
}

TEST(ExportGolden, Csv) {
  expect_golden("keyposes.csv", key_poses_csv(test::reviewed_document()));
  expect_golden(
      "keyposes.csv.json",
      key_poses_csv_sidecar(test::reviewed_document(), test::reviewed_source(), "keyposes.csv"));
}

// The sidecar is written beside the CSV, named after it, and names it.
TEST(ExportGolden, CsvWritesItsSidecar) {
  const auto dir = test::fresh_directory("sidecar");
  const std::string csv = (dir / "会津.csv").string();
  write_key_poses_csv(csv, test::reviewed_document(), test::reviewed_source());
  EXPECT_EQ(csv_sidecar_path(csv), csv + ".json");
  const auto sidecar = nlohmann::json::parse(test::read_file(csv + ".json"));
  EXPECT_EQ(sidecar["schema"], "keypose.csv-sidecar/1");
  EXPECT_EQ(sidecar["csv"], "会津.csv");
  EXPECT_EQ(sidecar["frame_rate_hz"], 120.0);
  EXPECT_EQ(test::read_file(csv), key_poses_csv(test::reviewed_document()));
}

TEST(ExportGolden, Json) {
  expect_golden("keyposes.json",
                key_poses_json(test::reviewed_document(), test::reviewed_source()));
}

TEST(ExportGolden, AudacityLabels) {
  expect_golden("keyposes_audacity.txt", audacity_labels(test::reviewed_document()));
}

TEST(ExportGolden, Elan) {
  expect_golden("keyposes.eaf", elan_eaf(test::reviewed_document(), test::reviewed_source(), {},
                                         "/archive/aizu/elan/keyposes.eaf"));
}

// Every export lists the rejected key pose, marked; the option leaves it out of every one.
TEST(ExportGolden, RejectedKeyPosesAreMarkedOrLeftOut) {
  const AnnotationDocument d = test::reviewed_document();
  const ExportSource source = test::reviewed_source();
  EXPECT_NE(key_poses_csv(d).find(",rejected,"), std::string::npos);
  EXPECT_NE(audacity_labels(d).find("\trejected: not a stop\n"), std::string::npos);
  EXPECT_NE(elan_eaf(d, source).find("<ANNOTATION_VALUE>rejected: not a stop<"), std::string::npos);
  EXPECT_NE(key_poses_json(d, source).find("\"rejected\""), std::string::npos);
  const ExportOptions active_only{.include_rejected = false};
  EXPECT_EQ(key_poses_csv(d, active_only).find("rejected"), std::string::npos);
  EXPECT_EQ(audacity_labels(d, active_only).find("rejected"), std::string::npos);
  EXPECT_EQ(elan_eaf(d, source, active_only).find("rejected"), std::string::npos);
  EXPECT_EQ(key_poses_json(d, source, active_only).find("\"rejected\""), std::string::npos);
  // The active ones are all still there.
  EXPECT_EQ(exported_key_poses(d, active_only).size(), d.active_key_pose_times().size());
  EXPECT_EQ(exported_key_poses(d, {}).size(), d.key_poses().size());
}

// A decimal comma in the C++ global locale (and in the C locale, where one is installed) must not
// change a byte.
struct DecimalComma : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(ExportGolden, DecimalPointIgnoresTheLocale) {
  const AnnotationDocument d = test::reviewed_document();
  const std::string csv = key_poses_csv(d), json = key_poses_json(d, test::reviewed_source());
  const std::string labels = audacity_labels(d), eaf = elan_eaf(d, test::reviewed_source());
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8"})
    if (std::setlocale(LC_ALL, name)) break;
  std::locale::global(std::locale(std::locale::classic(), new DecimalComma));
  EXPECT_EQ(key_poses_csv(d), csv);
  EXPECT_EQ(audacity_labels(d), labels);
  EXPECT_EQ(elan_eaf(d, test::reviewed_source()), eaf);
  EXPECT_EQ(key_poses_json(d, test::reviewed_source()), json);
  EXPECT_EQ(format_decimal(1234.5, 3), "1234.500");
  EXPECT_EQ(format_decimal(-0.0000001, 3), "0.000");
  std::setlocale(LC_ALL, "C");
  std::locale::global(std::locale::classic());
}

}  // namespace
}  // namespace kp

namespace kp {
namespace {

// A tiny capture: two joints, ten frames at 10 fps, written as BVH so the clip exporter can cut it.
std::string tiny_bvh(const std::filesystem::path& dir) {
  BvhDocument doc;
  BvhJoint root;
  root.name = "Hips";
  root.channels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition,
                   BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};
  BvhJoint head;
  head.name = "Head";
  head.parent = 0;
  head.offset = {0, 50, 0};
  head.channels = {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};
  head.has_end_site = true;
  head.end_site = {0, 10, 0};
  doc.joints = {root, head};
  doc.frame_time = 0.1;
  doc.frame_count = 10;
  for (int f = 0; f < doc.frame_count; ++f)
    for (double v : {f * 1.0, 90.0, 0.0, f * 2.0, 0.0, 0.0, 0.0, f * 3.0, 0.0})
      doc.values.push_back(v);
  const std::string path = (dir / "小さな踊り.bvh").string();
  write_bvh_document(path, doc);
  return path;
}

AnnotationDocument three_key_poses() {
  AnnotationDocument d;
  for (double t : {0.1, 0.4, 0.8}) d.insert_key_pose({0, t, KeyPoseStatus::Accepted, "", {}, t});
  d.insert_key_pose({0, 0.6, KeyPoseStatus::Rejected, "", {}, 0.6});
  return d;
}

TEST(ExportGolden, PrimitiveClipsAsBvh) {
  const auto dir = test::fresh_directory("golden_clips");
  const std::string bvh = tiny_bvh(dir);
  const MotionClip clip = load_motion(bvh);
  const auto paths = write_primitive_clips((dir / "out").string(), bvh, clip, three_key_poses());
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(std::filesystem::path(paths[0]).filename().string(),
            "小さな踊り_primitive_01_0.100-0.400.bvh");
  expect_golden("primitive_01.bvh", test::read_file(paths[0]));
  expect_golden("primitive_02.bvh", test::read_file(paths[1]));
}

TEST(ExportGolden, C3dWithKeyPoseEvents) {
  const auto dir = test::fresh_directory("golden_c3d");
  MotionClip clip;
  clip.frame_rate = 10;
  clip.frame_count = 10;
  clip.point_names = {"LFHD", "RFHD"};
  for (int f = 0; f < clip.frame_count; ++f)
    for (float v : {0.1f * f, 0.2f, 1.6f, -0.1f * f, 0.2f, 1.6f}) clip.xyz.push_back(v);
  const std::string path = (dir / "会津.c3d").string();
  write_c3d_with_key_poses(path, clip, three_key_poses());
  expect_golden("keyposes.c3d", test::read_file(path));
}

// The key pose sheet has no golden file: its bytes depend on the fonts and the cairo version
// (tests/core/annotation/test_key_pose_sheet.cpp checks what it shows instead).

}  // namespace
}  // namespace kp
