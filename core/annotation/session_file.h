#pragma once
// The session file (schema "keypose.session/5"; docs/export-formats.md): the inputs (music and
// motion paths stored relative to the session file, the offset between the two clocks), the
// motion import answers, the parameters and the preset they came from, the provenance of the
// detected set, the annotations (the resolved key poses: the detection with the master's
// decisions applied, plus the tombstones of deleted ones) and, optionally, view settings.
// Older schemas are migrated on reading (annotation/session_migration.h). Written atomically;
// reading a newer or malformed file throws one FileError that says which file, where and what
// is wrong.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/parameters.h"
#include "annotation/annotation_document.h"
#include "motion/motion_file.h"

namespace kp {

inline constexpr const char* kSessionSchema = "keypose.session/5";
inline constexpr int kSessionSchemaVersion = 5;

struct Session {
  std::string music_path;  // absolute in memory ("" = none); relative to the file on disk
  std::string motion_path;
  // The clocks (core/analysis/time_mapping.h): audio time = offset + motion time * (1 + drift).
  double offset_s = 0.0;
  double drift_ppm = 0.0;        // the capture's clock against the music's, parts per million
  std::string method = "music";  // "music" or "motion"
  // The rhythm the master gave (motion clock; analysis/pipeline.h, AnalysisInputs): a typed or
  // tapped tempo, a beat marked with it, and a beat marked as the start of a bar.
  std::optional<double> tempo_bpm;
  std::optional<double> first_beat_s;
  std::optional<double> downbeat_s;
  // Whether the tempo and its beat, and the downbeat, were given with the music open: they are
  // the music's then, and move with it when the clocks change (ui/review_session.cpp).
  bool tempo_follows_music = false;
  bool downbeat_follows_music = false;
  Parameters parameters;
  std::string preset;  // the preset the parameters were last chosen from ("" = none)
  // The answers of the motion import (up axis, units, frame rate, skeleton file): unset = as the
  // file says. The body mapping (landmark -> marker labels) is a JSON object whose schema
  // core/motion owns; null = found automatically.
  MotionLoadOptions motion_options;
  nlohmann::json body_mapping;
  AnnotationDocument annotations;  // its provenance is written as the file's "provenance"
  nlohmann::json view;             // view settings (null = none); the UI owns its content
  // Set only in a recovery file: the session it recovers ("" = never saved).
  std::optional<std::string> recovery_of;
};

// The file's text. Paths are written relative to the directory of session_path.
std::string session_to_text(const Session& session, const std::string& session_path);
// Parses text as if read from session_path (relative paths resolve against its directory).
Session session_from_text(const std::string& text, const std::string& session_path);

void write_session(const std::string& path, const Session& session);  // atomically
Session read_session(const std::string& path);

// The "body_mapping" member of j (a session's motion import, an analysis's inputs): its every key
// checked (docs/body-mapping.md), null when absent or null. Throws std::invalid_argument naming
// path.body_mapping.
nlohmann::json body_mapping_member(const nlohmann::json& j, const std::string& path);

// A path relative to base_dir when that is possible, else as given (lexical, both absolute).
std::string path_relative_to(const std::string& path, const std::string& base_dir);
// A relative path resolved against base_dir; absolute paths are returned unchanged.
std::string path_resolved_from(const std::string& path, const std::string& base_dir);

}  // namespace kp
