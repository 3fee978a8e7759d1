// The XML reader (ELAN files) on any text: it accepts a document or throws one FileError; what
// it accepts is UTF-8 throughout (names, attribute values, text), as the JSON it ends up in needs.
#include "annotation/xml_reader.h"
#include "common/path_json.h"
#include "fuzz_input.h"

namespace {

void check_utf8(const kp::XmlElement& e, int depth) {
  kp::fuzz::require(depth <= kp::kMaxXmlDepth, "nesting within the limit");
  kp::fuzz::require(kp::is_valid_utf8(e.name) && kp::is_valid_utf8(e.text), "UTF-8 text");
  for (const auto& [key, value] : e.attributes)
    kp::fuzz::require(kp::is_valid_utf8(key) && kp::is_valid_utf8(value), "UTF-8 attributes");
  for (const kp::XmlElement& child : e.children) check_utf8(child, depth + 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  return kp::fuzz::expect_file_error_only(
      [&] { check_utf8(kp::parse_xml(kp::fuzz::as_text(data, size), "fuzz.eaf"), 0); });
}
