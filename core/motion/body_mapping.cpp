// Body mappings: JSON form, subjects, the marker-set key, and resolving labels to point indices.
#include "motion/body_mapping.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/file_error.h"
#include "motion/body_name_tables.h"
#include "motion/rule_inputs.h"

namespace kp {

namespace {

using json = nlohmann::json;

std::vector<std::string> labels_from(const json& value, const std::string& key) {
  std::vector<std::string> labels;
  if (value.is_string()) {
    labels.push_back(value.get<std::string>());
  } else if (value.is_array()) {
    for (const json& v : value) {
      if (!v.is_string()) throw std::invalid_argument(key + ": marker labels must be strings");
      labels.push_back(v.get<std::string>());
    }
  } else if (!value.is_null()) {
    throw std::invalid_argument(key + ": expected a marker label or a list of marker labels");
  }
  for (const std::string& l : labels)
    if (l.empty()) throw std::invalid_argument(key + ": a marker label is empty");
  return labels;
}

// Keys `keypose mapping` writes beside the mapping for the person editing it; read and ignored.
bool is_informational_key(const std::string& key) {
  return key == "comment" || key == "labels" || key == "subjects" || key == "sources" ||
         key == "missing" || key == "motion";
}

}  // namespace

bool BodyMapping::empty() const {
  return std::all_of(labels.begin(), labels.end(), [](const auto& l) { return l.empty(); });
}

std::vector<Landmark> BodyMapping::missing_required() const {
  std::vector<Landmark> missing;
  for (int l = 0; l < kRequiredLandmarkCount; ++l)
    if (labels[std::size_t(l)].empty()) missing.push_back(Landmark(l));
  return missing;
}

bool landmark_from_key(std::string_view key, Landmark& out) {
  for (int l = 0; l < kLandmarkCount; ++l)
    if (landmark_key(Landmark(l)) == key) {
      out = Landmark(l);
      return true;
    }
  return false;
}

json body_mapping_to_json(const BodyMapping& mapping) {
  json landmarks = json::object();
  for (int l = 0; l < kLandmarkCount; ++l) {
    const std::vector<std::string>& labels = mapping.labels[std::size_t(l)];
    if (labels.empty()) continue;
    landmarks[std::string(landmark_key(Landmark(l)))] =
        labels.size() == 1 ? json(labels.front()) : json(labels);
  }
  json j = {{"schema", std::string(kBodyMappingSchema)}};
  if (!mapping.subject.empty()) j["subject"] = mapping.subject;
  j["landmarks"] = landmarks;
  return j;
}

BodyMapping body_mapping_from_json(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("a body mapping must be a JSON object");
  BodyMapping mapping;
  const json* landmarks = &j;
  if (j.contains("landmarks") || j.contains("schema")) {
    if (const auto s = j.find("schema"); s != j.end()) {
      if (!s->is_string() || s->get<std::string>() != kBodyMappingSchema)
        throw std::invalid_argument("schema: expected \"" + std::string(kBodyMappingSchema) + "\"");
    }
    if (const auto s = j.find("subject"); s != j.end() && !s->is_null()) {
      if (!s->is_string()) throw std::invalid_argument("subject: expected a string");
      mapping.subject = s->get<std::string>();
    }
    const auto l = j.find("landmarks");
    if (l == j.end() || !l->is_object())
      throw std::invalid_argument("landmarks: expected an object of landmark -> marker labels");
    landmarks = &*l;
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!is_informational_key(it.key()) && it.key() != "schema" && it.key() != "subject" &&
          it.key() != "landmarks")
        throw std::invalid_argument(it.key() + ": not a body mapping field");
  }
  for (auto it = landmarks->begin(); it != landmarks->end(); ++it) {
    Landmark l;
    if (!landmark_from_key(it.key(), l))
      throw std::invalid_argument(it.key() + ": not a body landmark (e.g. \"left_hand\")");
    mapping.labels[std::size_t(l)] = labels_from(*it, it.key());
  }
  return mapping;
}

BodyMapping read_body_mapping(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "", "cannot open the mapping file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw FileError(path, "", std::string("not valid JSON: ") + e.what());
  }
  try {
    return body_mapping_from_json(j);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, "", e.what());
  }
}

void write_body_mapping(const std::string& path, const BodyMapping& mapping) {
  write_text_atomically(path, body_mapping_to_json(mapping).dump(2) + "\n");
}

std::string label_without_subject(std::string_view label) {
  const std::size_t colon = label.find_last_of(':');
  return std::string(colon == std::string_view::npos ? label : label.substr(colon + 1));
}

