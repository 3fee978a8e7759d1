#pragma once
// Reading a whole capture file for the readers of this module: mapped into memory read-only
// (no copy, no zero-filling of a buffer the size of the file), with a size limit.
#include <cstddef>
#include <string>
#include <string_view>

namespace kp {

// Largest capture file the readers accept (a 10-minute 120 fps text BVH is ~60 MB).
inline constexpr std::size_t kMaxMotionFileBytes = std::size_t(2) << 30;

class MappedFile {
public:
  // FileError when path cannot be opened or mapped, or is over max_bytes.
  explicit MappedFile(const std::string& path, std::size_t max_bytes = kMaxMotionFileBytes);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }
  // The reader is done with bytes [0, offset): their pages leave this process's memory (they
  // stay in the page cache), so decoding a 270 MB capture does not hold it all at once.
  void release_before(std::size_t offset) const;

private:
  const char* data_ = "";
  std::size_t size_ = 0;
  bool mapped_ = false;
  mutable std::size_t released_ = 0;  // bytes at the start already given back
};

// Whole contents of path as a string (for callers that keep the bytes).
std::string read_file_bytes(const std::string& path, std::size_t max_bytes = kMaxMotionFileBytes);

}  // namespace kp
