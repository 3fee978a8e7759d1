#include "cli/analysis_run.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "analysis/analysis_json.h"
#include "audio/audio_file.h"
#include "audio/sample_source.h"
#include "common/file_error.h"
#include "motion/body_mapping.h"
#include "motion/body_model.h"
#include "motion/motion_file.h"
#include "motion/rule_inputs.h"

namespace kp::cli {
namespace {

// The body the analysis measures: the mapping file's, else the name tables' best match. A partial
// body is analysed (the result lists the curves it cannot measure); FileError when nothing can be.
BodyModel body_of(const MotionClip& clip, const AnalysisFiles& files,
                  const std::optional<BodyMapping>& mapping) {
  try {
    return body_for_analysis(clip, mapping ? &*mapping : nullptr);
  } catch (const BodyModelError& e) {
    if (mapping)
      throw FileError(files.mapping, "",
                      "leaves " + landmark_list(e.missing()) +
                          " unmapped, so no speed curve of the method can be measured");
    throw FileError(files.motion, "",
                    "cannot find " + landmark_list(e.missing()) +
                        " among its marker labels: give --mapping MAP.json (keypose mapping "
                        "--motion FILE suggests one)");
  } catch (const std::invalid_argument& e) {  // a label the capture does not have
    throw FileError(files.mapping, "", e.what());
  }
}

}  // namespace

AnalysisRun analyse_files(const AnalysisFiles& files, AnalysisInputs inputs,
                          const Parameters& parameters,
                          const std::function<ProgressCallback(double)>& progress_for) {
  MotionFileInfo info;
  std::optional<BodyMapping> mapping;
  if (!files.mapping.empty()) mapping = read_body_mapping(files.mapping);
  // Read beside the music (below), a capture that cannot be read stops the music's analysis at
  // once (as a cancel: the pipeline then throws the capture's error), and no progress is shown
  // before it has been read: a bad file gives its one line and nothing else.
  std::atomic<bool> motion_failed{false};
  std::atomic<bool> motion_read{files.audio.empty() || files.motion.empty()};
  // The capture as the analysis needs it: read, at least two frames, its body found.
  const auto load = [&files, &mapping, &info, &motion_failed, &motion_read]() -> LoadedMotion {
    try {
      MotionLoadOptions options;
      options.skeleton_path = files.skeleton;
      auto clip = std::make_shared<MotionClip>(load_motion(files.motion, options, &info));
      if (clip->frame_count < 2) throw FileError(files.motion, "", "has fewer than two frames");
      auto body = std::make_shared<BodyModel>(body_of(*clip, files, mapping));
      motion_read = true;
      return {std::move(clip), std::move(body)};
    } catch (...) {
      motion_failed = true;
      throw;
    }
  };
  double duration = 0.0;
  if (!files.audio.empty()) {
    // Opened here (a file that cannot be read fails before any work), read a block at a time
    // by the analysis. The capture is read by the motion stage, on its own thread while the
    // music is analysed (analysis/pipeline.h, MotionSource).
    std::shared_ptr<const SampleSource> music = open_audio_samples(files.audio);
    duration = music->duration_s();
    inputs.audio_source.identity = files.audio;
    inputs.audio_source.open = [music] { return music; };
    if (!files.motion.empty())  // what `load` reads: the capture, its skeleton and its mapping
      inputs.motion_source = {files.motion + '\n' + files.skeleton + '\n' + files.mapping, load};
  } else if (!files.motion.empty()) {  // nothing to read beside it: read it first, for its length
    LoadedMotion motion = load();
    duration = motion.clip->duration_s();
    inputs.motion = std::move(motion.clip);
    inputs.body = std::move(motion.body);
  }
  ProgressCallback progress = progress_for ? progress_for(duration) : ProgressCallback{};
  if (progress)
    progress = [shown = std::move(progress), &motion_read](double f) {
      if (motion_read) shown(f);
    };
  AnalysisRun run;
  run.result = analyze(inputs, parameters, progress, &motion_failed);
  run.sources = {files.audio, files.motion, files.skeleton,
                 mapping ? body_mapping_to_json(*mapping) : nlohmann::json(nullptr)};
  for (const std::string& note : info.notes) run.notes.push_back("warning: " + note);
  const AnalysisResult& r = run.result;
  std::vector<std::string>& notes = run.notes;
  if (r.offset_estimate) {
    const OffsetEstimate& e = *r.offset_estimate;
    if (!e.found) {
      notes.push_back(
          "warning: the offset could not be estimated (too few stops or beats); the analysis "
          "used offset 0");
    } else {
      char line[256];
      std::snprintf(line, sizeof line,
                    "offset estimated: %.3f s, drift %.0f ppm, confidence %.2f (%d of %d stops on "
                    "beats; runner-up %.3f s with %d)",
                    e.best.mapping.offset_s, e.best.mapping.drift_ppm, e.confidence,
                    e.best.stops_on_beats, e.stops, e.second.mapping.offset_s,
                    e.second.stops_on_beats);
      notes.push_back(line);
    }
  }
  if (const std::string missing = missing_rule_inputs_text(r.missing_rule_inputs); !missing.empty())
    notes.push_back(
        "warning: part of the body is missing, so these speed curves are not measured: " + missing);
  return run;
}

Parameters read_parameters_file(const std::string& path, std::string& mapping_path) {
  nlohmann::json j = read_json_file(path);
  if (j.is_object() && j.contains("mapping")) {
    const nlohmann::json m = j["mapping"];
    j.erase("mapping");
    if (!m.is_string()) throw FileError(path, "mapping", "expected the path of a mapping file");
    if (mapping_path.empty()) {
      const std::filesystem::path given(m.get<std::string>());
      mapping_path = given.is_absolute()
                         ? given.string()
                         : (std::filesystem::path(path).parent_path() / given).string();
    }
  }
  try {
    return Parameters::from_json(j);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, "", e.what());
  }
}

}  // namespace kp::cli
