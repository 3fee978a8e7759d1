#include "annotation/session_file.h"

#include <cmath>
#include <filesystem>

#include "analysis/time_mapping.h"
#include "annotation/json_document.h"
#include "annotation/json_fields.h"
#include "annotation/session_migration.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "common/path_json.h"
#include "common/version.h"
#include "motion/body_mapping.h"

namespace kp {
namespace fs = std::filesystem;
namespace jf = json_fields;
using nlohmann::json;

namespace {

std::string directory_of(const std::string& file) {
  return fs::absolute(fs::path(file)).parent_path().string();
}

json optional_number_json(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

// "keypose.session/1" -> 1; -1 when the text is not a session schema at all.
int schema_version(const std::string& schema) {
  const std::string prefix = "keypose.session/";
  if (schema.rfind(prefix, 0) != 0) return -1;
  try {
    std::size_t used = 0;
    const int v = std::stoi(schema.substr(prefix.size()), &used);
    return used == schema.size() - prefix.size() ? v : -1;
  } catch (const std::exception&) {
    return -1;
  }
}

// The file's schema version; throws when it is not a session or is newer than this program.
int check_schema(const json& j, const std::string& file) {
  const json* s = jf::find(j, "schema");
  if (!s || !s->is_string())
    throw FileError(file, "schema", "not a Keypose session (no \"schema\" field)");
  const std::string schema = s->get<std::string>();
  const int version = schema_version(schema);
  if (version < 0)
    throw FileError(file, "schema", "not a Keypose session (schema \"" + schema + "\")");
  if (version > kSessionSchemaVersion)
    throw FileError(file, "schema",
                    "written by a newer Keypose Studio (schema \"" + schema +
                        "\"); this version reads \"" + kSessionSchema + "\"");
  if (version < 1)
    throw FileError(file, "schema",
                    "an older session format (\"" + schema + "\") that this version cannot read");
  return version;
}

// A path member (common/path_json.h: a string, or {"percent_encoded": ...}); "" when absent.
std::string optional_path(const json& j, const std::string& key, const std::string& path) {
  const json* v = jf::find(j, key);
  return v ? path_from_json(*v, jf::join(path, key)) : std::string();
}

json motion_import_to_json(const Session& s, const std::string& base) {
  const MotionLoadOptions& o = s.motion_options;
  json j = {{"up_axis", o.up_axis ? json(*o.up_axis) : json(nullptr)},
            {"units_to_metres", optional_number_json(o.units_to_metres)},
            {"frame_rate", optional_number_json(o.frame_rate)},
            {"skeleton_path", path_to_json(path_relative_to(o.skeleton_path, base))},
            {"body_mapping", s.body_mapping}};
  return j;
}

void read_motion_import(const json& j, const std::string& base, Session& s) {
  const std::string path = "motion_import";
  jf::require_object(j, path);
  MotionLoadOptions& o = s.motion_options;
  if (const json* up = jf::find(j, "up_axis")) {
    if (!up->is_string() || (*up != "x" && *up != "y" && *up != "z"))
      jf::fail(path + ".up_axis", "expected \"x\", \"y\" or \"z\"");
    o.up_axis = up->get<std::string>();
  }
  o.units_to_metres = jf::maybe_number(j, "units_to_metres", path);
  o.frame_rate = jf::maybe_number(j, "frame_rate", path);
  if ((o.units_to_metres && *o.units_to_metres <= 0) || (o.frame_rate && *o.frame_rate <= 0))
    jf::fail(path, "units and frame rate must be positive");
  o.skeleton_path = path_resolved_from(optional_path(j, "skeleton_path", path), base);
  s.body_mapping = body_mapping_member(j, path);
}

}  // namespace

json body_mapping_member(const json& j, const std::string& path) {
  const json* m = jf::find(j, "body_mapping");
  if (!m) return nullptr;
  if (!m->is_object()) jf::fail(path + ".body_mapping", "expected an object");
  try {
    body_mapping_from_json(*m);  // checks every key
  } catch (const std::invalid_argument& e) {
    jf::fail(path + ".body_mapping", e.what());
  }
  return *m;
}

std::string path_relative_to(const std::string& path, const std::string& base_dir) {
  if (path.empty()) return path;
  const fs::path p = fs::absolute(fs::path(path)).lexically_normal();
  const fs::path base = fs::absolute(fs::path(base_dir)).lexically_normal();
  const fs::path relative = p.lexically_relative(base);
  return relative.empty() ? p.string() : relative.generic_string();
}

std::string path_resolved_from(const std::string& path, const std::string& base_dir) {
  if (path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute()) return p.string();
  return (fs::path(base_dir) / p).lexically_normal().string();
}

std::string session_to_text(const Session& s, const std::string& session_path) {
  const std::string base = directory_of(session_path);
  json j;
  j["schema"] = kSessionSchema;
  j["program_version"] = kProgramVersion;
  j["inputs"] = {{"music", path_to_json(path_relative_to(s.music_path, base))},
                 {"motion", path_to_json(path_relative_to(s.motion_path, base))},
                 {"offset_s", s.offset_s},
                 {"drift_ppm", s.drift_ppm},
                 {"method", s.method},
                 {"tempo_bpm", optional_number_json(s.tempo_bpm)},
                 {"first_beat_s", optional_number_json(s.first_beat_s)},
                 {"downbeat_s", optional_number_json(s.downbeat_s)},
                 {"tempo_follows_music", s.tempo_follows_music},
                 {"downbeat_follows_music", s.downbeat_follows_music}};
  j["motion_import"] = motion_import_to_json(s, base);
  j["parameters"] = s.parameters.to_json();
  j["preset"] = s.preset;
  j["provenance"] = provenance_to_json(s.annotations.provenance);
  j["annotations"] = annotation_to_json(s.annotations);
  if (!s.view.is_null()) j["view"] = s.view;
  if (s.recovery_of) j["recovery_of"] = path_to_json(*s.recovery_of);
  // Paths are escaped above and every other string was read as UTF-8: this never fails a save.
  return json_text(j) + "\n";
}

Session session_from_text(const std::string& text, const std::string& session_path) {
  json j = parse_json_document(text, session_path);
  if (!j.is_object()) throw FileError(session_path, "top level", "not a Keypose session");
  const int version = check_schema(j, session_path);
  const std::string base = directory_of(session_path);
  Session s;
  try {
    if (version < kSessionSchemaVersion) j = migrate_session_json(std::move(j), version);
    const json* inputs = jf::find(j, "inputs");
    if (inputs) {
      jf::require_object(*inputs, "inputs");
      s.music_path = path_resolved_from(optional_path(*inputs, "music", "inputs"), base);
      s.motion_path = path_resolved_from(optional_path(*inputs, "motion", "inputs"), base);
      s.offset_s = jf::optional_number(*inputs, "offset_s", "inputs", 0.0);
      if (std::abs(s.offset_s) > kMaxOffsetS)
        jf::fail("inputs.offset_s", "an offset beyond an hour is not a recording's");
      s.drift_ppm = jf::optional_number(*inputs, "drift_ppm", "inputs", 0.0);
      if (std::abs(s.drift_ppm) > kMaxDriftPpm)
        jf::fail("inputs.drift_ppm", "a clock drift beyond 1000 ppm is not a recording's");
      s.method = jf::optional_string(*inputs, "method", "inputs", "music");
      if (s.method != "music" && s.method != "motion")
        jf::fail("inputs.method", "expected \"music\" or \"motion\", not \"" + s.method + "\"");
      s.tempo_bpm = jf::maybe_number(*inputs, "tempo_bpm", "inputs");
      s.first_beat_s = jf::maybe_number(*inputs, "first_beat_s", "inputs");
      s.downbeat_s = jf::maybe_number(*inputs, "downbeat_s", "inputs");
      s.tempo_follows_music = jf::optional_bool(*inputs, "tempo_follows_music", "inputs", false);
      s.downbeat_follows_music =
          jf::optional_bool(*inputs, "downbeat_follows_music", "inputs", false);
    }
    if (const json* p = jf::find(j, "parameters")) {
      try {
        s.parameters = Parameters::from_json(*p);
      } catch (const std::exception& e) {
        jf::fail("parameters", e.what());
      }
    }
    s.preset = jf::optional_string(j, "preset", "");
    if (const json* m = jf::find(j, "motion_import")) read_motion_import(*m, base, s);
    if (const json* a = jf::find(j, "annotations")) s.annotations = annotation_from_json(*a);
    if (const json* p = jf::find(j, "provenance"))
      s.annotations.provenance = provenance_from_json(*p);
    if (const json* v = jf::find(j, "view")) s.view = *v;
    if (const json* r = jf::find(j, "recovery_of"))
      s.recovery_of = path_from_json(*r, "recovery_of");
  } catch (const std::invalid_argument& e) {
    throw jf::file_error(session_path, e);
  }
  return s;
}

void write_session(const std::string& path, const Session& session) {
  write_text_atomically(path, session_to_text(session, path));
}

Session read_session(const std::string& path) {
  return session_from_text(read_json_text(path), path);
}

}  // namespace kp
