#pragma once
// A forward-only scanner over text already in memory, for the BVH, ASF/AMC and CSV readers:
// whitespace-separated tokens and numbers (std::from_chars, no allocation), with the line number
// computed only when an error needs it.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "common/file_error.h"

namespace kp {

class TextScanner {
public:
  TextScanner(const std::string& path, std::string_view text) : path_(path), text_(text) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::size_t offset() const { return pos_; }
  void seek(std::size_t offset) { pos_ = offset; }
  std::string_view text() const { return text_; }

  // Next whitespace-separated token; empty at the end of the text.
  std::string_view token() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::string_view peek() {
    const std::size_t saved = pos_;
    std::string_view t = token();
    pos_ = saved;
    return t;
  }
  void expect(std::string_view word) {
    const std::string_view t = token();
    if (t != word) fail("expected \"" + std::string(word) + "\", found \"" + shown(t) + "\"");
  }
  // The rest of the current line (without the newline), moving past it.
  std::string_view rest_of_line() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::string_view line = text_.substr(start, pos_ - start);
    if (pos_ < text_.size()) ++pos_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }

  // A finite number; fails with the line number when there is none or it is NaN/Inf.
  double number(std::string_view what) {
    skip_space();
    double value = 0.0;
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    if (first < last && *first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || (ptr < last && !is_space(*ptr))) {
      if (pos_ >= text_.size()) fail("the file ends where " + std::string(what) + " should be");
      fail("expected a number for " + std::string(what) + ", found \"" + shown(peek()) + "\"");
    }
    if (!std::isfinite(value)) fail(std::string(what) + " is not a finite number");
    pos_ = std::size_t(ptr - text_.data());
    return value;
  }
  long long integer(std::string_view what) {
    const double v = number(what);
    if (v != std::floor(v) || std::fabs(v) > 9e15)
      fail(std::string(what) + " must be a whole number");
    return (long long)v;
  }

  int line_number() const { return line_at(pos_); }
  int line_at(std::size_t offset) const {
    int line = 1;
    for (std::size_t i = 0; i < offset && i < text_.size(); ++i) line += text_[i] == '\n';
    return line;
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw FileError(path_, "line " + std::to_string(line_number()), reason);
  }

  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }

private:
  static std::string shown(std::string_view t) {
    if (t.empty()) return "end of file";
    return std::string(t.substr(0, 40));
  }
  const std::string& path_;
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace kp
