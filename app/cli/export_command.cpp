// keypose export --session S.json | --analysis A.json --format F --out PATH [--lang en|ja]
// The formats are the table of core/annotation/export_formats.h.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "annotation/analysis_import.h"
#include "annotation/export_formats.h"
#include "annotation/session_file.h"
#include "cli/cli.h"
#include "cli/cli_options.h"
#include "common/file_error.h"
#include "motion/motion_file.h"

namespace kp::cli {
namespace {

constexpr const char* kName = "keypose export";

struct ExportArguments {
  std::string session, analysis, format, out, lang = "en";
};

// The capture, when a format needs it (required) or can use it (optional: frame numbers and
// stick figures), read once.
std::optional<MotionClip> motion_of(const Session& s, bool required) {
  if (s.motion_path.empty()) {
    if (required)
      throw FileError(s.motion_path, "",
                      "this export needs the motion capture, and the session has none");
    return std::nullopt;
  }
  try {
    return load_motion(s.motion_path);
  } catch (const std::exception& e) {
    if (required) throw;
    std::cerr << kName << ": warning: " << one_line(e.what())
              << " (continuing without the motion)\n";
    return std::nullopt;
  }
}

void run_export(const ExportArguments& a) {
  const ExportFormat& format = *find_export_format(a.format);  // CLI11 checked the key
  Session s = a.session.empty() ? session_from_analysis_file(a.analysis) : read_session(a.session);
  // Without a frame rate in the file, the capture gives the frame numbers.
  const bool wants_motion = format.uses_motion || s.annotations.frame_rate <= 0;
  std::optional<MotionClip> clip;
  if (wants_motion) clip = motion_of(s, format.needs_motion);
  if (clip && s.annotations.frame_rate <= 0) {
    s.annotations.frame_rate = clip->frame_rate;
    s.annotations.motion_start_s = clip->start_time_s;
  }
  if (clip && s.annotations.duration_s <= 0) s.annotations.duration_s = clip->duration_s();
  ExportInputs inputs;
  inputs.document = &s.annotations;
  inputs.source = {s.music_path, s.motion_path, s.offset_s, s.drift_ppm};
  inputs.clip = clip ? &*clip : nullptr;
  inputs.language = a.lang;
  inputs.title = std::filesystem::path(a.session.empty() ? a.analysis : a.session).stem().string();
  const std::vector<std::string> written = write_export(format, a.out, inputs);
  if (format.writes_folder)
    for (const std::string& path : written) std::cout << path << "\n";
}

std::vector<std::string> format_keys() {
  std::vector<std::string> keys;
  for (const ExportFormat& f : export_formats()) keys.push_back(f.key);
  return keys;
}

// "Formats: csv: the active key poses as a CSV table; ..." for --help.
std::string formats_help() {
  std::string text = "Formats:";
  for (const ExportFormat& f : export_formats()) {
    text += std::string("\n  ") + f.key + ": " + f.description;
    if (f.writes_folder) text += " (--out is a folder)";
    if (f.needs_motion) text += " (needs the motion capture)";
  }
  return text;
}

int run_export_command(const ExportArguments& a) {
  if (a.session.empty() == a.analysis.empty())
    return usage_failure(kName, "give one of --session and --analysis");
  if (a.out.empty()) return usage_failure(kName, "--out is required");
  if (a.format.empty()) return usage_failure(kName, "--format is required");
  try {
    run_export(a);
  } catch (const std::exception& e) {  // FileError names file, position and reason
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

Command add_export_command(CLI::App& keypose) {
  CLI::App* cmd = keypose.add_subcommand(
      "export", "Write the key poses of a session (or an analysis) in another tool's format.");
  cmd->footer(formats_help());
  auto a = std::make_shared<ExportArguments>();
  cmd->add_option("--session", a->session, "The session to export")->type_name("S.json");
  cmd->add_option("--analysis", a->analysis, "Or an analysis written by keypose analyze")
      ->type_name("A.json");
  cmd->add_option("--format", a->format, "The format to write (required)")
      ->type_name(export_format_keys())
      ->check(one_of(format_keys()));
  cmd->add_option("--out", a->out, "The file (or folder, for clips) to write (required)")
      ->type_name("PATH");
  cmd->add_option("--lang", a->lang, "The language of the key pose sheet (default en)")
      ->type_name("en|ja")
      ->check(one_of({"en", "ja"}));
  return {cmd, [a] { return run_export_command(*a); }};
}

}  // namespace kp::cli
