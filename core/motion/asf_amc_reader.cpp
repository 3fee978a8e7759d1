#include "common/file_error.h"
#include "motion/motion_readers.h"
namespace kp {
MotionClip read_asf_amc_raw(const std::string& path, const std::string&, MotionFileInfo&) {
  throw FileError(path, "", "ASF/AMC is not supported yet");
}
}
