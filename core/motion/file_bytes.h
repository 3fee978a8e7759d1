#pragma once
// Reading a whole capture file into memory, with a size limit, for the readers of this module.
#include <cstddef>
#include <string>

namespace kp {

// Largest capture file the readers accept (a 10-minute 120 fps text BVH is ~60 MB).
inline constexpr std::size_t kMaxMotionFileBytes = std::size_t(2) << 30;

// Whole contents of path; FileError when it cannot be opened or read, or is over max_bytes.
std::string read_file_bytes(const std::string& path, std::size_t max_bytes = kMaxMotionFileBytes);

}  // namespace kp
