#include "analysis/analysis_json.h"

#include <cmath>

#include "common/file_error.h"
#include "common/json_file.h"
#include "common/path_json.h"

namespace kp {
namespace {

nlohmann::json nullable_path(const std::string& path) {
  return path.empty() ? nlohmann::json(nullptr) : path_to_json(path);
}

nlohmann::json nullable_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json times_of(const std::vector<KeyPoseDetection>& k) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : k) a.push_back(x.time_s);
  return a;
}

std::vector<double> read_times(const std::string& path, const nlohmann::json& a,
                               const std::string& where) {
  if (!a.is_array()) throw FileError(path, where, "must be an array");
  std::vector<double> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const nlohmann::json* t = &a[i];
    if (t->is_object() && t->contains("time_s")) t = &(*t)["time_s"];
    if (!t->is_number() || !std::isfinite(t->get<double>()))
      throw FileError(path, where + "[" + std::to_string(i) + "]", "no time in seconds");
    out.push_back(t->get<double>());
  }
  return out;
}

}  // namespace

nlohmann::json analysis_to_json(const AnalysisResult& r, const AnalysisSources& sources) {
  nlohmann::json j;
  j["schema"] = kAnalysisSchema;
  j["inputs"] = {{"audio", nullable_path(sources.audio_path)},
                 {"motion", nullable_path(sources.motion_path)},
                 {"skeleton", nullable_path(sources.skeleton_path)},
                 {"body_mapping", sources.body_mapping},
                 {"offset_s", r.offset_s},
                 {"drift_ppm", r.drift_ppm},
                 {"method", r.method == Method::Music ? "music" : "motion"},
                 {"tempo_bpm", nullable_number(r.tempo_bpm)},
                 {"first_beat_s", nullable_number(r.first_beat_s)},
                 {"downbeat_s", nullable_number(r.downbeat_s)}};
  if (r.offset_estimate) {
    // What the stops and the music suggest (`keypose analyze --offset auto`); the inputs' offset
    // and drift are the ones the analysis used.
    const OffsetEstimate& e = *r.offset_estimate;
    auto candidate = [&](const OffsetCandidate& c) {
      return nlohmann::json{{"offset_s", c.mapping.offset_s},
                            {"drift_ppm", c.mapping.drift_ppm},
                            {"score", c.score},
                            {"stops_on_beats", c.stops_on_beats}};
    };
    j["offset_estimate"] = {{"found", e.found},
                            {"offset_s", e.best.mapping.offset_s},
                            {"drift_ppm", e.best.mapping.drift_ppm},
                            {"confidence", e.confidence},
                            {"stops", e.stops},
                            {"best", candidate(e.best)},
                            {"second", candidate(e.second)}};
  }
  if (r.beats.period_s > 0)
    j["tempo"] = {{"period_s", r.beats.period_s},
                  {"bpm", 60.0 / r.beats.period_s},
                  {"doubled_from_motion", r.tempo_doubled}};
  else
    j["tempo"] = nullptr;
  j["beat_source"] =
      r.beat_source.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.beat_source);
  j["beats"] = r.beats.times_s;
  // Bars (BeatTrack::meter): the music's, or where the master marked one; null when not known.
  j["meter"] = r.beats.meter > 0 ? nlohmann::json(r.beats.meter) : nlohmann::json(nullptr);
  j["downbeats"] = r.beats.downbeats_s;
  // The tempi the motion supports (a rhythm read from the motion): what the UI can offer.
  nlohmann::json candidates_json = nlohmann::json::array();
  for (const TempoCandidate& c : r.beats.tempo_candidates)
    candidates_json.push_back({{"bpm", c.bpm}, {"support", c.support}, {"from", c.from}});
  j["tempo_candidates"] = std::move(candidates_json);
  nlohmann::json candidates = nlohmann::json::object();
  for (int g = 0; g < kCandidateGroupCount; ++g) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : r.candidates[g]) list.push_back(c.time_s);
    candidates[kCandidateGroupKeys[g]] = std::move(list);
  }
  j["candidates"] = std::move(candidates);
  nlohmann::json keyposes = nlohmann::json::array();
  for (const auto& k : r.keyposes)
    keyposes.push_back(
        {{"time_s", k.time_s}, {"frame", k.frame}, {"parts", k.parts}, {"rule", k.rule}});
  j["keyposes"] = std::move(keyposes);
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : r.segments) segments.push_back({{"start_s", s.start_s}, {"end_s", s.end_s}});
  j["segments"] = std::move(segments);
  j["methods"] = {{"music", times_of(r.keyposes_by_method[0])},
                  {"motion", times_of(r.keyposes_by_method[1])}};
  nlohmann::json thresholds = nlohmann::json::object();
  for (Part p : kAllParts)
    thresholds[std::string(part_key(p))] = {{"stop_speed", r.thresholds[int(p)].stop_speed},
                                            {"peak_speed", r.thresholds[int(p)].peak_speed}};
  j["thresholds"] = std::move(thresholds);
  // Only for a partial body: the parts without a speed curve and the landmarks they need.
  nlohmann::json missing = nlohmann::json::object();
  for (Part p : kAllParts) {
    if (r.missing_rule_inputs[int(p)].empty()) continue;
    nlohmann::json needs = nlohmann::json::array();
    for (Landmark l : r.missing_rule_inputs[int(p)]) needs.push_back(std::string(landmark_key(l)));
    missing[std::string(part_key(p))] = std::move(needs);
  }
  if (!missing.empty()) j["missing_rule_inputs"] = std::move(missing);
  j["parameters"] = r.parameters.is_null() ? nlohmann::json::object() : r.parameters;
  j["program_version"] = r.program_version;
  j["structure"] = structure_to_json(r.structure);
  return j;
}

