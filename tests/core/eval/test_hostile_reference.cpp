// References that once aborted `keypose evaluate` or misled it, at their exact bytes: a number
// beyond double's range (nlohmann's out_of_range escaped the reader) and a directory (reported as
// "too large for a key pose reference").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/file_error.h"
#include "eval/key_pose_reference.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

class HostileReference : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kp_hostile_ref_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  static FileError error_of(const std::string& path) {
    try {
      read_key_pose_reference(path);
    } catch (const FileError& e) {
      return e;
    }
    ADD_FAILURE() << path;
    return FileError("", "", "");
  }
  fs::path dir_;
};

TEST_F(HostileReference, NumberOutOfDoubleRangeIsAFileError) {
  const std::string path = write("x.json", "{\"keyposes\": [1e400]}");
  const FileError e = error_of(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.position(), "line 1, column 15");  // where 1e400 starts
  EXPECT_NE(e.reason().find("number overflow"), std::string::npos) << e.what();
}

TEST_F(HostileReference, DirectoryIsCalledAFolder) {
  fs::create_directories(dir_ / "ref.json");
  const FileError e = error_of((dir_ / "ref.json").string());
  EXPECT_EQ(e.reason(), "is a folder, not a file");
}

}  // namespace
}  // namespace kp
