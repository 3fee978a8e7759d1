// Marker tables as text: CSV, TSV, or whitespace-separated. Header styles:
//  - one header row with "Name_x, Name_y, Name_z" (MoCap Toolbox export), "Name X" (Qualisys TSV),
//    "Name:X" or "Name.X"; optional "frame" and "time" columns;
//  - Vicon Nexus CSV: a row of marker names over every third column, then a row "X, Y, Z, ...",
//    optionally a units row ("mm") and, above, the rate on the line after "Trajectories";
//  - a Qualisys header block: "FREQUENCY <hz>", "MARKER_NAMES <names...>", then data columns.
// Comment lines start with '#'; "<n> Hz" and "units mm|cm|m" in them state the rate and units.
// Missing values are empty cells or NaN; a triple of exact zeros is a gap, as in C3D files.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "common/file_error.h"
#include "motion/file_bytes.h"
#include "motion/motion_readers.h"

namespace kp {

namespace {

struct Line {
  std::string_view text;
  int number;
};

char detect_delimiter(std::string_view header) {
  if (header.find('\t') != header.npos) return '\t';
  if (header.find(',') != header.npos) return ',';
  if (header.find(';') != header.npos) return ';';
  return ' ';
}

void split(std::string_view line, char delimiter, std::vector<std::string_view>& cells) {
  cells.clear();
  if (delimiter == ' ') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      if (i > start) cells.push_back(line.substr(start, i - start));
    }
    return;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    std::string_view cell = line.substr(start, end == line.npos ? line.npos : end - start);
    while (!cell.empty() && (cell.front() == ' ' || cell.front() == '"')) cell.remove_prefix(1);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '"' || cell.back() == '\r'))
      cell.remove_suffix(1);
    cells.push_back(cell);
    if (end == line.npos) break;
    start = end + 1;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "Head_FL_x" -> ("Head_FL", 0); "LFHD Y" -> ("LFHD", 1); otherwise axis -1.
std::pair<std::string, int> split_axis_suffix(std::string_view cell) {
  if (cell.size() >= 3) {
    const char sep = cell[cell.size() - 2];
    const char axis = char(std::tolower(static_cast<unsigned char>(cell.back())));
    if ((sep == '_' || sep == ' ' || sep == ':' || sep == '.') && axis >= 'x' && axis <= 'z')
      return {std::string(cell.substr(0, cell.size() - 2)), axis - 'x'};
  }
  return {std::string(cell), -1};
}

bool parse_cell(std::string_view cell, float& value) {
  if (cell.empty()) return value = NAN, true;
  const std::string l = cell.size() <= 4 ? lower(cell) : std::string();
  if (l == "nan" || l == "na" || l == "-nan") return value = NAN, true;
  const char* first = cell.data() + (cell[0] == '+' ? 1 : 0);
  const auto [p, ec] = std::from_chars(first, cell.data() + cell.size(), value);
  return ec == std::errc() && p == cell.data() + cell.size() && !std::isinf(value);
}

// "inf", "-Infinity", "1e39" (beyond float): a number, but not a coordinate; not a units word.
bool is_infinity(std::string_view cell) {
  if (!cell.empty() && (cell[0] == '+' || cell[0] == '-')) cell.remove_prefix(1);
  double value = 0;
  const auto [p, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (p != cell.data() + cell.size() || cell.empty()) return false;
  return ec == std::errc::result_out_of_range || std::isinf(value) ||
         std::fabs(value) > double(std::numeric_limits<float>::max());
}

// Numbers stated in comments: "60 Hz", "units mm".
void read_comment(std::string_view line, MotionFileInfo& info) {
  const std::string l = lower(line);
  const std::size_t hz = l.find("hz");
  if (hz != l.npos && !info.frame_rate_stated) {
    std::size_t start = hz;
    while (start > 0 && (l[start - 1] == ' ')) --start;
    std::size_t digits = start;
    while (digits > 0 &&
           (std::isdigit(static_cast<unsigned char>(l[digits - 1])) || l[digits - 1] == '.'))
      --digits;
    double rate = 0;
    if (digits < start &&
        std::from_chars(l.data() + digits, l.data() + start, rate).ec == std::errc() && rate > 0 &&
        rate < 1e6) {
      info.frame_rate = rate;
      info.frame_rate_stated = true;
    }
  }
  for (const auto& [word, scale] :
       {std::pair{"units mm", 0.001}, {"units cm", 0.01}, {"units m", 1.0}}) {
    const std::size_t at = l.find(word);
    if (at != l.npos && !info.units_stated) {
      const std::size_t after = at + std::string_view(word).size();
      if (after < l.size() && std::isalpha(static_cast<unsigned char>(l[after]))) continue;
      info.units_to_metres = scale;
      info.units_label = std::string(word + 6);
      info.units_stated = true;
    }
  }
}

// A row such as "Frame,Sub Frame,X,Y,Z,X,Y,Z".
bool has_bare_axes(std::string_view line, char delimiter) {
  std::vector<std::string_view> cells;
  split(line, delimiter, cells);
  int axes = 0;
  for (std::string_view c : cells)
    axes += c.size() == 1 && (std::tolower(static_cast<unsigned char>(c[0])) >= 'x');
  return axes >= 3;
}

// "NO_OF_FRAMES 1500", "TIME_STAMP ...": an upper-case key with underscores.
bool is_key_line(const std::vector<std::string_view>& cells) {
  if (cells.empty() || cells[0].size() < 3) return false;
  for (char c : cells[0])
    if (!(std::isupper(static_cast<unsigned char>(c)) || c == '_' ||
          std::isdigit(static_cast<unsigned char>(c))))
      return false;
  return true;
}

}  // namespace

