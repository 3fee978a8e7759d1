#pragma once
// The `keypose analyze` output (docs/export-formats.md, keypose.analysis/1) and reading it back for
// `keypose evaluate`. Extra members beyond the contract: "beat_source", "methods" (both methods'
// key pose times, for side-by-side scoring), "thresholds" (m/s per speed curve) and
// "program_version".
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/analysis_result.h"

namespace kp {

inline constexpr const char* kAnalysisSchema = "keypose.analysis/1";

// The files an analysis read, as its "inputs" record them (with the rhythm and clocks the result
// holds), so that the analysis can be run again from its file (annotation/analysis_import.h).
struct AnalysisSources {
  std::string audio_path;       // empty: no audio
  std::string motion_path;      // empty: no motion
  std::string skeleton_path;    // the ASF of an AMC; empty: found beside it
  nlohmann::json body_mapping;  // the body mapping used (motion/body_mapping.h); null: the names'
};

nlohmann::json analysis_to_json(const AnalysisResult& result, const AnalysisSources& sources);
// The "structure" member: {"text": "A A B A'", "primitives": [{start_s, end_s, class, mirrored,
// distance_m}], "classes": [{label, occurrences (indices into primitives), typical, spread_m}]}.
nlohmann::json structure_to_json(const DanceStructure& structure);

// What `keypose evaluate` needs from an analysis file.
struct AnalysisSummary {
  std::string method;                         // "music" or "motion"
  std::optional<double> beat_period_s;        // tempo.period_s when there were beats
  std::vector<double> keyposes;               // the chosen method's key pose times
  std::optional<std::vector<double>> music;   // methods.music when present
  std::optional<std::vector<double>> motion;  // methods.motion when present
};

// Analysis and parameter files larger than this are not one (a 10-minute analysis is ~1 MB).
inline constexpr std::size_t kMaxAnalysisFileBytes = std::size_t(256) << 20;

// A whole JSON file; FileError naming the file (line and column) when it cannot be read or
// parsed (common/json_file.h).
nlohmann::json read_json_file(const std::string& path);

// Throws FileError (file, JSON position or member, reason) for anything that is not a
// keypose.analysis/1 document.
AnalysisSummary read_analysis_summary(const std::string& path);

}  // namespace kp
