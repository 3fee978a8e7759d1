#include "common/file_error.h"
#include "motion/motion_readers.h"
namespace kp {
MotionClip read_marker_table_raw(const std::string& path, MotionFileInfo&) {
  throw FileError(path, "", "marker tables are not supported yet");
}
}
