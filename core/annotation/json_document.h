#pragma once
// Reading a JSON file for the annotation readers: the whole text with a size limit, parsed with
// errors that name the line and column.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace kp {

// Sessions and annotation files are small; anything larger than this is not one of them.
inline constexpr std::size_t kMaxAnnotationFileBytes = std::size_t(256) << 20;

// The file's bytes; FileError when it cannot be read or is larger than max_bytes.
std::string read_json_text(const std::string& path,
                           std::size_t max_bytes = kMaxAnnotationFileBytes);
// Parses text; FileError(file, "line L, column C", reason) when it is not JSON.
nlohmann::json parse_json_document(const std::string& text, const std::string& file);

}  // namespace kp
