#include "eval/key_pose_reference.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/file_error.h"
#include "common/json_file.h"

namespace kp {
namespace {

constexpr std::size_t kMaxReferenceBytes = 64u << 20;  // a reference is small; refuse the absurd

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::optional<double> parse_number(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == sep)
      out.push_back(line.substr(start, i - start)), start = i + 1;
  return out;
}

void check_time(const std::string& path, const std::string& where, double t) {
  if (!std::isfinite(t) || t < 0.0 || t > 1e7)
    throw FileError(path, where, "time " + std::to_string(t) + " s is not a valid time");
}

KeyPoseReference read_json(const std::string& path, const std::string& text) {
  const nlohmann::json j = parse_json_text(text, path);
  KeyPoseReference ref;
  ref.format = "json";
  const nlohmann::json* list = nullptr;
  if (j.is_array())
    list = &j;
  else if (j.is_object()) {
    for (const char* key : {"keyposes", "key_poses"})
      if (j.contains(key)) list = &j[key];
    if (j.contains("tempo") && j["tempo"].is_object() && j["tempo"].contains("period_s") &&
        j["tempo"]["period_s"].is_number())
      ref.beat_period_s = j["tempo"]["period_s"].get<double>();
    else if (j.contains("beat_period_s") && j["beat_period_s"].is_number())
      ref.beat_period_s = j["beat_period_s"].get<double>();
  }
  if (!list || !list->is_array())
    throw FileError(path, "", "no \"keyposes\" array (expected {\"keyposes\": [...]})");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto& k = (*list)[i];
    const std::string where = "keyposes[" + std::to_string(i) + "]";
    const nlohmann::json* t = nullptr;
    if (k.is_number())
      t = &k;
    else if (k.is_object()) {
      if (k.contains("status") && k["status"] == "rejected") continue;
      for (const char* key : {"time_s", "time"})
        if (k.contains(key)) t = &k[key];
    }
    if (!t || !t->is_number()) throw FileError(path, where, "no time (a number or \"time_s\")");
    check_time(path, where, t->get<double>());
    ref.times_s.push_back(t->get<double>());
  }
  return ref;
}

// One record of a delimited table (RFC 4180 quoting: "a ""b"", c" is one cell; a quoted cell may
// span lines). Returns false at the end of the text; `line_no` counts the physical lines read.
bool next_record(std::string_view text, std::size_t& at, char sep, int& line_no,
                 std::vector<std::string>& cells) {
  cells.clear();
  if (at >= text.size()) return false;
  ++line_no;
  std::string cell;
  bool quoted = false;
  for (; at < text.size(); ++at) {
    const char c = text[at];
    if (quoted) {
      if (c == '"' && at + 1 < text.size() && text[at + 1] == '"') {
        cell += '"';
        ++at;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line_no;
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == sep) {
      cells.push_back(std::move(cell));
      cell.clear();
    } else if (c == '\n') {
      ++at;
      break;
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(std::move(cell));
  return true;
}

std::string header_name(std::string_view cell) {
  std::string name;
  for (char ch : cell)
    if (!std::isspace(static_cast<unsigned char>(ch)))
      name += char(std::tolower(static_cast<unsigned char>(ch)));
  return name;
}

KeyPoseReference read_table(const std::string& path, const std::string& text) {
  KeyPoseReference ref;
  ref.format = "csv";
  const char sep =
      text.find('\t') != std::string::npos && text.find(',') == std::string::npos
          ? '\t'
          : (text.find(';') != std::string::npos && text.find(',') == std::string::npos ? ';'
                                                                                        : ',');
  std::vector<std::string> cells;
  std::size_t at = 0;
  int column = -1, status_column = -1, line_no = 0;
  while (true) {
    const int first_line = line_no + 1;
    if (!next_record(text, at, sep, line_no, cells)) break;
    if ((cells.size() == 1 && cells[0].empty()) || (!cells[0].empty() && cells[0][0] == '#'))
      continue;
    const std::string where = "line " + std::to_string(first_line);
    if (column < 0) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string name = header_name(cells[c]);
        if (column < 0 && (name == "time" || name == "time_s" || name == "seconds" || name == "t" ||
                           name == "time(s)"))
          column = int(c);
        if (name == "status") status_column = int(c);
      }
      if (column >= 0) continue;  // that was the header
      status_column = -1;
      for (std::size_t c = 0; c < cells.size() && column < 0; ++c)
        if (parse_number(cells[c])) column = int(c);
      if (column < 0) {
        if (first_line == 1) continue;  // a header without a time column name: the first number
        throw FileError(path, where, "no numeric time column");
      }
    }
    if (column >= int(cells.size())) throw FileError(path, where, "missing the time column");
    // A reviewed export lists rejected key poses too: they are not truth.
    if (status_column >= 0 && status_column < int(cells.size()) &&
        is_rejected_label(cells[status_column]))
      continue;
    const auto t = parse_number(cells[column]);
    if (!t) throw FileError(path, where, "'" + cells[column] + "' is not a time");
    check_time(path, where, *t);
    ref.times_s.push_back(*t);
  }
  return ref;
}

KeyPoseReference read_audacity(const std::string& path, const std::string& text) {
  KeyPoseReference ref;
  ref.format = "audacity";
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '\\') continue;  // "\" lines carry a label's frequency range
    const auto cells = split(line, '\t');
    const auto t = parse_number(cells[0]);
    const std::string where = "line " + std::to_string(line_no);
    if (!t || (cells.size() >= 2 && !parse_number(cells[1])))
      throw FileError(path, where, "not an Audacity label (start<TAB>end<TAB>label)");
    if (cells.size() >= 3 && is_rejected_label(cells[2])) continue;
    check_time(path, where, *t);
    ref.times_s.push_back(*t);
  }
  return ref;
}

}  // namespace

bool is_rejected_label(std::string_view label) {
  while (!label.empty() && std::isspace(static_cast<unsigned char>(label.front())))
    label.remove_prefix(1);
  constexpr std::string_view kRejected = "rejected";
  if (label.substr(0, kRejected.size()) != kRejected) return false;
  label.remove_prefix(kRejected.size());
  while (!label.empty() && std::isspace(static_cast<unsigned char>(label.back())))
    label.remove_suffix(1);
  return label.empty() || label.front() == ':';
}

KeyPoseReference read_key_pose_reference(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".json" && ext != ".csv" && ext != ".tsv" && ext != ".txt" && ext != ".labels")
    throw FileError(path, "",
                    "unknown reference format (expected .json, .csv, .tsv, .txt or .labels)");
  const std::string text = read_text_file(path, kMaxReferenceBytes, "a key pose reference");
  KeyPoseReference ref = ext == ".json"                     ? read_json(path, text)
                         : (ext == ".csv" || ext == ".tsv") ? read_table(path, text)
                                                            : read_audacity(path, text);
  std::sort(ref.times_s.begin(), ref.times_s.end());
  return ref;
}

}  // namespace kp
