// `keypose batch`: every performance of folders or a manifest analysed, in parallel, resumable and
// shardable (README.md, "Batch"): one analysis JSON per performance under --out and a summary
// CSV; a failed file never stops the batch.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/analysis_json.h"
#include "analysis/time_mapping.h"
#include "cli/analysis_run.h"
#include "cli/batch_plan.h"
#include "cli/cli.h"
#include "cli/cli_options.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "common/json_file.h"
#include "common/path_json.h"

namespace kp::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kName = "keypose batch";
constexpr const char* kSummaryHeader =
    "performance,music,motion,status,tempo_bpm,beats,key_poses,offset_s,offset_confidence,"
    "seconds,notes,error";

// Set by SIGINT/SIGTERM: no new performance starts; the running ones finish and are written.
std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl+C ends it at once
  std::signal(SIGTERM, SIG_DFL);
}

struct Request {
  std::vector<std::string> folders;
  std::string manifest, out, params, offset = "0", method = "music", shard, merge;
  int jobs = 0;
  bool force = false;
  const CLI::Option* jobs_option = nullptr;
};

// One row of the summary.
struct Outcome {
  std::string status;  // "analysed", "up to date" or "failed"
  double tempo_bpm = 0.0, offset_s = 0.0, seconds = 0.0;
  std::optional<double> offset_confidence;
  std::size_t beats = 0, key_poses = 0;
  std::vector<std::string> notes;
  std::string error;
};

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

// The figures of an analysis file (one written now, or the one an earlier run left).
void read_figures(const nlohmann::json& j, Outcome& o) {
  if (const auto t = j.find("tempo"); t != j.end() && t->contains("bpm") && (*t)["bpm"].is_number())
    o.tempo_bpm = (*t)["bpm"].get<double>();
  if (const auto b = j.find("beats"); b != j.end() && b->is_array()) o.beats = b->size();
  if (const auto k = j.find("keyposes"); k != j.end() && k->is_array()) o.key_poses = k->size();
  if (const auto in = j.find("inputs"); in != j.end() && in->contains("offset_s"))
    o.offset_s = (*in)["offset_s"].get<double>();
  if (const auto e = j.find("offset_estimate"); e != j.end() && e->contains("confidence"))
    o.offset_confidence = (*e)["confidence"].get<double>();
}

// The analysis inputs the command's options give (a manifest row may set its own offset).
AnalysisInputs inputs_for(const Request& r, const std::string& offset) {
  AnalysisInputs in;
  in.method = r.method == "motion" ? Method::Motion : Method::Music;
  if (offset == "auto") {
    in.estimate_offset = true;
    in.apply_estimated_offset = true;
  }
  if (offset != "auto")
    std::from_chars(offset.data(), offset.data() + offset.size(), in.offset_s);  // checked
  return in;
}

