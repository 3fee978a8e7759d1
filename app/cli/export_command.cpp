// keypose export --session S.json | --analysis A.json --format F --out PATH [--lang en|ja]
// Formats: csv, json, audacity, eaf (files); c3d-events (the capture as C3D with the key poses
// as events); clips (a folder with one BVH or C3D per motion primitive); pdf (the key pose sheet).
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "annotation/analysis_import.h"
#include "annotation/annotation_export.h"
#include "annotation/key_pose_sheet.h"
#include "annotation/motion_export.h"
#include "annotation/session_file.h"
#include "cli/cli.h"
#include "common/file_error.h"
#include "motion/motion_file.h"

namespace kp::cli {
namespace {

constexpr const char* kFormats = "csv|json|audacity|eaf|c3d-events|clips|pdf";

struct ExportArguments {
  std::string session, analysis, format, out, lang = "en";
};

// Parses "--key value" pairs; a message for the first problem, or nullopt.
std::optional<std::string> parse(const std::vector<std::string>& args, ExportArguments& a) {
  const std::map<std::string, std::string*> options = {{"--session", &a.session},
                                                       {"--analysis", &a.analysis},
                                                       {"--format", &a.format},
                                                       {"--out", &a.out},
                                                       {"--lang", &a.lang}};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto it = options.find(args[i]);
    if (it == options.end()) return "unknown argument '" + args[i] + "'";
    if (i + 1 >= args.size()) return args[i] + " needs a value";
    *it->second = args[++i];
  }
  if (a.session.empty() == a.analysis.empty()) return "give one of --session and --analysis";
  if (a.out.empty()) return "--out is required";
  const std::string formats = std::string("|") + kFormats + "|";
  if (a.format.empty() || formats.find("|" + a.format + "|") == std::string::npos)
    return "--format must be one of " + std::string(kFormats);
  if (a.lang != "en" && a.lang != "ja") return "--lang must be en or ja";
  return std::nullopt;
}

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
    std::cerr << "keypose export: warning: " << e.what() << " (continuing without the motion)\n";
    return std::nullopt;
  }
}

void run_export(const ExportArguments& a) {
  Session s = a.session.empty() ? session_from_analysis_file(a.analysis) : read_session(a.session);
  const bool needs_motion = a.format == "c3d-events" || a.format == "clips";
  const bool wants_motion = needs_motion || a.format == "pdf" || s.annotations.frame_rate <= 0;
  std::optional<MotionClip> clip;
  if (wants_motion) clip = motion_of(s, needs_motion);
  if (clip && s.annotations.frame_rate <= 0) {
    s.annotations.frame_rate = clip->frame_rate;
    s.annotations.motion_start_s = clip->start_time_s;
  }
  if (clip && s.annotations.duration_s <= 0) s.annotations.duration_s = clip->duration_s();
  const AnnotationDocument& d = s.annotations;
  const ExportSource source{s.music_path, s.motion_path, s.offset_s};

  if (a.format == "csv") {
    write_key_poses_csv(a.out, d);
  } else if (a.format == "json") {
    write_key_poses_json(a.out, d, source);
  } else if (a.format == "audacity") {
    write_audacity_labels(a.out, d);
  } else if (a.format == "eaf") {
    write_elan_eaf(a.out, d, source);
  } else if (a.format == "c3d-events") {
    write_c3d_with_key_poses(a.out, *clip, d);
  } else if (a.format == "clips") {
    const auto written = write_primitive_clips(a.out, s.motion_path, *clip, d);
    for (const std::string& path : written) std::cout << path << "\n";
  } else {  // pdf
    SheetOptions options;
    options.language = a.lang;
    options.title =
        std::filesystem::path(a.session.empty() ? a.analysis : a.session).stem().string();
    options.clip = clip ? &*clip : nullptr;
    write_key_pose_sheet(a.out, d, source, options);
  }
}

}  // namespace

int export_command(const std::vector<std::string>& args) {
  ExportArguments a;
  if (const auto problem = parse(args, a)) {
    std::cerr << "keypose export: " << *problem << "\n";
    return kExitBadArguments;
  }
  try {
    run_export(a);
  } catch (const std::exception& e) {  // FileError names file, position and reason
    std::cerr << "keypose export: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace kp::cli
