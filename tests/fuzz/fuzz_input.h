#pragma once
// What every harness of tests/fuzz shares: the input written to a file of a given name (the
// readers take paths, as the command line and the application do), and the rule that a reader
// may refuse an input only with a FileError. Any other exception, a crash, a hang or a sanitizer
// report is a bug: libFuzzer stops on it and keeps the input (tests/fuzz/README.md).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "common/file_error.h"

namespace kp::fuzz {

// A folder of this process's own (several fuzzers and the ctest replays may run at once).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(base && *base ? base : "/tmp") /
                              ("kp_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes bytes to scratch_dir()/name and returns the path.
inline std::string write_input(const std::string& name, std::string_view bytes) {
  const std::string path = (scratch_dir() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) std::abort();
  std::fclose(f);
  return path;
}

inline std::string_view as_text(const uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs read(); a FileError is a fine answer to a bad file, anything else escapes (a bug).
template <typename Read>
int expect_file_error_only(Read read) {
  try {
    read();
  } catch (const FileError&) {
    // the reader refused the input, as it should
  }
  return 0;
}

// The fuzzer's own check (kept in release builds, unlike assert).
inline void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
  }
}

}  // namespace kp::fuzz
