#pragma once
// Reading a JSON file at a file boundary (docs/architecture.md, "Errors at file boundaries"): the
// whole text with a size limit, parsed so that anything wrong with it (not a file, unreadable, not
// JSON, a number out of double's range, a string that is not UTF-8) is one FileError naming the
// file and the line and column. No nlohmann exception leaves these functions.
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace kp {

// The file's bytes. FileError when path is a directory or not a regular file, cannot be opened or
// read, or is larger than max_bytes (the message says which, with `what` naming the kind of file
// the caller expected, e.g. "a key pose reference").
std::string read_text_file(const std::string& path, std::size_t max_bytes,
                           const std::string& what = "this kind of file");

// No file of this program nests deeper; a deeper one is refused (the values would be copied and
// written recursively).
inline constexpr int kMaxJsonDepth = 512;

// Parses text as JSON; FileError(file, "line L, column C", reason) for every problem, including
// nesting deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(std::string_view text, const std::string& file);

// Both of the above.
nlohmann::json read_json_text_file(const std::string& path, std::size_t max_bytes,
                                   const std::string& what = "this kind of file");

// A number read from a JSON value, as the readers need it: finite (nlohmann keeps integers
// beyond 2^64 and +-1e308 apart, but a value that came through as inf or NaN is not a number).
bool is_finite_number(const nlohmann::json& j);

}  // namespace kp
