#pragma once
// Paths of the shared real capture files (../shared/data; see each folder's SOURCE.md).
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/file_error.h"

namespace kp::test {

inline std::string shared(const std::string& relative) {
  return std::string(KP_SHARED_DATA_DIR) + "/" + relative;
}

// A path in a scratch folder of this test process (names like 77_01.amc keep their meaning).
inline std::string temp_path(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("kp_motion_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary).write(text.data(), std::streamsize(text.size()));
}

// Writes text to path and expects load(path) to throw one FileError naming path.
template <typename Load>
void expect_file_error(const std::string& path, const std::string& text, const Load& load) {
  write_text(path, text);
  try {
    load(path);
    ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_FALSE(std::string(e.reason()).empty());
  }
}

}  // namespace kp::test
