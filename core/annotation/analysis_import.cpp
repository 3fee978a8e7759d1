#include "annotation/analysis_import.h"

#include <chrono>
#include <ctime>
#include <filesystem>

#include "annotation/detection_merge.h"
#include "annotation/json_document.h"
#include "annotation/json_fields.h"
#include "common/file_error.h"
#include "common/path_json.h"

namespace kp {
namespace jf = json_fields;
using nlohmann::json;

namespace {

std::string modification_date(const std::string& path) {
  std::error_code ec;
  const auto written = std::filesystem::last_write_time(path, ec);
  if (ec) return utc_now_iso8601();
  const auto system = std::chrono::file_clock::to_sys(written);
  const std::time_t t = std::chrono::system_clock::to_time_t(system);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string optional_path(const json& inputs, const char* key) {
  const json* v = jf::find(inputs, key);
  if (!v) return {};
  return path_from_json(*v, std::string("inputs.") + key);
}

// An input path as the analysis file states it: as given to `keypose analyze`, so a relative one
// is relative to the folder that command ran in. Taken from the current folder when the file is
// there, else from the analysis file's folder when it is there, else from the current folder.
std::string resolved_input(const std::string& path, const std::string& analysis_path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  std::error_code ec;
  const fs::path from_here = fs::absolute(path).lexically_normal();
  if (fs::exists(from_here, ec)) return from_here.string();
  const fs::path beside = (fs::absolute(analysis_path).parent_path() / path).lexically_normal();
  if (fs::exists(beside, ec)) return beside.string();
  return from_here.string();
}

AnalysisResult result_from_json(const json& j, Session& session) {
  AnalysisResult r;
  if (const json* inputs = jf::find(j, "inputs")) {
    jf::require_object(*inputs, "inputs");
    session.music_path = optional_path(*inputs, "audio");
    session.motion_path = optional_path(*inputs, "motion");
    session.motion_options.skeleton_path = optional_path(*inputs, "skeleton");
    session.body_mapping = body_mapping_member(*inputs, "inputs");
    session.offset_s = jf::optional_number(*inputs, "offset_s", "inputs", 0.0);
    session.drift_ppm = jf::optional_number(*inputs, "drift_ppm", "inputs", 0.0);
    session.method = jf::optional_string(*inputs, "method", "inputs", "music");
    session.tempo_bpm = r.tempo_bpm = jf::maybe_number(*inputs, "tempo_bpm", "inputs");
    session.first_beat_s = r.first_beat_s = jf::maybe_number(*inputs, "first_beat_s", "inputs");
    session.downbeat_s = r.downbeat_s = jf::maybe_number(*inputs, "downbeat_s", "inputs");
  }
  r.method = session.method == "motion" ? Method::Motion : Method::Music;
  r.offset_s = session.offset_s;
  r.drift_ppm = session.drift_ppm;
  if (const json* tempo = jf::find(j, "tempo")) {
    jf::require_object(*tempo, "tempo");
    r.beats.period_s = jf::optional_number(*tempo, "period_s", "tempo", 0.0);
    r.beats.bpm = jf::optional_number(*tempo, "bpm", "tempo", 0.0);
  }
  r.beat_source = jf::optional_string(j, "beat_source", "");
  const json& beats = jf::optional_array(j, "beats", "");
  for (std::size_t i = 0; i < beats.size(); ++i)
    r.beats.times_s.push_back(jf::number(beats[i], jf::item("beats", i)));
  const json& keyposes = jf::optional_array(j, "keyposes", "");
  for (std::size_t i = 0; i < keyposes.size(); ++i) {
    const std::string path = jf::item("keyposes", i);
    KeyPoseDetection k;
    if (keyposes[i].is_number()) {
      k.time_s = jf::number(keyposes[i], path);
    } else {
      jf::require_object(keyposes[i], path);
      k.time_s = jf::require_number(keyposes[i], "time_s", path);
      k.frame = jf::optional_int(keyposes[i], "frame", path, 0);
      const json& parts = jf::optional_array(keyposes[i], "parts", path);
      for (std::size_t p = 0; p < parts.size(); ++p) {
        if (!parts[p].is_string()) jf::fail(jf::item(path + ".parts", p), "expected a string");
        k.parts.push_back(parts[p].get<std::string>());
      }
    }
    k.beat_time_s = k.time_s;
    r.keyposes.push_back(std::move(k));
  }
  if (const json* p = jf::find(j, "parameters")) {
    if (!p->is_object()) jf::fail("parameters", "expected an object");
    r.parameters = *p;
  }
  r.program_version = jf::optional_string(j, "program_version", "");
  return r;
}

// The analysis's structure (analysis_json.cpp writes it) as the document's rows: as detected.
std::vector<StructurePrimitive> structure_from_json(const json& j) {
  std::vector<StructurePrimitive> rows;
  const json* s = jf::find(j, "structure");
  if (!s) return rows;
  jf::require_object(*s, "structure");
  const json& primitives = jf::optional_array(*s, "primitives", "structure");
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const std::string path = jf::item("structure.primitives", i);
    const json& e = jf::require_object(primitives[i], path);
    StructurePrimitive p;
    p.start_s = jf::require_number(e, "start_s", path);
    p.end_s = jf::require_number(e, "end_s", path);
    p.label = jf::optional_string(e, "class", path);
    p.mirrored = jf::optional_bool(e, "mirrored", path, false);
    rows.push_back(std::move(p));
  }
  return rows;
}

}  // namespace

Session session_from_analysis_file(const std::string& path) {
  const json j = parse_json_document(read_json_text(path), path);
  if (!j.is_object() || !j.contains("schema") || j["schema"] != "keypose.analysis/1")
    throw FileError(path, "schema", "not a keypose.analysis/1 file");
  Session session;
  try {
    const AnalysisResult r = result_from_json(j, session);
    session.music_path = resolved_input(session.music_path, path);
    session.motion_path = resolved_input(session.motion_path, path);
    std::string& skeleton = session.motion_options.skeleton_path;
    skeleton = resolved_input(skeleton, path);
    session.annotations = document_from_analysis(r, modification_date(path));
    session.annotations.structure = structure_from_json(j);
    if (!r.parameters.is_null()) {
      try {
        session.parameters = Parameters::from_json(r.parameters);
      } catch (const std::exception& e) {
        jf::fail("parameters", e.what());
      }
    }
  } catch (const std::invalid_argument& e) {
    throw jf::file_error(path, e);
  }
  return session;
}

}  // namespace kp
