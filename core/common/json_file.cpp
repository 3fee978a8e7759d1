#include "common/json_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/file_error.h"

namespace kp {
namespace {

// "line L, column C" of a byte offset (0-based) in text.
std::string position_of(std::string_view text, std::size_t at) {
  at = std::min(at, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error
// while parsing value - invalid literal; last read: 'x'" -> "syntax error while parsing value -
// invalid literal; last read: 'x'" (the position is reported apart, in the file's own terms).
std::string reason_of(const std::string& what) {
  std::string reason = what;
  const std::size_t bracket = reason.find("] ");
  if (reason.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
    reason = reason.substr(bracket + 2);
  if (reason.rfind("parse error", 0) == 0) {
    const std::size_t colon = reason.find(": ");
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
  }
  return reason;
}

// Where a parse stopped, for errors nlohmann reports without a byte offset (out_of_range.406,
// "number overflow"): a SAX pass over the same text records the position of the last event.
struct PositionTracker : nlohmann::json_sax<nlohmann::json> {
  explicit PositionTracker(std::string_view text) : text_(text) {}
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  // position: the characters read, up to the end of the offending token (the number).
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception&) override {
    at = position >= token.size() ? position - token.size() : 0;
    found = true;
    return false;
  }
  std::string_view text_;
  std::size_t at = 0;  // 0-based offset of the token's first character
  bool found = false;
};

// The offset of the first '[' or '{' nested deeper than max_depth (outside strings), or npos.
std::size_t too_deep_at(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes,
                           const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw FileError(path, "", std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw FileError(path, "", "is a folder, not a file");
  if (!S_ISREG(st.st_mode)) throw FileError(path, "", "is not a regular file");
  if (std::size_t(st.st_size) > max_bytes)
    throw FileError(path, "",
                    "too large for " + what + " (" + std::to_string(st.st_size) +
                        " bytes; at most " + std::to_string(max_bytes) + ")");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"),
                                                          &std::fclose);
  if (!f) throw FileError(path, "", std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  text.resize(std::size_t(st.st_size));
  const std::size_t got = text.empty() ? 0 : std::fread(text.data(), 1, text.size(), f.get());
  if (std::ferror(f.get()))
    throw FileError(path, "", std::string("cannot read: ") + std::strerror(errno));
  text.resize(got);  // a file that shrank since stat
  return text;
}

nlohmann::json parse_json_text(std::string_view text, const std::string& file) {
  // nlohmann parses any depth, but copying, comparing and writing a value recurse: a file nested
  // 100,000 deep would overflow the stack later, when the session is saved.
  if (const std::size_t at = too_deep_at(text, kMaxJsonDepth); at != std::string_view::npos)
    throw FileError(file, position_of(text, at),
                    "not a file of this program (nested more than " +
                        std::to_string(kMaxJsonDepth) + " levels deep)");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    throw FileError(file, position_of(text, e.byte > 0 ? e.byte - 1 : 0),
                    "not valid JSON (" + reason_of(e.what()) + ")");
  } catch (const nlohmann::json::exception& e) {
    // out_of_range.406: a number beyond double's range ("1e400"); it carries no position.
    PositionTracker tracker(text);
    try {
      nlohmann::json::sax_parse(text, &tracker);
    } catch (const std::exception&) {
      // the position stays unknown
    }
    throw FileError(file, tracker.found ? position_of(text, tracker.at) : "",
                    "not valid JSON (" + reason_of(e.what()) + ")");
  }
}

nlohmann::json read_json_text_file(const std::string& path, std::size_t max_bytes,
                                   const std::string& what) {
  return parse_json_text(read_text_file(path, max_bytes, what), path);
}

bool is_finite_number(const nlohmann::json& j) {
  return j.is_number() && std::isfinite(j.get<double>());
}

}  // namespace kp
