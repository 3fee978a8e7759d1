#pragma once
// A small, careful XML reader for the annotation files that are XML (ELAN .eaf): elements,
// attributes, character data, comments, CDATA, processing instructions and a DOCTYPE (skipped),
// the five predefined entities and character references. No DTDs, no external entities, no
// namespaces beyond keeping prefixed names as they are. Malformed input throws one FileError
// naming the line; nesting deeper than kMaxXmlDepth is refused rather than risking the stack.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kp {

inline constexpr int kMaxXmlDepth = 200;

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;
  std::string text;  // character data directly inside this element, concatenated
  int line = 0;      // where the start tag is

  const std::string* attribute(std::string_view key) const;
  std::vector<const XmlElement*> children_named(std::string_view child_name) const;
};

// Parses a whole document; returns its root element. `file` names the file in errors.
XmlElement parse_xml(std::string_view text, const std::string& file);

// Escapes text for an attribute value or character data.
std::string xml_escape(std::string_view text);

}  // namespace kp
