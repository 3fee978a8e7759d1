#pragma once
// Atomic file replacement: write everything to a temporary file beside the target, flush it,
// then rename over the target, so a crash or a full disk never leaves a half-written file where a
// good one was.
#include <functional>
#include <string>

namespace kp {

// Calls write(tmp_path) to produce the file, then renames tmp_path onto path. Throws FileError
// (naming path) when writing or renaming fails; the temporary file is removed on failure.
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& tmp_path)>& write);

// Convenience for text and binary contents already in memory.
void write_text_atomically(const std::string& path, const std::string& contents);

}  // namespace kp
