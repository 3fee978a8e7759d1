#pragma once
// A body mapping: which markers (or joints) of a capture are the landmarks the analysis needs,
// written by a person (the mapping dialog, a JSON file for `keypose analyze --mapping`) or
// suggested from the names and the geometry (body_mapping_suggestion.h). Each landmark is one
// label or several whose centroid is used; labels are given without the subject prefix, and the
// optional subject names which prefix ("Daphnee" for "Daphnee:ASISr") the mapping applies to.
// The JSON form is documented in docs/body-mapping.md.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "motion/body_model.h"
#include "motion/motion_clip.h"

namespace kp {

inline constexpr std::string_view kBodyMappingSchema = "keypose.body_mapping/1";

struct BodyMapping {
  std::string subject;  // label prefix without its ':'; empty = labels without a prefix
  // Per landmark (Landmark order), the labels whose centroid it is; empty = not mapped.
  std::array<std::vector<std::string>, kLandmarkCount> labels;

  bool has(Landmark l) const { return !labels[std::size_t(l)].empty(); }
  bool empty() const;
  // Required landmarks (left/right hand and foot, waist, shoulders, head) not mapped.
  std::vector<Landmark> missing_required() const;
  bool operator==(const BodyMapping&) const = default;
};

// Landmark from its key ("left_hand"); false when the key is not a landmark.
bool landmark_from_key(std::string_view key, Landmark& out);

// The documented JSON form: {"schema": "keypose.body_mapping/1", "subject": "Daphnee",
// "landmarks": {"left_hand": "LFIN", "waist": ["LASI", "RASI", "LPSI", "RPSI"]}}. Reading also
// accepts the bare landmarks object ({"left_hand": "LFIN", ...}), and ignores the keys
// `keypose mapping` writes for the reader ("labels", "subjects", "sources", "missing", "motion",
// "comment"). Throws std::invalid_argument naming the key at fault.
nlohmann::json body_mapping_to_json(const BodyMapping& mapping);
BodyMapping body_mapping_from_json(const nlohmann::json& json);

// From / to a file (written atomically). Throws FileError naming the file and the key at fault.
BodyMapping read_body_mapping(const std::string& path);
void write_body_mapping(const std::string& path, const BodyMapping& mapping);

// A subject (or object) of a capture: the labels sharing a prefix ("boite:", "Daphnee:"), in the
// clip's order. The prefix is empty for labels without one.
struct CaptureSubject {
  std::string prefix;
  std::vector<int> points;
};
std::vector<CaptureSubject> capture_subjects(const MotionClip& clip);

// A label without its subject prefix: "Daphnee:ASISr" -> "ASISr"; "LFHD" -> "LFHD".
std::string label_without_subject(std::string_view label);
// The prefix of a label, empty when it has none: "Daphnee:ASISr" -> "Daphnee".
std::string subject_of_label(std::string_view label);

// The key a mapping is remembered under: the marker set's labels without subject prefixes,
// without empty labels, sorted and unique, one per line. The same marker set on another day (or
// on another subject name) has the same key.
std::string marker_set_key(const MotionClip& clip);

// The body model a mapping gives on a clip: each label matched within the mapping's subject
// (exactly first, then ignoring case and separators as the name tables do). Optional joints the
// mapping does not give are filled from the name tables when they find them in the subject.
// The body may lack required landmarks (a partial body): body_missing_required() lists them.
// Throws std::invalid_argument naming a label the clip does not have.
BodyModel body_from_mapping(const BodyMapping& mapping, const MotionClip& clip);

// What a body model covers of a clip, as a mapping (labels without prefixes; the subject of its
// points).
BodyMapping mapping_of_body(const BodyModel& body, const MotionClip& clip);

std::vector<Landmark> body_missing_required(const BodyModel& body);

// The body an analysis uses: the mapping's when one is given, else the name tables' best match.
// A partial body is fine as long as one of the method's speed curves can be measured
// (rule_inputs.h says which cannot); otherwise BodyModelError lists the required landmarks that
// are missing. std::invalid_argument for a mapping label the clip does not have.
BodyModel body_for_analysis(const MotionClip& clip, const BodyMapping* mapping);

// "left_hand, right_hand" for error messages.
std::string landmark_list(const std::vector<Landmark>& landmarks);

}  // namespace kp
