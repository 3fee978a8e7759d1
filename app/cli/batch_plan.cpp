#include "cli/batch_plan.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>

#include "analysis/analysis_json.h"
#include "audio/audio_file.h"
#include "common/file_error.h"
#include "common/json_file.h"
#include "common/path_json.h"
#include "common/version.h"

namespace kp::cli {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Motion files a folder scan pairs, in order of preference when a stem has several (the
// generator writes the same dance as C3D and BVH).
const std::vector<std::string> kMotionExtensions = {".c3d", ".bvh", ".amc", ".csv", ".tsv"};

int rank_in(const std::vector<std::string>& list, const std::string& ext) {
  const auto it = std::find(list.begin(), list.end(), ext);
  return it == list.end() ? -1 : int(it - list.begin());
}

struct Found {
  std::vector<fs::path> music, motion;
};

// The generic form of a relative path ("take1/aizu"), as names in the summary and outputs.
std::string name_of(const fs::path& relative_stem) {
  return relative_stem.generic_string();
}

std::string absolute_string(const fs::path& p) {
  return fs::absolute(p).lexically_normal().string();
}

// The cells of one CSV line (RFC 4180 quoting); false for an unterminated quote.
bool csv_cells(const std::string& line, std::vector<std::string>& cells) {
  cells.assign(1, std::string());
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return !quoted;
}

nlohmann::json file_fingerprint(const std::string& path) {
  if (path.empty()) return nullptr;
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  const auto modified = fs::last_write_time(path, ec);
  return {{"path", path_to_json(absolute_string(path))},
          {"size", ec ? -1 : (long long)size},
          {"modified_ns", ec ? 0
                             : (long long)std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   modified.time_since_epoch())
                                   .count()}};
}

}  // namespace

std::vector<BatchItem> plan_from_folders(const std::vector<std::string>& folders,
                                         const std::string& skip) {
  std::map<std::string, Found> stems;
  std::map<std::string, int> prefixes;
  const fs::path skipped = skip.empty() ? fs::path() : fs::absolute(skip).lexically_normal();
  for (const std::string& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw FileError(folder, "", "is not a folder");
    // With several folders each name starts with its folder's own name ("a/", "a-2/" for a second
    // folder of that name), so two never collide and files of two folders are never paired.
    std::string prefix;
    if (folders.size() > 1) {
      fs::path whole = fs::absolute(folder).lexically_normal();
      if (whole.filename().empty()) whole = whole.parent_path();
      std::string base = whole.filename().string();
      if (base.empty()) base = "root";
      const int seen = prefixes[base]++;
      prefix = (seen ? base + "-" + std::to_string(seen + 1) : base) + "/";
    }
    fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw FileError(folder, "", "cannot be read: " + ec.message());
    for (; it != fs::recursive_directory_iterator();) {
      if (!it->is_regular_file(ec)) {
        it.increment(ec);
        if (ec) throw FileError(folder, "", "cannot be read: " + ec.message());
        continue;
      }
      const fs::path p = it->path();
      it.increment(ec);
      if (ec) throw FileError(folder, "", "cannot be read: " + ec.message());
      if (!skipped.empty()) {
        const fs::path rel = fs::absolute(p).lexically_normal().lexically_relative(skipped);
        if (!rel.empty() && *rel.begin() != "..") continue;  // inside --out
      }
      const std::string ext = lower(p.extension().string());
      const bool music = rank_in(music_file_extensions(), ext) >= 0;
      const bool motion = rank_in(kMotionExtensions, ext) >= 0;
      if (!music && !motion) continue;
      const fs::path relative = p.lexically_relative(folder);
      Found& f = stems[prefix + name_of(relative.parent_path() / relative.stem())];
      (music ? f.music : f.motion).push_back(p);
    }
  }
  std::vector<BatchItem> items;
  for (auto& [name, f] : stems) {
    BatchItem item;
    item.name = name;
    auto pick = [&item](std::vector<fs::path>& files, const std::vector<std::string>& order) {
      std::sort(files.begin(), files.end(), [&order](const fs::path& a, const fs::path& b) {
        return rank_in(order, lower(a.extension().string())) <
               rank_in(order, lower(b.extension().string()));
      });
      for (std::size_t i = 1; i < files.size(); ++i)
        item.notes.push_back("also " + files[i].filename().string() + ", not analysed");
      return files.empty() ? std::string() : files.front().string();
    };
    item.files.audio = pick(f.music, music_file_extensions());
    item.files.motion = pick(f.motion, kMotionExtensions);
    if (item.files.audio.empty())
      item.notes.push_back("no music of the same name: the motion alone");
    if (item.files.motion.empty())
      item.notes.push_back("no motion of the same name: the music alone");
    items.push_back(std::move(item));
  }
  return items;
}