Outcome run_one(const Request& r, const BatchItem& item, const Parameters& common_parameters,
                const nlohmann::json& common_parameters_json) {
  Outcome o;
  o.notes = item.notes;
  const auto started = Clock::now();
  const std::string out = (fs::path(r.out) / (item.name + ".analysis.json")).string();
  try {
    const std::string offset = item.offset.value_or(r.offset);
    if (offset != "auto") {
      // A manifest's cell, checked as --offset is.
      double v = 0.0;
      const auto parsed = std::from_chars(offset.data(), offset.data() + offset.size(), v);
      if (parsed.ec != std::errc() || parsed.ptr != offset.data() + offset.size() ||
          !std::isfinite(v) || std::abs(v) > kMaxOffsetS)
        throw FileError(r.manifest, item.name, "offset \"" + offset + "\" is not seconds or auto");
    }
    AnalysisFiles files = item.files;
    Parameters parameters = common_parameters;
    nlohmann::json parameters_json = common_parameters_json;
    if (!item.params.empty()) {
      // A row's own params file, with its own "mapping" (which wins over the command's).
      std::string row_mapping;
      parameters = read_parameters_file(item.params, row_mapping);
      if (!row_mapping.empty()) files.mapping = row_mapping;
      parameters_json = parameters.to_json();
    }
    const nlohmann::json fingerprint =
        input_fingerprint(files, item.params, parameters_json, offset, r.method);
    if (!r.force && output_is_current(out, fingerprint)) {
      read_figures(read_json_file(out), o);
      o.status = "up to date";
      return o;
    }
    if (!item.files.audio.empty() && item.files.motion.empty() && offset == "auto")
      throw FileError(item.files.audio, "", "--offset auto needs the motion too");
    const AnalysisRun run = analyse_files(files, inputs_for(r, offset), parameters);
    const AnalysisResult& result = run.result;
    for (const std::string& note : run.notes) o.notes.push_back(note);
    nlohmann::json j = analysis_to_json(result, run.sources);
    j["batch"] = fingerprint;
    fs::create_directories(fs::path(out).parent_path());
    write_text_atomically(out, json_text(j) + "\n");
    read_figures(j, o);
    o.status = "analysed";
  } catch (const std::bad_alloc&) {
    o.status = "failed";
    o.error = "out of memory (an input is too large)";
  } catch (const std::exception& e) {
    o.status = "failed";
    o.error = one_line(e.what());
  }
  o.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return o;
}

std::string summary_row(const BatchItem& item, const Outcome& o) {
  const bool figures = o.status != "failed";
  return csv_cell(item.name) + "," + csv_cell(readable_text(item.files.audio)) + "," +
         csv_cell(readable_text(item.files.motion)) + "," + o.status + "," +
         (figures && o.tempo_bpm > 0 ? number(o.tempo_bpm, 1) : "") + "," +
         (figures ? std::to_string(o.beats) : "") + "," +
         (figures ? std::to_string(o.key_poses) : "") + "," +
         (figures ? number(o.offset_s, 3) : "") + "," +
         (o.offset_confidence ? number(*o.offset_confidence, 2) : "") + "," + number(o.seconds, 2) +
         "," + csv_cell(readable_text(joined(o.notes))) + "," + csv_cell(readable_text(o.error));
}

std::string duration_text(double seconds) {
  const long s = std::lround(seconds);
  return s >= 60 ? std::to_string(s / 60) + "m" + std::to_string(s % 60) + "s"
                 : std::to_string(s) + "s";
}

// The progress on stderr: one rewritten line on a terminal, a line per performance otherwise.
class Progress {
public:
  explicit Progress(std::size_t total) : total_(total), tty_(::isatty(STDERR_FILENO) != 0) {}
  void done(const BatchItem& item, const Outcome& o) {
    const std::lock_guard lock(mutex_);
    ++done_;
    failed_ += o.status == "failed";
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = done_ < total_ ? elapsed / double(done_) * double(total_ - done_) : 0.0;
    if (o.status == "failed") {
      if (tty_) std::cerr << "\r\033[K";
      std::cerr << kName << ": " << item.name << ": " << o.error << "\n";
    }
    if (tty_) {
      std::cerr << "\r\033[K" << kName << ": " << done_ << "/" << total_ << " ("
                << int(100 * done_ / std::max<std::size_t>(1, total_)) << "%";
      if (failed_) std::cerr << ", " << failed_ << " failed";
      std::cerr << "), about " << duration_text(left) << " left" << std::flush;
    } else if (o.status != "failed") {
      std::cerr << kName << ": [" << done_ << "/" << total_ << "] " << item.name << ": " << o.status
                << " (" << number(o.seconds, 1) << " s)\n";
    }
  }
  void finish() {
    if (tty_) std::cerr << "\r\033[K";
  }

private:
  std::mutex mutex_;
  const std::size_t total_;
  std::size_t done_ = 0, failed_ = 0;
  const bool tty_;
  const Clock::time_point start_ = Clock::now();
};

