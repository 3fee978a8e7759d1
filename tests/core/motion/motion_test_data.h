#pragma once
// Paths of the shared real capture files (../shared/data; see each folder's SOURCE.md).
#include <filesystem>
#include <string>

#include <unistd.h>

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

}  // namespace kp::test
