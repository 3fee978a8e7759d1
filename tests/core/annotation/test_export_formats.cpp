// The one table of export formats: every row well formed, every key documented in
// docs/export-formats.md, each writer the library's own, the motion rule enforced, and the clips
// folder created when it is missing.
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "annotation/export_formats.h"
#include "common/file_error.h"
#include "export_fixture.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

MotionClip small_clip() {
  MotionClip c;
  c.frame_rate = 100;
  c.frame_count = 600;
  c.point_names = {"A", "B"};
  for (int f = 0; f < c.frame_count; ++f)
    for (int p = 0; p < 2; ++p)
      for (int a = 0; a < 3; ++a) c.xyz.push_back(float(0.001 * f + p + 0.1 * a));
  return c;
}

TEST(ExportFormats, EveryRowIsWellFormed) {
  std::set<std::string> keys;
  for (const ExportFormat& f : export_formats()) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key;
    EXPECT_EQ(std::string(f.suffix).empty(), f.writes_folder) << f.key;
    EXPECT_TRUE(!f.needs_motion || f.uses_motion) << f.key;
    EXPECT_NE(f.write, nullptr) << f.key;
    EXPECT_FALSE(std::string(f.description).empty()) << f.key;
    EXPECT_EQ(find_export_format(f.key), &f);
  }
  EXPECT_EQ(find_export_format("xls"), nullptr);
  EXPECT_EQ(export_format_keys(), "csv|json|audacity|eaf|c3d-events|clips|pdf");
}

TEST(ExportFormats, TheDocsDescribeEveryKey) {
  const std::string docs = test::read_file(fs::path(KP_SOURCE_DIR) / "docs/export-formats.md");
  for (const ExportFormat& f : export_formats())
    EXPECT_NE(docs.find("`--format " + std::string(f.key)), std::string::npos) << f.key;
}

TEST(ExportFormats, TextWritersAreTheLibrarys) {
  const auto dir = test::fresh_directory("export_formats_text");
  const AnnotationDocument d = test::reviewed_document();
  ExportInputs in;
  in.document = &d;
  in.source = test::reviewed_source();
  const std::map<std::string, std::string> expected = {{"csv", key_poses_csv(d)},
                                                       {"json", key_poses_json(d, in.source)},
                                                       {"audacity", audacity_labels(d)},
                                                       {"eaf", elan_eaf(d, in.source)}};
  for (const auto& [key, text] : expected) {
    const ExportFormat* f = find_export_format(key);
    ASSERT_NE(f, nullptr) << key;
    const std::string path = (dir / ("out." + std::string(f->suffix))).string();
    // The CSV comes with its sidecar (written first: a CSV never stands without one).
    const std::vector<std::string> written =
        key == "csv" ? std::vector<std::string>{csv_sidecar_path(path), path}
                     : std::vector<std::string>{path};
    EXPECT_EQ(write_export(*f, path, in), written);
    // The ELAN file links the music relative to where it is written too.
    EXPECT_EQ(test::read_file(path), key == "eaf" ? elan_eaf(d, in.source, {}, path) : text) << key;
  }
}

TEST(ExportFormats, MotionFormatsNeedTheCaptureAndClipsCreateTheirFolder) {
  const auto dir = test::fresh_directory("export_formats_motion");
  const AnnotationDocument d = test::reviewed_document();
  ExportInputs in;
  in.document = &d;
  in.source = {"", (dir / "dance.c3d").string(), 0.0};
  for (const ExportFormat& f : export_formats()) {
    if (!f.needs_motion) continue;
    const std::string path = (dir / "refused" / f.key).string();
    EXPECT_THROW(write_export(f, path, in), FileError) << f.key;
    EXPECT_FALSE(fs::exists(path)) << f.key;
  }
  const MotionClip clip = small_clip();
  in.clip = &clip;
  const fs::path folder = dir / "new" / "クリップ";
  const auto written = write_export(*find_export_format("clips"), folder.string(), in);
  ASSERT_FALSE(written.empty());
  for (const std::string& file : written) {
    EXPECT_TRUE(fs::is_regular_file(file)) << file;
    EXPECT_EQ(fs::path(file).parent_path(), folder);
  }
}

}  // namespace
}  // namespace kp

namespace kp {
namespace {

// The clocks' drift goes with the key poses wherever the format can hold it (JSON and the CSV's
// sidecar), and only when there is one, so files of sessions without drift stay as they were.
TEST(ExportFormats, TheDriftIsWrittenWhereTheFormatHoldsIt) {
  const AnnotationDocument d = test::reviewed_document();
  ExportSource source = test::reviewed_source();
  for (const double drift : {0.0, -312.5}) {
    source.drift_ppm = drift;
    const nlohmann::json json = nlohmann::json::parse(key_poses_json(d, source));
    const nlohmann::json sidecar =
        nlohmann::json::parse(key_poses_csv_sidecar(d, source, "keyposes.csv"));
    for (const nlohmann::json* j : {&json, &sidecar}) {
      EXPECT_EQ((*j)["inputs"]["offset_s"], source.offset_s);
      if (drift == 0.0)
        EXPECT_FALSE((*j)["inputs"].contains("drift_ppm"));
      else
        EXPECT_EQ((*j)["inputs"]["drift_ppm"], drift);
    }
  }
}

}  // namespace
}  // namespace kp
