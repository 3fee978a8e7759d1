#pragma once
// One analysis of a performance's files, as `keypose analyze` and `keypose batch` both run it:
// the capture is read while the music is analysed, the body comes from a mapping file or the name
// tables, and everything wrong with a file is one FileError naming it.
#include <functional>
#include <string>
#include <vector>

#include "analysis/analysis_json.h"
#include "analysis/pipeline.h"

namespace kp::cli {

struct AnalysisFiles {
  std::string audio;     // "" = none
  std::string motion;    // "" = none
  std::string skeleton;  // the ASF of an AMC ("" = found beside it)
  std::string mapping;   // a body mapping file (docs/body-mapping.md); "" = the name tables
};

struct AnalysisRun {
  AnalysisResult result;
  // What a person should know, one line each: what a careful read of the motion file skipped or
  // repaired (frames missing from a cut file), the offset estimate and its confidence (or that
  // none was found), the speed curves a partial body cannot measure.
  std::vector<std::string> notes;
  AnalysisSources sources;  // the files read and the body mapping: what the analysis file records
};

// `inputs` gives the clocks, method and tempo; its audio and motion (a source read by the motion
// stage, or with no music the clip and body themselves) are filled here.
// `progress_for(duration_s)` may return a callback for the analysis of that long a recording.
AnalysisRun analyse_files(const AnalysisFiles& files, AnalysisInputs inputs,
                          const Parameters& parameters,
                          const std::function<ProgressCallback(double)>& progress_for = {});

// A --params file: the thresholds, and optionally "mapping", a body mapping file's path relative
// to the --params file, which fills `mapping_path` unless it is already set.
Parameters read_parameters_file(const std::string& path, std::string& mapping_path);

}  // namespace kp::cli
