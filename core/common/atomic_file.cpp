#include "common/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <fcntl.h>
#include <unistd.h>

#include "common/file_error.h"

namespace kp {
namespace {

std::string temporary_name_for(const std::string& path) {
  std::random_device device;
  std::filesystem::path target(path);
  std::string name = "." + target.filename().string() + ".tmp" + std::to_string(device() % 1000000);
  return (target.parent_path() / name).string();
}

// fsync so that the rename never exposes a file whose data is not yet on disk.
void flush_to_disk(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& tmp_path)>& write) {
  const std::string tmp = temporary_name_for(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  flush_to_disk(tmp);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw FileError(path, "", "cannot replace the file: " + ec.message());
  }
}

void write_text_atomically(const std::string& path, const std::string& contents) {
  write_file_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw FileError(path, "", std::string("cannot write: ") + std::strerror(errno));
    out.write(contents.data(), std::streamsize(contents.size()));
    out.flush();
    if (!out) throw FileError(path, "", "write failed (disk full?)");
  });
}

}  // namespace kp
