#pragma once
// Reading the annotation files that are XML (ELAN .eaf) into a small element tree, through expat
// (libexpat1-dev), which rejects everything XML 1.0 forbids (malformed markup, characters outside
// XML's set such as a surrogate &#xD800;, bytes that are not in the document's encoding).
// Entity declarations are refused (no entity expansion); namespaces are not processed (prefixed
// names stay as they are). Malformed input throws one FileError naming the line; nesting deeper
// than kMaxXmlDepth is refused rather than building an absurd tree.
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

// Escapes text for an attribute value or character data; what XML cannot hold (control
// characters, bytes that are not UTF-8) becomes U+FFFD, so the output is always well-formed.
std::string xml_escape(std::string_view text);

}  // namespace kp
