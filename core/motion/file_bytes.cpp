#include "motion/file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common/file_error.h"

namespace kp {

MappedFile::MappedFile(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(path, "", "cannot open the file");
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw FileError(path, "", "not a regular file");
  }
  size_ = std::size_t(info.st_size);
  if (size_ > max_bytes) {
    ::close(fd);
    throw FileError(path, "",
                    "the file is " + std::to_string(size_) + " bytes, over the limit of " +
                        std::to_string(max_bytes));
  }
  if (size_ > 0) {
    // MAP_POPULATE maps the (usually cached) pages in one go rather than one fault at a time.
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      throw FileError(path, "", "cannot map the file into memory");
    }
    data_ = static_cast<const char*>(p);
    mapped_ = true;
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
}

std::string read_file_bytes(const std::string& path, std::size_t max_bytes) {
  const MappedFile file(path, max_bytes);
  return std::string(file.bytes());
}

}  // namespace kp