nlohmann::json structure_to_json(const DanceStructure& s) {
  nlohmann::json primitives = nlohmann::json::array();
  for (const PrimitiveOccurrence& o : s.occurrences)
    primitives.push_back({{"start_s", o.start_s},
                          {"end_s", o.end_s},
                          {"class", s.classes[std::size_t(o.class_index)].label},
                          {"mirrored", o.mirrored},
                          {"distance_m", std::isfinite(o.distance_m) ? nlohmann::json(o.distance_m)
                                                                     : nlohmann::json(nullptr)}});
  nlohmann::json classes = nlohmann::json::array();
  for (const PrimitiveClass& c : s.classes)
    classes.push_back({{"label", c.label},
                       {"occurrences", c.occurrences},
                       {"typical", c.typical},
                       {"spread_m", c.spread_m}});
  return {{"text", s.text}, {"primitives", primitives}, {"classes", classes}};
}

nlohmann::json read_json_file(const std::string& path) {
  return read_json_text_file(path, kMaxAnalysisFileBytes, "an analysis or parameter file");
}

AnalysisSummary read_analysis_summary(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  if (!j.is_object() || !j.contains("schema") || j["schema"] != kAnalysisSchema)
    throw FileError(path, "schema", std::string("not a ") + kAnalysisSchema + " file");
  AnalysisSummary s;
  s.method = "music";
  if (j.contains("inputs") && j["inputs"].is_object() && j["inputs"].contains("method") &&
      j["inputs"]["method"].is_string())
    s.method = j["inputs"]["method"].get<std::string>();
  if (s.method != "music" && s.method != "motion")
    throw FileError(path, "inputs.method", "must be \"music\" or \"motion\"");
  if (j.contains("tempo") && j["tempo"].is_object() && j["tempo"].contains("period_s") &&
      j["tempo"]["period_s"].is_number() && j["tempo"]["period_s"].get<double>() > 0)
    s.beat_period_s = j["tempo"]["period_s"].get<double>();
  if (!j.contains("keyposes")) throw FileError(path, "keyposes", "missing");
  s.keyposes = read_times(path, j["keyposes"], "keyposes");
  if (j.contains("methods") && j["methods"].is_object()) {
    const auto& m = j["methods"];
    if (m.contains("music")) s.music = read_times(path, m["music"], "methods.music");
    if (m.contains("motion")) s.motion = read_times(path, m["motion"], "methods.motion");
  }
  return s;
}

}  // namespace kp
