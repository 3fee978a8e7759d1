// `keypose mapping --motion FILE [--subject S]`: the file's labels and a suggested body mapping
// (name tables, then geometry), printed as a mapping file (docs/body-mapping.md) to check, edit
// and pass back with `keypose analyze --mapping`.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "cli/cli_options.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "common/path_json.h"
#include "motion/body_mapping.h"
#include "motion/body_mapping_suggestion.h"
#include "motion/motion_file.h"

namespace kp::cli {
namespace {

constexpr const char* kName = "keypose mapping";

struct Request {
  std::string motion, skeleton, subject, out;
  const CLI::Option* motion_option = nullptr;
  const CLI::Option* subject_option = nullptr;
};

int run_mapping(const Request& r) {
  try {
    require(r.motion_option);
  } catch (const UsageError& e) {
    return usage_failure(kName, e.what());
  }
  try {
    MotionLoadOptions options;
    options.skeleton_path = r.skeleton;
    const MotionClip clip = load_motion(r.motion, options);
    if (r.subject_option && r.subject_option->count() > 0) {
      bool known = false;
      for (const CaptureSubject& s : capture_subjects(clip)) known = known || s.prefix == r.subject;
      if (!known) throw FileError(r.motion, "", "has no subject \"" + r.subject + "\"");
    }
    const MappingSuggestion suggestion = suggest_body_mapping(
        clip, r.subject_option && r.subject_option->count() > 0 ? &r.subject : nullptr);
    nlohmann::json j = suggestion_to_json(clip, suggestion);
    j["motion"] = r.motion;
    const std::string text = json_text(j) + "\n";
    if (r.out.empty())
      std::cout << text << std::flush;
    else
      write_text_atomically(r.out, text);
    if (!suggestion.missing.empty())
      std::cerr << kName << ": not found: " << landmark_list(suggestion.missing)
                << " (add their labels under \"landmarks\")\n";
  } catch (const std::exception& e) {
    std::cerr << kName << ": " << one_line(e.what()) << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

Command add_mapping_command(CLI::App& keypose) {
  CLI::App* cmd = keypose.add_subcommand(
      "mapping",
      "Print a motion file's marker labels and a suggested body mapping (from the name tables, "
      "then the body's geometry) as a mapping file to check, edit and give to analyze --mapping.");
  cmd->footer(
      "The mapping says which markers are the hands, feet, waist, shoulders and head "
      "(docs/body-mapping.md). A suggestion from the geometry is a guess: look at it before "
      "using it.");
  auto r = std::make_shared<Request>();
  r->motion_option = cmd->add_option("--motion", r->motion,
                                     "The motion capture (C3D, BVH, ASF/AMC, CSV; required)")
                         ->type_name("FILE");
  cmd->add_option("--skeleton", r->skeleton, "The ASF skeleton of an AMC motion")
      ->type_name("FILE.asf");
  r->subject_option =
      cmd->add_option("--subject", r->subject,
                      "The subject to map (its label prefix, e.g. Dancer for Dancer:LFHD)")
          ->type_name("S");
  cmd->add_option("--out", r->out, "Where to write the mapping (default: stdout)")
      ->type_name("MAP.json");
  return {cmd, [r] { return run_mapping(*r); }};
}

}  // namespace kp::cli