std::string subject_of_label(std::string_view label) {
  const std::size_t colon = label.find_last_of(':');
  return colon == std::string_view::npos ? std::string() : std::string(label.substr(0, colon));
}

std::vector<CaptureSubject> capture_subjects(const MotionClip& clip) {
  std::vector<CaptureSubject> subjects;
  for (int i = 0; i < clip.point_count(); ++i) {
    const std::string prefix = subject_of_label(clip.point_names[std::size_t(i)]);
    auto it = std::find_if(subjects.begin(), subjects.end(),
                           [&](const CaptureSubject& s) { return s.prefix == prefix; });
    if (it == subjects.end()) it = subjects.insert(subjects.end(), CaptureSubject{prefix, {}});
    it->points.push_back(i);
  }
  return subjects;
}

std::string marker_set_key(const MotionClip& clip) {
  std::set<std::string> labels;
  for (const std::string& name : clip.point_names) {
    std::string label = label_without_subject(name);
    while (!label.empty() && label.back() == ' ') label.pop_back();
    if (!label.empty()) labels.insert(label);
  }
  std::string key;
  for (const std::string& l : labels) key += l + "\n";
  return key;
}

std::vector<Landmark> body_missing_required(const BodyModel& body) {
  std::vector<Landmark> missing;
  for (int l = 0; l < kRequiredLandmarkCount; ++l)
    if (!body.has(Landmark(l))) missing.push_back(Landmark(l));
  return missing;
}

std::string landmark_list(const std::vector<Landmark>& landmarks) {
  std::string text;
  for (Landmark l : landmarks) text += (text.empty() ? "" : ", ") + std::string(landmark_key(l));
  return text;
}

BodyModel body_from_mapping(const BodyMapping& mapping, const MotionClip& clip) {
  // The subject's labels, exactly and normalised (case, separators).
  std::map<std::string, int> exact, normalised;
  for (int i = 0; i < clip.point_count(); ++i) {
    const std::string& name = clip.point_names[std::size_t(i)];
    if (subject_of_label(name) != mapping.subject) continue;
    exact.emplace(label_without_subject(name), i);
    normalised.emplace(normalised_point_name(name), i);
  }
  if (exact.empty())
    throw std::invalid_argument(mapping.subject.empty()
                                    ? std::string("the file has no labels without a subject prefix")
                                    : "the file has no subject \"" + mapping.subject + "\"");
  BodyModel body = BodyModel::best_match(clip, &mapping.subject);
  for (int l = 0; l < kLandmarkCount; ++l) {
    const std::vector<std::string>& labels = mapping.labels[std::size_t(l)];
    if (labels.empty()) continue;  // left to the name tables
    std::vector<int> ids;
    for (const std::string& label : labels) {
      const std::string bare = label_without_subject(label);
      int id = -1;
      if (const auto e = exact.find(bare); e != exact.end())
        id = e->second;
      else if (const auto n = normalised.find(normalised_point_name(bare)); n != normalised.end())
        id = n->second;
      if (id < 0)
        throw std::invalid_argument(
            std::string(landmark_key(Landmark(l))) + ": the file has no marker \"" + label + "\"" +
            (mapping.subject.empty() ? std::string() : " in subject " + mapping.subject));
      ids.push_back(id);
    }
    body.points[std::size_t(l)] = ids;
  }
  body.convention = "mapping";
  if (!mapping.subject.empty()) body.convention += " (subject " + mapping.subject + ")";
  body.rebuild_figure(clip);
  return body;
}

BodyMapping mapping_of_body(const BodyModel& body, const MotionClip& clip) {
  BodyMapping mapping;
  for (int l = 0; l < kLandmarkCount; ++l)
    for (int id : body.points[std::size_t(l)]) {
      if (id < 0 || id >= clip.point_count()) continue;
      const std::string& name = clip.point_names[std::size_t(id)];
      mapping.subject = subject_of_label(name);
      mapping.labels[std::size_t(l)].push_back(label_without_subject(name));
    }
  return mapping;
}

}  // namespace kp

namespace kp {

BodyModel body_for_analysis(const MotionClip& clip, const BodyMapping* mapping) {
  BodyModel body = mapping ? body_from_mapping(*mapping, clip) : BodyModel::best_match(clip);
  const auto missing = missing_rule_inputs(body);
  const bool any_curve =
      std::any_of(missing.begin(), missing.end(), [](const auto& m) { return m.empty(); });
  if (!any_curve) {
    const std::vector<Landmark> lacking = body_missing_required(body);
    throw BodyModelError("cannot find " + landmark_list(lacking) + " among the " +
                             std::to_string(clip.point_count()) +
                             " marker labels, so no speed curve of the method can be measured",
                         lacking);
  }
  return body;
}

}  // namespace kp
