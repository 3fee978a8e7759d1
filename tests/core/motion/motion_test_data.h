#pragma once
// Paths of the shared real capture files (../shared/data; see each folder's SOURCE.md).
#include <string>

namespace kp::test {

inline std::string shared(const std::string& relative) {
  return std::string(KP_SHARED_DATA_DIR) + "/" + relative;
}

inline std::string temp_path(const std::string& name) {
  return std::string("/tmp/kp_motion_test_") + name;
}

}  // namespace kp::test