std::vector<BatchItem> plan_from_manifest(const std::string& path) {
  std::string text = read_text_file(path, std::size_t(64) << 20, "a batch manifest");
  if (text.rfind("\xEF\xBB\xBF", 0) == 0)
    text.erase(0, 3);  // the byte order mark spreadsheets write
  const fs::path base = fs::path(path).parent_path();
  std::vector<std::string> header;
  std::vector<BatchItem> items;
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    std::vector<std::string> cells;
    if (!csv_cells(line, cells))
      throw FileError(path, "line " + std::to_string(line_number), "unterminated quote");
    if (cells.size() == 1 && cells[0].find_first_not_of(" \t") == std::string::npos) continue;
    if (header.empty()) {
      for (std::string& c : cells) header.push_back(lower(c));
      for (const std::string& c : header)
        if (c != "music" && c != "motion" && c != "skeleton" && c != "offset" && c != "params" &&
            c != "name")
          throw FileError(path, "line 1",
                          "unknown column \"" + c +
                              "\" (the columns are music, motion, skeleton, offset, params, name)");
      if (std::find(header.begin(), header.end(), "music") == header.end() &&
          std::find(header.begin(), header.end(), "motion") == header.end())
        throw FileError(path, "line 1", "a manifest needs a music or a motion column");
      continue;
    }
    if (cells.size() > header.size())
      throw FileError(path, "line " + std::to_string(line_number),
                      "more cells than the header names");
    BatchItem item;
    auto file = [&base](const std::string& cell) {
      if (cell.empty()) return std::string();
      const fs::path p(cell);
      return p.is_absolute() ? cell : (base / p).lexically_normal().string();
    };
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& key = header[i];
      if (key == "music") item.files.audio = file(cells[i]);
      if (key == "motion") item.files.motion = file(cells[i]);
      if (key == "skeleton") item.files.skeleton = file(cells[i]);
      if (key == "params") item.params = file(cells[i]);
      if (key == "offset" && !cells[i].empty()) item.offset = cells[i];
      if (key == "name") item.name = cells[i];
    }
    if (item.files.audio.empty() && item.files.motion.empty())
      throw FileError(path, "line " + std::to_string(line_number),
                      "names neither music nor motion");
    if (item.name.empty())
      item.name = fs::path(item.files.motion.empty() ? item.files.audio : item.files.motion)
                      .stem()
                      .string();
    // A name is a path under --out: never absolute, never climbing out of it.
    const fs::path as_path(item.name);
    if (as_path.is_absolute() ||
        std::any_of(as_path.begin(), as_path.end(), [](const fs::path& c) { return c == ".."; }))
      throw FileError(path, "line " + std::to_string(line_number),
                      "the name \"" + item.name + "\" would be outside --out");
    items.push_back(std::move(item));
  }
  // Two rows of one name would write one output: a later one gets "-2", "-3"... (a name no row
  // has).
  std::set<std::string> taken;
  for (BatchItem& item : items) {
    std::string name = item.name;
    for (int k = 2; taken.count(name); ++k) name = item.name + "-" + std::to_string(k);
    item.name = name;
    taken.insert(name);
  }
  return items;
}

std::vector<BatchItem> shard_of(const std::vector<BatchItem>& items, int k, int n) {
  std::vector<BatchItem> out;
  for (std::size_t i = std::size_t(k - 1); i < items.size(); i += std::size_t(n))
    out.push_back(items[i]);
  return out;
}

nlohmann::json input_fingerprint(const AnalysisFiles& files, const std::string& params_file,
                                 const nlohmann::json& parameters, const std::string& offset,
                                 const std::string& method) {
  return {{"music", file_fingerprint(files.audio)},
          {"motion", file_fingerprint(files.motion)},
          {"skeleton", file_fingerprint(files.skeleton)},
          {"mapping", file_fingerprint(files.mapping)},
          {"params_file", file_fingerprint(params_file)},
          {"parameters", parameters},
          {"offset", offset},
          {"method", method},
          {"program_version", kProgramVersion}};
}

bool output_is_current(const std::string& path, const nlohmann::json& fingerprint) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const nlohmann::json j = read_json_file(path);
    return j.is_object() && j.contains("batch") && j["batch"] == fingerprint;
  } catch (const std::exception&) {
    return false;  // unreadable: analysed again
  }
}

}  // namespace kp::cli
