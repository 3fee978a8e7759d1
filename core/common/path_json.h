#pragma once
// File paths are bytes (POSIX): a name written by an old Windows or Mac tool may be Latin-1 or
// Shift_JIS, not UTF-8, and JSON strings must be UTF-8. So a path goes into JSON losslessly as
// (docs/export-formats.md, "Paths"):
//   - a plain JSON string when it is valid UTF-8 (almost always);
//   - otherwise an object {"percent_encoded": "caf%E9.c3d"}: every byte outside printable ASCII
//     (below 0x21 or above 0x7E) and '%' itself written as %XX (upper-case hex), every other byte
//     as itself. Decoding it gives back exactly the original bytes.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace kp {

// Strict UTF-8: no overlong forms, no surrogates (U+D800-DFFF), nothing above U+10FFFF.
bool is_valid_utf8(std::string_view text);
// The length of the longest prefix of text that is valid UTF-8.
std::size_t valid_utf8_prefix(std::string_view text);

std::string percent_encode_path(std::string_view bytes);

// The path as JSON (see above); "" stays "". Json: nlohmann::json or nlohmann::ordered_json.
template <typename Json = nlohmann::json>
Json path_to_json(const std::string& path) {
  if (is_valid_utf8(path)) return Json(path);
  return Json{{"percent_encoded", percent_encode_path(path)}};
}
// Reads either form back. Throws std::invalid_argument("<where>: ...") for anything else (the
// readers turn it into a FileError naming the file and field).
std::string path_from_json(const nlohmann::json& j, const std::string& where);

// Throws std::invalid_argument for a '%' not followed by two hex digits.
std::string percent_decode_path(std::string_view text);

// Text for a person (a message, a title): valid UTF-8 as it is, every byte that is not part of
// valid UTF-8 as "\xE9", so "caf\xE9.c3d" reads as what it is and is always valid UTF-8.
std::string readable_text(std::string_view bytes);

// j.dump(indent), never throwing: a string that is not UTF-8 (it cannot come from the readers,
// which check) is written with U+FFFD in its place rather than failing a save.
template <typename Json>
std::string json_text(const Json& j, int indent = 2) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace kp
