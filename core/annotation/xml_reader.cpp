// The XML reader on expat (Debian's libexpat1-dev), which checks everything XML 1.0 requires:
// well-formedness, the character set (no surrogates or forbidden control characters, even as
// character references), the encoding (raw bytes that are not UTF-8 in a UTF-8 document), entity
// references. This file only builds the element tree and adds two limits of its own.
#include "annotation/xml_reader.h"

#include <expat.h>

#include <algorithm>
#include <memory>

#include "common/file_error.h"
#include "common/path_json.h"

namespace kp {
namespace {

class TreeBuilder {
public:
  TreeBuilder(XML_Parser parser, const std::string& file) : parser_(parser), file_(file) {
    XML_SetUserData(parser_, this);
    XML_SetElementHandler(parser_, &TreeBuilder::start, &TreeBuilder::end);
    XML_SetCharacterDataHandler(parser_, &TreeBuilder::characters);
    XML_SetEntityDeclHandler(parser_, &TreeBuilder::entity_declaration);
    XML_SetSkippedEntityHandler(parser_, &TreeBuilder::skipped_entity);
  }

  XmlElement parse(std::string_view text) {
    whole_ = text;
    // Fed in pieces: XML_Parse takes an int length.
    constexpr std::size_t kPiece = 1 << 20;
    do {
      const std::size_t n = std::min(kPiece, text.size());
      const bool last = n == text.size();
      if (XML_Parse(parser_, text.data(), int(n), last ? XML_TRUE : XML_FALSE) != XML_STATUS_OK)
        fail();
      text.remove_prefix(n);
    } while (!text.empty());
    return std::move(root_);
  }

private:
  [[noreturn]] void fail() {
    const XML_Error code = XML_GetErrorCode(parser_);
    std::string why = code == XML_ERROR_ABORTED ? refusal_ : std::string(XML_ErrorString(code));
    // expat calls a byte that is not UTF-8 an "invalid token": say what it is (the usual cause is
    // a file saved as Latin-1 or UTF-16 while it says UTF-8).
    const auto at = XML_GetCurrentByteIndex(parser_);
    if (code == XML_ERROR_INVALID_TOKEN && at >= 0 && valid_utf8_prefix(whole_) <= std::size_t(at))
      why = "not UTF-8 text (a byte that is not part of a UTF-8 character, e.g. Latin-1 or UTF-16)";
    throw FileError(file_, "line " + std::to_string(XML_GetCurrentLineNumber(parser_)),
                    "malformed XML: " + why);
  }
  void refuse(std::string why) {
    if (refusal_.empty()) refusal_ = std::move(why);
    XML_StopParser(parser_, XML_FALSE);
  }

  static void start(void* self, const XML_Char* name, const XML_Char** attributes) {
    auto& b = *static_cast<TreeBuilder*>(self);
    if (int(b.open_.size()) >= kMaxXmlDepth) return b.refuse("elements nested too deeply");
    // Only the innermost open element gains children, so the pointers to the open ones stay valid.
    XmlElement* e = b.open_.empty() ? &b.root_ : &b.open_.back()->children.emplace_back();
    e->name = name;
    e->line = int(XML_GetCurrentLineNumber(b.parser_));
    for (const XML_Char** a = attributes; a[0]; a += 2) e->attributes.emplace_back(a[0], a[1]);
    b.open_.push_back(e);
  }
  static void end(void* self, const XML_Char*) {
    static_cast<TreeBuilder*>(self)->open_.pop_back();
  }
  static void characters(void* self, const XML_Char* text, int length) {
    auto& b = *static_cast<TreeBuilder*>(self);
    if (!b.open_.empty()) b.open_.back()->text.append(text, std::size_t(length));
  }
  // Annotation files never declare entities; refusing them rules out entity expansion attacks.
  static void entity_declaration(void* self, const XML_Char*, int, const XML_Char*, int,
                                 const XML_Char*, const XML_Char*, const XML_Char*,
                                 const XML_Char*) {
    static_cast<TreeBuilder*>(self)->refuse("entity declarations are not allowed");
  }
  // An entity expat could not expand (declared in an external DTD it does not read).
  static void skipped_entity(void* self, const XML_Char* name, int) {
    static_cast<TreeBuilder*>(self)->refuse(std::string("undefined entity &") + name + ";");
  }

  XML_Parser parser_;
  const std::string& file_;
  std::string_view whole_;  // the text being parsed
  XmlElement root_;
  std::vector<XmlElement*> open_;
  std::string refusal_;
};

struct ParserFree {
  void operator()(XML_ParserStruct* p) const { XML_ParserFree(p); }
};

// The length of the UTF-8 sequence starting at text[i] when it is a valid XML character, else 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > text.size()) return 0;
  unsigned cp = n == 1 ? c : n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : (c & 0x07);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) >> 6) != 2) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  const unsigned min[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < min[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  if (cp == 0xFFFE || cp == 0xFFFF) return 0;  // not XML characters
  return n;
}

}  // namespace

const std::string* XmlElement::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::children_named(std::string_view child_name) const {
  std::vector<const XmlElement*> out;
  for (const XmlElement& c : children)
    if (c.name == child_name) out.push_back(&c);
  return out;
}

XmlElement parse_xml(std::string_view text, const std::string& file) {
  const std::unique_ptr<XML_ParserStruct, ParserFree> parser(XML_ParserCreate(nullptr));
  if (!parser) throw FileError(file, "", "out of memory for the XML parser");
  return TreeBuilder(parser.get(), file).parse(text);
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t n = utf8_length(text, i);
    if (n == 0 || (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r')) {
      out += "\xEF\xBF\xBD";  // U+FFFD: what XML cannot hold (a control character, not UTF-8)
      ++i;
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      // Character references, so that a parser's normalisation keeps them (in attributes too).
      case '\t':
        out += "&#9;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out.append(text.substr(i, n));
    }
    i += n;
  }
  return out;
}

}  // namespace kp
