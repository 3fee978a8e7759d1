#include "annotation/xml_reader.h"

#include <algorithm>
#include <cstdint>

#include "common/file_error.h"

namespace kp {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == ':' || c == '-' || c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

void append_utf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

class Parser {
public:
  Parser(std::string_view text, const std::string& file) : s_(text), file_(file) {}

  XmlElement document() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
    skip_misc();
    if (at_end() || s_[pos_] != '<') fail("expected the root element");
    XmlElement root = element(0);
    skip_misc();
    if (!at_end()) fail("content after the root element");
    return root;
  }

private:
  [[noreturn]] void fail(const std::string& why) {
    throw FileError(file_, "line " + std::to_string(line()), "malformed XML: " + why);
  }
  bool at_end() const { return pos_ >= s_.size(); }
  bool starts(std::string_view token) const { return s_.substr(pos_, token.size()) == token; }
  // The position only moves forward, so lines are counted once, incrementally.
  int line() {
    for (const std::size_t end = std::min(pos_, s_.size()); counted_ < end; ++counted_)
      line_ += s_[counted_] == '\n';
    return line_;
  }
  void skip_spaces() {
    while (!at_end() && is_space(s_[pos_])) ++pos_;
  }
  void skip_past(std::string_view end, const char* what) {
    const std::size_t at = s_.find(end, pos_);
    if (at == std::string_view::npos) fail(std::string("unterminated ") + what);
    pos_ = at + end.size();
  }
  void skip_doctype() {
    // <!DOCTYPE root [ internal subset ]>: skip to the '>' that is outside brackets and quotes.
    int depth = 0;
    char quote = 0;
    for (; !at_end(); ++pos_) {
      const char c = s_[pos_];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '[') {
        ++depth;
      } else if (c == ']') {
        --depth;
      } else if (c == '>' && depth <= 0) {
        ++pos_;
        return;
      }
    }
    fail("unterminated DOCTYPE");
  }
  // Comments, processing instructions, a DOCTYPE and white space between elements.
  void skip_misc() {
    for (;;) {
      skip_spaces();
      if (starts("<?"))
        skip_past("?>", "processing instruction");
      else if (starts("<!--"))
        skip_past("-->", "comment");
      else if (starts("<!DOCTYPE"))
        skip_doctype();
      else
        return;
    }
  }
  std::string name() {
    const std::size_t start = pos_;
    while (!at_end() && is_name_char(s_[pos_])) ++pos_;
    if (pos_ == start) fail("expected a name");
    return std::string(s_.substr(start, pos_ - start));
  }
  // Character data up to `stop`, with entities and character references decoded.
  std::string decoded_until(char stop) {
    std::string out;
    while (!at_end() && s_[pos_] != stop) {
      const char c = s_[pos_];
      if (c == '<' && stop != '<') fail("'<' inside an attribute value");
      if (c != '&') {
        out += c;
        ++pos_;
        continue;
      }
      const std::size_t semi = s_.find(';', pos_);
      if (semi == std::string_view::npos || semi - pos_ > 12) fail("unterminated entity");
      const std::string_view entity = s_.substr(pos_ + 1, semi - pos_ - 1);
      if (entity == "amp")
        out += '&';
      else if (entity == "lt")
        out += '<';
      else if (entity == "gt")
        out += '>';
      else if (entity == "quot")
        out += '"';
      else if (entity == "apos")
        out += '\'';
      else if (entity.size() > 1 && entity[0] == '#') {
        const bool hex = entity[1] == 'x' || entity[1] == 'X';
        uint32_t cp = 0;
        const std::string_view digits = entity.substr(hex ? 2 : 1);
        if (digits.empty()) fail("empty character reference");
        for (char d : digits) {
          int v = -1;
          if (d >= '0' && d <= '9')
            v = d - '0';
          else if (hex && d >= 'a' && d <= 'f')
            v = d - 'a' + 10;
          else if (hex && d >= 'A' && d <= 'F')
            v = d - 'A' + 10;
          if (v < 0) fail("bad character reference");
          cp = cp * (hex ? 16 : 10) + uint32_t(v);
          if (cp > 0x10FFFF) fail("character reference out of range");
        }
        append_utf8(out, cp);
      } else {
        fail("unknown entity &" + std::string(entity) + ";");
      }
      pos_ = semi + 1;
    }
    return out;
  }
  XmlElement element(int depth) {
    if (depth >= kMaxXmlDepth) fail("elements nested too deeply");
    XmlElement e;
    e.line = line();
    ++pos_;  // '<'
    e.name = name();
    for (;;) {
      skip_spaces();
      if (at_end()) fail("unterminated start tag <" + e.name + ">");
      if (starts("/>")) {
        pos_ += 2;
        return e;
      }
      if (s_[pos_] == '>') {
        ++pos_;
        break;
      }
      std::string key = name();
      skip_spaces();
      if (at_end() || s_[pos_] != '=') fail("expected '=' after attribute " + key);
      ++pos_;
      skip_spaces();
      if (at_end() || (s_[pos_] != '"' && s_[pos_] != '\'')) fail("expected a quoted value");
      const char quote = s_[pos_++];
      std::string value = decoded_until(quote);
      if (at_end()) fail("unterminated attribute value");
      ++pos_;
      e.attributes.emplace_back(std::move(key), std::move(value));
    }
    // Content: text, children, comments, CDATA, until the matching end tag.
    for (;;) {
      if (at_end()) fail("missing </" + e.name + ">");
      if (starts("</")) {
        pos_ += 2;
        const std::string closing = name();
        if (closing != e.name) fail("</" + closing + "> closes <" + e.name + ">");
        skip_spaces();
        if (at_end() || s_[pos_] != '>') fail("expected '>'");
        ++pos_;
        return e;
      }
      if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (starts("<![CDATA[")) {
        const std::size_t start = pos_ + 9;
        skip_past("]]>", "CDATA section");
        e.text += s_.substr(start, pos_ - 3 - start);
      } else if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (s_[pos_] == '<') {
        e.children.push_back(element(depth + 1));
      } else {
        e.text += decoded_until('<');
      }
    }
  }

  std::string_view s_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::size_t counted_ = 0;
  int line_ = 1;
};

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
  return Parser(text, file).document();
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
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
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace kp
