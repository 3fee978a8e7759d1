#include "annotation/json_document.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "common/file_error.h"

namespace kp {

std::string read_json_text(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "", std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw FileError(path, "", "cannot read");
  if (std::size_t(size) > max_bytes)
    throw FileError(path, "", "too large (" + std::to_string(size) + " bytes)");
  std::string text(std::size_t(size), '\0');
  in.seekg(0);
  if (!in.read(text.data(), size)) throw FileError(path, "", "cannot read");
  return text;
}

nlohmann::json parse_json_document(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string reason = e.what();
    const std::size_t colon = reason.rfind(": ");
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw FileError(file, "line " + std::to_string(line) + ", column " + std::to_string(column),
                    "not valid JSON (" + reason + ")");
  }
}

}  // namespace kp
