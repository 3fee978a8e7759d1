#include "annotation/session_migration.h"

#include <string>

#include "annotation/session_file.h"

namespace kp {
namespace {

using nlohmann::json;

// /1 -> /2: the motion import answers (up axis, units, frame rate, skeleton, body mapping) and
// the chosen preset became part of the session, and deleted detected key poses are kept as
// tombstones. A /1 file had none of them: the import was asked again on every open (the
// defaults below mean "as the file says"), and its deletions were already lost when it was
// written, so there is nothing to recover for them.
json version_1_to_2(json j) {
  j["schema"] = "keypose.session/2";
  if (!j.contains("motion_import")) j["motion_import"] = json::object();
  if (!j.contains("preset")) j["preset"] = "";
  if (j.contains("annotations") && j["annotations"].is_object() &&
      !j["annotations"].contains("deleted_key_poses"))
    j["annotations"]["deleted_key_poses"] = json::array();
  return j;
}

// /2 -> /3: the clocks' drift joined the offset (inputs.drift_ppm). A /2 session's clocks ran at
// the same rate, which is what 0 says.
json version_2_to_3(json j) {
  j["schema"] = "keypose.session/3";
  if (j.contains("inputs") && j["inputs"].is_object() && !j["inputs"].contains("drift_ppm"))
    j["inputs"]["drift_ppm"] = 0.0;
  return j;
}

// /3 -> /4: the dance's structure joined the annotations: the master's class decisions
// (annotations.structure_decisions) and the classes as last shown (annotations.structure). A /3
// session had no decisions; its structure is found again when the analysis runs.
json version_3_to_4(json j) {
  j["schema"] = "keypose.session/4";
  if (j.contains("annotations") && j["annotations"].is_object()) {
    json& a = j["annotations"];
    if (!a.contains("structure_decisions"))
      a["structure_decisions"] = {{"classes", json::array()}, {"occurrences", json::array()}};
    if (!a.contains("structure")) a["structure"] = json::array();
  }
  return j;
}

// /4 -> /5: the master can mark a beat as the start of a bar (inputs.downbeat_s), and the marks
// say whether they are the music's (inputs.tempo_follows_music, downbeat_follows_music). A /4
// session had no downbeat (null: the bars the analysis finds); its tempo was the music's when it
// had music, which is how a /4 program treated it. (A /5 file is refused by a program that reads
// /4, rather than its marks being dropped without a word.)
json version_4_to_5(json j) {
  j["schema"] = "keypose.session/5";
  if (!j.contains("inputs") || !j["inputs"].is_object()) return j;
  json& in = j["inputs"];
  if (!in.contains("downbeat_s")) in["downbeat_s"] = nullptr;
  // A path is a string, or an object for one that is not UTF-8 (common/path_json.h).
  const bool music = in.contains("music") && !in["music"].is_null() && in["music"] != "";
  const bool tempo = in.contains("tempo_bpm") && in["tempo_bpm"].is_number();
  if (!in.contains("tempo_follows_music")) in["tempo_follows_music"] = music && tempo;
  if (!in.contains("downbeat_follows_music")) in["downbeat_follows_music"] = false;
  return j;
}

}  // namespace

json migrate_session_json(json j, int from_version) {
  if (from_version < 1 || from_version >= kSessionSchemaVersion)
    throw std::invalid_argument("schema: no migration from version " +
                                std::to_string(from_version));
  // One step per version, in order.
  if (from_version <= 1) j = version_1_to_2(std::move(j));
  if (from_version <= 2) j = version_2_to_3(std::move(j));
  if (from_version <= 3) j = version_3_to_4(std::move(j));
  if (from_version <= 4) j = version_4_to_5(std::move(j));
  return j;
}

}  // namespace kp
