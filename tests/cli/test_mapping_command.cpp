// `keypose mapping` and `keypose analyze --mapping` as a subprocess, end to end on the Phoenix
// dance (c3d.org sample 13, Dance1.c3d: 40 markers named Channel101..., see its SOURCE.md): the
// unmapped file fails naming the landmarks and --mapping; `keypose mapping` finds every landmark
// from the geometry, as checked by hand (tests/core/motion/test_body_mapping.cpp,
// PhoenixDanceFromItsGeometry, gives the reasons) and written down here; its output, passed back
// with --mapping (or as "mapping" in a --params file), is analysed with every speed curve.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "keypose_process.h"

#include "shared_data.h"

namespace kp {
namespace {

const std::string kDance =
    std::string(KP_SHARED_DATA_DIR) + "/c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d";
const std::string kGait =
    std::string(KP_SHARED_DATA_DIR) + "/c3d/c3d_org_sample01_format_variants/Eb015pr.c3d";

class MappingCommand : public test::CommandTest {};

TEST_F(MappingCommand, Dance1EndToEndWithTheGeometricMapping) {
  KP_REQUIRE_SHARED_DATA();
  // Unmapped: one line naming what is missing and how to give it.
  const test::ProcessResult unmapped =
      expect_failure({"analyze", "--motion", kDance}, 1, "--mapping");
  EXPECT_NE(unmapped.err.find("left_hand"), std::string::npos) << unmapped.err;
  EXPECT_NE(unmapped.err.find("keypose mapping"), std::string::npos) << unmapped.err;

  const test::ProcessResult suggested = run({"mapping", "--motion", kDance});
  ASSERT_EQ(suggested.exit_code, 0) << suggested.err;
  const nlohmann::json m = nlohmann::json::parse(suggested.out);
  EXPECT_EQ(m["schema"], "keypose.body_mapping/1");
  EXPECT_EQ(m["subjects"][""].size(), 40u);  // every label, for the person editing it
  EXPECT_TRUE(m["missing"].empty());
  // The expected mapping, checked by hand on the markers' positions.
  const nlohmann::json expected = nlohmann::json::parse(R"({
    "head": ["Channel101", "Channel102", "Channel103", "Channel104"],
    "left_foot": ["Channel141", "Channel142", "Channel143", "Channel144"],
    "right_foot": ["Channel129", "Channel130", "Channel131", "Channel132"],
    "waist": ["Channel113", "Channel114", "Channel159", "Channel160"],
    "left_shoulder": "Channel156", "right_shoulder": "Channel117",
    "left_hand": "Channel148", "right_hand": "Channel128"})");
  EXPECT_EQ(m["landmarks"], expected);

  const std::string map = (dir_ / "dance1_mapping.json").string();
  std::ofstream(map) << suggested.out;
  const test::ProcessResult analysed = run({"analyze", "--motion", kDance, "--mapping", map});
  ASSERT_EQ(analysed.exit_code, 0) << analysed.err;
  const nlohmann::json a = nlohmann::json::parse(analysed.out);
  EXPECT_FALSE(a.contains("missing_rule_inputs"));  // every curve measured
  EXPECT_GT(a["candidates"]["com"].size(), 3u);
  EXPECT_GT(a["candidates"]["left_hand"].size(), 3u);
  EXPECT_GT(a["beats"].size(), 5u);  // a rhythm from the motion alone

  // The same mapping in a --params file, relative to that file.
  const std::string params = (dir_ / "params.json").string();
  std::ofstream(params) << R"({"mapping": "dance1_mapping.json"})";
  const test::ProcessResult with_params = run({"analyze", "--motion", kDance, "--params", params});
  ASSERT_EQ(with_params.exit_code, 0) << with_params.err;
  EXPECT_EQ(nlohmann::json::parse(with_params.out)["candidates"], a["candidates"]);
}

TEST_F(MappingCommand, PartialBodyIsAnalysedAndSaysWhatIsMissing) {
  KP_REQUIRE_SHARED_DATA();
  // The gait trial's legs: the suggestion has its feet only; analysed with them, the result says
  // which curves are missing and why instead of failing as a whole.
  const test::ProcessResult suggested = run({"mapping", "--motion", kGait});
  ASSERT_EQ(suggested.exit_code, 0) << suggested.err;
  EXPECT_NE(suggested.err.find("not found"), std::string::npos);
  const std::string map = (dir_ / "gait.json").string();
  std::ofstream(map) << suggested.out;
  const test::ProcessResult analysed = run({"analyze", "--motion", kGait, "--mapping", map});
  ASSERT_EQ(analysed.exit_code, 0) << analysed.err;
  const nlohmann::json a = nlohmann::json::parse(analysed.out);
  ASSERT_TRUE(a.contains("missing_rule_inputs"));
  EXPECT_TRUE(a["missing_rule_inputs"].contains("left_hand"));
  EXPECT_TRUE(a["missing_rule_inputs"].contains("com"));
  EXPECT_FALSE(a["missing_rule_inputs"].contains("left_foot"));
  EXPECT_TRUE(a["keyposes"].empty());
  EXPECT_NE(analysed.err.find("com"), std::string::npos);  // said on stderr too
}

TEST_F(MappingCommand, BadMappingsFailClearly) {
  KP_REQUIRE_SHARED_DATA();
  const std::string map = (dir_ / "bad.json").string();
  std::ofstream(map) << R"({"left_hand": "Nope"})";
  expect_failure({"analyze", "--motion", kDance, "--mapping", map}, 1, "Nope");
  std::ofstream(map) << R"({"left_hand": )";
  expect_failure({"analyze", "--motion", kDance, "--mapping", map}, 1, "bad.json");
  expect_failure({"mapping", "--motion", kDance, "--subject", "Nobody"}, 1, "Nobody");
  expect_failure({"mapping"}, 2, "--motion");
}

}  // namespace
}  // namespace kp
