#include "annotation/json_document.h"

#include "common/json_file.h"

namespace kp {

std::string read_json_text(const std::string& path, std::size_t max_bytes) {
  return read_text_file(path, max_bytes, "an annotation or session file");
}

nlohmann::json parse_json_document(const std::string& text, const std::string& file) {
  return parse_json_text(text, file);
}

}  // namespace kp
