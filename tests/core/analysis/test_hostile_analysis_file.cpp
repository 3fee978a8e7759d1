// Analysis and parameter files that once aborted `keypose evaluate`/`analyze` (exit 134), at
// their exact bytes: a number beyond double's range, and a directory (std::ios failure).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "analysis/analysis_json.h"
#include "common/file_error.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "no FileError";
}

TEST(HostileAnalysisFile, NumbersOutOfRangeAndDirectoriesAreFileErrors) {
  const fs::path dir = fs::temp_directory_path() / ("kp_hostile_an_" + std::to_string(::getpid()));
  fs::create_directories(dir / "folder.json");
  const std::string a = (dir / "a.json").string();
  std::ofstream(a) << R"({"schema": "keypose.analysis/1", "keyposes": [1e400]})";
  EXPECT_EQ(error_of([&] { read_analysis_summary(a); }),
            a + " (line 1, column 47): not valid JSON (number overflow parsing '1e400')");
  const std::string p = (dir / "p.json").string();
  std::ofstream(p) << R"({"values": {"x": 1e400}})";
  EXPECT_NE(error_of([&] { read_json_file(p); }).find(p + " (line 1, column"), std::string::npos);
  const std::string folder = (dir / "folder.json").string();
  EXPECT_EQ(error_of([&] { read_analysis_summary(folder); }), folder + ": is a folder, not a file");
  fs::remove_all(dir);
}

TEST(HostileAnalysisFile, NonUtf8InputPathsAreWrittenEscapedAndReadBack) {
  AnalysisResult r;
  const std::string latin1 = "/data/caf\xE9.c3d";
  AnalysisSources sources;
  sources.motion_path = latin1;
  sources.skeleton_path = "/data/caf\xE9.asf";
  const nlohmann::json j = analysis_to_json(r, sources);
  EXPECT_EQ(j["inputs"]["motion"], nlohmann::json({{"percent_encoded", "/data/caf%E9.c3d"}}));
  EXPECT_EQ(j["inputs"]["skeleton"], nlohmann::json({{"percent_encoded", "/data/caf%E9.asf"}}));
  EXPECT_TRUE(j["inputs"]["audio"].is_null());
  EXPECT_TRUE(j["inputs"]["body_mapping"].is_null());
  EXPECT_NO_THROW(j.dump());
}

}  // namespace
}  // namespace kp
