#include "motion/file_bytes.h"

#include <cstdio>
#include <memory>

#include "common/file_error.h"

namespace kp {

std::string read_file_bytes(const std::string& path, std::size_t max_bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                      &std::fclose);
  if (!file) throw FileError(path, "", "cannot open the file");
  if (std::fseek(file.get(), 0, SEEK_END) != 0) throw FileError(path, "", "cannot seek the file");
  const long size = std::ftell(file.get());
  if (size < 0) throw FileError(path, "", "cannot tell the file's size");
  if (std::size_t(size) > max_bytes)
    throw FileError(path, "", "the file is " + std::to_string(size) + " bytes, over the limit of " +
                                  std::to_string(max_bytes));
  std::rewind(file.get());
  std::string bytes(std::size_t(size), '\0');
  if (size > 0 && std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
    throw FileError(path, "", "cannot read the file");
  return bytes;
}

}  // namespace kp
