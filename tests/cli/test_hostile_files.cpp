// The hostile files of the report that crashed or aborted `keypose` (SIGSEGV 139, abort 134, a
// JSON type_error), each at its exact bytes, through the real binary: exit 1 and one line on
// stderr naming the file, or, for a valid file with a Latin-1 name, a working analysis whose JSON
// carries the name losslessly.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/path_json.h"
#include "keypose_process.h"

#include "shared_data.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

const std::string kMacarena = std::string(KP_SHARED_DATA_DIR) + "/asf_amc/cmu_dance/143_35.amc";
const std::string kWalk =
    std::string(KP_SHARED_DATA_DIR) + "/c3d/cmu_08_01_excerpt_motionx/08_01.c3d";

class HostileFiles : public test::CommandTest {
protected:
  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return (dir_ / name).string();
  }
  std::string good_analysis() {
    return write("good.json", R"({"schema": "keypose.analysis/1", "inputs": {"method": "music"},
      "tempo": {"period_s": 0.5}, "keyposes": [1.0, 2.0]})");
  }
};

TEST_F(HostileFiles, CsvOfOneSpace) {
  const std::string csv = write("x.csv", " ");
  expect_failure({"analyze", "--motion", csv}, 1, csv + ": no header and no data found");
}

TEST_F(HostileFiles, ReferenceWithANumberBeyondDouble) {
  const std::string ref = write("ref.json", "{\"keyposes\": [1e400]}");
  expect_failure({"evaluate", "--analysis", good_analysis(), "--reference", ref}, 1,
                 ref + " (line 1, column 15): not valid JSON (number overflow");
}

TEST_F(HostileFiles, AnalysisWithANumberBeyondDouble) {
  const std::string a = write("a.json", "{\"keyposes\": [1e400]}");
  const std::string ref = write("ref.json", "{\"keyposes\": [1]}");
  expect_failure({"evaluate", "--analysis", a, "--reference", ref}, 1, a + " (line 1, column 15)");
  expect_failure({"export", "--analysis", a, "--format", "csv", "--out", (dir_ / "o.csv").string()},
                 1, a + " (line 1, column 15)");
}

TEST_F(HostileFiles, ParametersWithANumberBeyondDouble) {
  KP_REQUIRE_SHARED_DATA();
  const std::string p = write("p.json", "{\"values\": {\"stop_speed\": 1e400}}");
  expect_failure({"analyze", "--motion", kMacarena, "--params", p}, 1, p + " (line 1, column");
}

TEST_F(HostileFiles, SessionWithANumberBeyondDouble) {
  const std::string s =
      write("s.json", "{\"schema\": \"keypose.session/1\", \"inputs\": {\"offset_s\": 1e400}}");
  expect_failure({"export", "--session", s, "--format", "csv", "--out", (dir_ / "o.csv").string()},
                 1, s + " (line 1, column");
}

TEST_F(HostileFiles, DirectoriesAsInputs) {
  fs::create_directories(dir_ / "folder");
  const std::string folder = (dir_ / "folder").string();
  const std::string ref = write("ref.json", "{\"keyposes\": [1]}");
  expect_failure({"evaluate", "--analysis", folder, "--reference", ref}, 1,
                 folder + ": is a folder, not a file");
  fs::create_directories(dir_ / "folder.json");
  expect_failure(
      {"evaluate", "--analysis", good_analysis(), "--reference", (dir_ / "folder.json").string()},
      1, "folder.json: is a folder, not a file");
}

TEST_F(HostileFiles, ValidCaptureWithALatin1Name) {
  KP_REQUIRE_SHARED_DATA();
  const fs::path latin1 = dir_ / "caf\xE9.c3d";
  fs::copy_file(kWalk, latin1);
  const std::string out = (dir_ / "a.json").string();
  const auto r = run({"analyze", "--motion", latin1.string(), "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out));
  const nlohmann::json motion = j["inputs"]["motion"];
  ASSERT_TRUE(motion.is_object()) << motion;
  // The escaped form reads back to the very file analysed.
  EXPECT_EQ(path_from_json(motion, "inputs.motion"), latin1.string());
  EXPECT_TRUE(fs::exists(path_from_json(motion, "inputs.motion")));
  // ... and the analysis file works as input to the other commands.
  const std::string csv = (dir_ / "k.csv").string();
  EXPECT_EQ(run({"export", "--analysis", out, "--format", "json", "--out", csv}).exit_code, 0);
  EXPECT_TRUE(nlohmann::json::parse(test::read_text(csv))["inputs"]["motion"].is_object());
}

TEST_F(HostileFiles, ALineBreakInAFileNameStaysOneLineOfStderr) {
  const std::string bad = write("two\nlines.csv", " ");
  const auto r = expect_failure({"analyze", "--motion", bad}, 1, "two\\nlines.csv");
  EXPECT_EQ(r.err.find("two\nlines"), std::string::npos);
}

}  // namespace
}  // namespace kp