// "K/N" with 1 <= K <= N; false otherwise.
bool parse_shard(const std::string& text, int& k, int& n) {
  const std::regex form("([0-9]{1,6})/([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(text, m, form)) return false;
  k = std::stoi(m[1]);
  n = std::stoi(m[2]);
  return n >= 1 && k >= 1 && k <= n;
}

int merge_summaries(const std::string& dir) {
  try {
    std::map<int, fs::path> parts;
    int shards = 0;
    const std::regex form("summary-([0-9]+)-of-([0-9]+)\\.csv");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw FileError(dir, "", "is not a folder");
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::smatch m;
      const std::string file = entry.path().filename().string();
      if (!std::regex_match(file, m, form)) continue;
      const int k = std::stoi(m[1]), n = std::stoi(m[2]);
      if (n < 1 || k < 1 || k > n)
        throw FileError(entry.path().string(), "",
                        "is not the summary of a shard K of N, 1 <= K <= N");
      if (parts.count(k))
        throw FileError(entry.path().string(), "", "is a second summary of shard " + m[1].str());
      if (shards && n != shards)
        throw FileError(
            entry.path().string(), "",
            "is of another split (" + m[2].str() + " shards, not " + std::to_string(shards) + ")");
      shards = n;
      parts[k] = entry.path();
    }
    if (parts.empty()) throw FileError(dir, "", "holds no summary-K-of-N.csv");
    std::string merged = std::string(kSummaryHeader) + "\n";
    std::size_t rows = 0;
    for (const auto& [k, path] : parts) {
      std::istringstream in(read_text_file(path.string(), std::size_t(256) << 20, "a summary"));
      std::string line;
      if (!std::getline(in, line) || line != kSummaryHeader)
        throw FileError(path.string(), "line 1", "is not a keypose batch summary");
      for (; std::getline(in, line);)
        if (!line.empty()) merged += line + "\n", ++rows;
    }
    const std::string out = (fs::path(dir) / "summary.csv").string();
    write_text_atomically(out, merged);
    std::cout << out << ": " << rows << " performances from " << parts.size() << " of " << shards
              << " shards\n";
    if (int(parts.size()) < shards) {
      std::cerr << kName << ": " << shards - int(parts.size()) << " of the " << shards
                << " shard summaries are missing\n";
      return kExitBadInput;
    }
  } catch (const std::exception& e) {
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

int run_batch(Request& r) {
  if (!r.merge.empty()) return merge_summaries(r.merge);
  if (r.folders.empty() == r.manifest.empty())
    return usage_failure(kName, "give folders (--in DIR) or a --manifest, not both");
  if (r.out.empty()) return usage_failure(kName, "--out DIR is required");
  int k = 1, n = 1;
  if (!r.shard.empty() && !parse_shard(r.shard, k, n))
    return usage_failure(kName, "--shard needs K/N with 1 <= K <= N, not '" + r.shard + "'");
  std::vector<BatchItem> items;
  Parameters parameters;
  std::string unused_mapping;
  try {
    items =
        r.manifest.empty() ? plan_from_folders(r.folders, r.out) : plan_from_manifest(r.manifest);
    if (!r.params.empty()) parameters = read_parameters_file(r.params, unused_mapping);
    fs::create_directories(r.out);
  } catch (const std::exception& e) {
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  if (!unused_mapping.empty())
    for (BatchItem& item : items)
      if (item.files.mapping.empty()) item.files.mapping = unused_mapping;
  items = shard_of(items, k, n);
  const nlohmann::json parameters_json = parameters.to_json();

  std::vector<Outcome> outcomes(items.size());
  std::vector<char> ran(items.size(), 0);  // not vector<bool>: the workers write apart
  std::atomic<std::size_t> next{0};
  Progress progress(items.size());
  g_stop = false;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const int jobs = r.jobs > 0 ? r.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> workers;
  for (int w = 0; w < std::min<int>(jobs, int(items.size())); ++w)
    workers.emplace_back([&] {
      for (std::size_t i; !g_stop && (i = next++) < items.size();) {
        outcomes[i] = run_one(r, items[i], parameters, parameters_json);
        ran[i] = 1;
        progress.done(items[i], outcomes[i]);
      }
    });
  for (std::thread& t : workers) t.join();
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  std::string summary = std::string(kSummaryHeader) + "\n";
  std::size_t analysed = 0, current = 0, failed = 0, not_run = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    Outcome o = outcomes[i];
    if (!ran[i]) {
      o.status = "not run";
      o.error = "the batch was interrupted first";
      ++not_run;
    }
    analysed += o.status == "analysed";
    current += o.status == "up to date";
    failed += o.status == "failed";
    summary += summary_row(items[i], o) + "\n";
  }
  const std::string name =
      n > 1 ? "summary-" + std::to_string(k) + "-of-" + std::to_string(n) + ".csv" : "summary.csv";
  const std::string summary_path = (fs::path(r.out) / name).string();
  try {
    write_text_atomically(summary_path, summary);
  } catch (const std::exception& e) {
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  std::cout << summary_path << ": " << analysed << " analysed, " << current << " up to date, "
            << failed << " failed";
  if (not_run) std::cout << ", " << not_run << " not run (interrupted)";
  std::cout << "\n";
  if (not_run) return 130;  // as a shell reports an interrupted command
  return failed ? kExitBadInput : kExitOk;
}

}  // namespace

Command add_batch_command(CLI::App& keypose) {
  CLI::App* cmd = keypose.add_subcommand(
      "batch",
      "Analyse every performance of folders (music and motion paired by file stem) or of a "
      "manifest CSV, in parallel; one analysis JSON each and a summary CSV under --out.");
  cmd->footer(
      "A re-run skips a performance whose analysis records the same inputs (path, size, "
      "modification time), parameters and program version, unless --force. --shard K/N runs "
      "every N-th performance from the K-th and writes summary-K-of-N.csv; --merge-summaries "
      "DIR joins them. Exit status 1 when any performance failed (each listed in the summary and "
      "on stderr), 130 when interrupted (what finished is written).");
  auto r = std::make_shared<Request>();
  cmd->add_option("--in", r->folders, "Folders to search (recursively); may be repeated")
      ->type_name("DIR");
  cmd->add_option("--manifest", r->manifest,
                  "A CSV of the performances: columns music, motion, skeleton, offset, params, "
                  "name (relative paths from its folder)")
      ->type_name("M.csv");
  cmd->add_option("--out", r->out, "The folder for the analyses and the summary (required)")
      ->type_name("DIR");
  cmd->add_option("--jobs", r->jobs, "Performances analysed at once (default: the cores)")
      ->type_name("N")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--params", r->params, "Detection parameters (JSON) for every performance")
      ->type_name("P.json");
  cmd->add_option("--offset", r->offset,
                  "Seconds to add to motion times to get music times, or auto (estimated per "
                  "performance); a manifest's offset column wins")
      ->type_name("S|auto")
      ->check(word_or_finite_in("auto", -kMaxOffsetS, kMaxOffsetS));
  cmd->add_option("--method", r->method, "music (default) or motion")
      ->type_name("music|motion")
      ->check(one_of({"music", "motion"}));
  cmd->add_flag("--force", r->force, "Analyse again even what is up to date");
  cmd->add_option("--shard", r->shard, "Run the K-th of N equal parts (1 <= K <= N)")
      ->type_name("K/N");
  cmd->add_option("--merge-summaries", r->merge,
                  "Join the summary-K-of-N.csv files of DIR into DIR/summary.csv, and nothing else")
      ->type_name("DIR");
  return {cmd, [r] { return run_batch(*r); }};
}

}  // namespace kp::cli
