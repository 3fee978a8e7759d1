#include "motion/file_bytes.h"

#include <algorithm>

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
    // Read ahead of the reader (it reads in order), mapped as it goes: a page is in this
    // process's memory only from the reader's first look at it until release_before().
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      throw FileError(path, "", "cannot map the file into memory");
    }
    ::madvise(p, size_, MADV_SEQUENTIAL);
    ::madvise(p, size_, MADV_WILLNEED);
    data_ = static_cast<const char*>(p);
    mapped_ = true;
  }
  ::close(fd);
}

void MappedFile::release_before(std::size_t offset) const {
  if (!mapped_) return;
  static const std::size_t page = std::size_t(::sysconf(_SC_PAGESIZE));
  const std::size_t end = std::min(offset, size_) / page * page;
  if (end <= released_) return;
  ::madvise(const_cast<char*>(data_) + released_, end - released_, MADV_DONTNEED);
  released_ = end;
}

MappedFile::~MappedFile() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
}

std::string read_file_bytes(const std::string& path, std::size_t max_bytes) {
  const MappedFile file(path, max_bytes);
  return std::string(file.bytes());
}

}  // namespace kp