MotionClip read_marker_table_raw(const std::string& path, MotionFileInfo& info) {
  const MappedFile file(path);
  const std::string_view text = file.bytes();
  info.format = lower(path.substr(path.size() >= 4 ? path.size() - 3 : 0));
  std::vector<Line> lines;
  for (std::size_t start = 0, number = 1; start < text.size(); ++number) {
    std::size_t end = text.find('\n', start);
    if (end == text.npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({line, int(number)});
    start = end + 1;
  }
  std::vector<std::string_view> cells;
  // Find the header: the first row whose cells carry x/y/z suffixes, or an X,Y,Z row under names.
  std::vector<std::string> names;
  std::vector<int> column_point, column_axis;  // per column
  int time_column = -1;
  std::size_t data_start = 0;
  char delimiter = ',';
  std::vector<std::string> qualisys_names;
  for (std::size_t i = 0; i < lines.size() && names.empty(); ++i) {
    const std::string_view line = lines[i].text;
    if (line.empty()) continue;
    if (line[0] == '#') {
      read_comment(line, info);
      continue;
    }
    delimiter = detect_delimiter(line);
    split(line, delimiter, cells);
    if (std::all_of(cells.begin(), cells.end(), [](std::string_view c) { return c.empty(); }))
      continue;  // a line of blanks (or of empty cells) only
    const std::string key = lower(cells[0]);
    if (key == "frequency" && cells.size() >= 2) {
      float rate = 0;
      if (parse_cell(cells[1], rate) && rate > 0)
        info.frame_rate = rate, info.frame_rate_stated = true;
      continue;
    }
    if (key == "trajectories" && i + 1 < lines.size()) {
      float rate = 0;
      split(lines[i + 1].text, detect_delimiter(lines[i + 1].text), cells);
      if (!cells.empty() && parse_cell(cells[0], rate) && rate > 0)
        info.frame_rate = rate, info.frame_rate_stated = true;
      continue;
    }
    if (key == "marker_names") {
      qualisys_names.assign(cells.begin() + 1, cells.end());
      continue;
    }
    column_point.assign(cells.size(), -1);
    column_axis.assign(cells.size(), -1);
    std::vector<std::string> found;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto [name, axis] = split_axis_suffix(cells[c]);
      const std::string l = lower(cells[c]);
      if (axis < 0) {
        if (l == "time" || l == "time_s" || l == "time (s)") time_column = int(c);
        continue;
      }
      if (axis == 0 || found.empty() || found.back() != name) found.push_back(name);
      column_point[c] = int(found.size()) - 1;
      column_axis[c] = axis;
    }
    // Vicon: "X,Y,Z" cells under a row of names.
    bool bare_axes = false;
    if (found.empty() && i > 0) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string l = lower(cells[c]);
        if (l.size() == 1 && l[0] >= 'x' && l[0] <= 'z')
          column_axis[c] = l[0] - 'x', bare_axes = true;
      }
    }
    if (bare_axes) {
      std::vector<std::string_view> above;
      split(lines[i - 1].text, delimiter, above);
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (column_axis[c] < 0) continue;
        if (column_axis[c] == 0) {
          const std::string n = c < above.size() && !above[c].empty()
                                    ? std::string(above[c])
                                    : "Point" + std::to_string(found.size() + 1);
          found.push_back(n);
        }
        if (!found.empty()) column_point[c] = int(found.size()) - 1;
      }
    }
    if (!found.empty()) {
      names = found;
      data_start = i + 1;
    } else if (!qualisys_names.empty()) {
      // Qualisys without a column header: the data starts here, 3 columns per marker at the end.
      names = qualisys_names;
      const std::size_t first =
          cells.size() >= names.size() * 3 ? cells.size() - names.size() * 3 : 0;
      column_point.assign(cells.size(), -1);
      column_axis.assign(cells.size(), -1);
      for (std::size_t c = first; c < cells.size(); ++c)
        column_point[c] = int((c - first) / 3), column_axis[c] = int((c - first) % 3);
      data_start = i;
    } else if ((i + 1 < lines.size() && has_bare_axes(lines[i + 1].text, delimiter)) ||
               is_key_line(cells)) {
      continue;  // names over Vicon's X,Y,Z row, or a "KEY value" line of a header block
    } else {
      throw FileError(path, "line " + std::to_string(lines[i].number),
                      "no marker columns found (expected headers like Name_x, \"Name X\" or "
                      "Vicon's X,Y,Z row)");
    }
  }
  if (names.empty()) throw FileError(path, "", "no header and no data found");

  MotionClip clip;
  clip.point_names = names;
  const std::size_t points = names.size();
  // A row holds at least one byte per cell: bound the allocation by the file's size.
  clip.xyz.reserve(std::min(text.size(), (lines.size() - data_start) * points * 3));
  std::vector<float> row(points * 3);
  int last_column = 0;  // every data row must reach the last marker column (bounds allocation)
  for (std::size_t c = 0; c < column_point.size(); ++c)
    if (column_point[c] >= 0) last_column = int(c);
  std::vector<double> times;
  for (std::size_t i = data_start; i < lines.size(); ++i) {
    const std::string_view line = lines[i].text;
    if (line.empty() || line[0] == '#') continue;
    split(line, delimiter, cells);
    if (cells.empty()) continue;  // a line of blanks only
    if (int(cells.size()) <= last_column) {
      float v;
      if (clip.frame_count > 0 && !parse_cell(cells[0], v)) break;  // Vicon's next block
      throw FileError(path, "line " + std::to_string(lines[i].number),
                      "the row has " + std::to_string(cells.size()) + " cells; the header has " +
                          std::to_string(last_column + 1));
    }
    bool numeric = false;
    std::fill(row.begin(), row.end(), NAN);
    for (std::size_t c = 0; c < cells.size() && c < column_point.size(); ++c) {
      if (column_point[c] < 0) continue;
      float v;
      if (is_infinity(cells[c]))
        throw FileError(
            path, "line " + std::to_string(lines[i].number) + ", column " + std::to_string(c + 1),
            "not a finite number: \"" + std::string(cells[c].substr(0, 30)) + "\"");
      if (!parse_cell(cells[c], v) && clip.frame_count == 0 &&
          std::isalpha(static_cast<unsigned char>(cells[c][0]))) {
        numeric = false;  // a units row ("mm") between the header and the data
        break;
      }
      if (!parse_cell(cells[c], v))
        throw FileError(
            path, "line " + std::to_string(lines[i].number) + ", column " + std::to_string(c + 1),
            "not a number: \"" + std::string(cells[c].substr(0, 30)) + "\"");
      row[std::size_t(column_point[c]) * 3 + std::size_t(column_axis[c])] = v;
      numeric = true;
    }
    if (!numeric) {
      if (clip.frame_count == 0) continue;  // units row under Vicon's X,Y,Z
      break;  // a following section (Vicon's next block): the markers end here
    }
    if (time_column >= 0 && std::size_t(time_column) < cells.size()) {
      float t;
      if (parse_cell(cells[std::size_t(time_column)], t) && std::isfinite(t)) times.push_back(t);
    }
    for (std::size_t p = 0; p < points; ++p) {
      float* v = row.data() + p * 3;
      if (v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f) v[0] = v[1] = v[2] = NAN;
      if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2])) v[0] = v[1] = v[2] = NAN;
    }
    clip.xyz.insert(clip.xyz.end(), row.begin(), row.end());
    ++clip.frame_count;
  }
  if (clip.frame_count == 0) throw FileError(path, "", "the table has a header but no data rows");
  if (!info.frame_rate_stated && times.size() >= 2) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < times.size(); ++i) steps.push_back(times[i] - times[i - 1]);
    std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
    const double step = steps[steps.size() / 2];
    if (step > 0) {
      // Times are printed to a few decimals: 0.016667 s is 60 Hz, not 59.9988.
      const double rate = 1.0 / step;
      info.frame_rate = std::fabs(rate - std::round(rate)) < 0.01 * rate ? std::round(rate) : rate;
      info.frame_rate_stated = true;
    }
  }
  if (!times.empty()) clip.start_time_s = times[0];
  return clip;
}

}  // namespace kp
