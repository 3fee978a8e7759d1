// The "annotations" object of a session file (docs/export-formats.md describes the fields).
#include <algorithm>
#include <tuple>
#include <unordered_set>

#include "annotation/annotation_document.h"
#include "annotation/json_fields.h"
#include "common/path_json.h"

namespace kp {
namespace jf = json_fields;
using nlohmann::json;

namespace {

json optional_time(const std::optional<double>& t) {
  return t ? json(*t) : json(nullptr);
}

std::optional<double> read_optional_time(const json& j, const std::string& key,
                                         const std::string& path) {
  const json* v = jf::find(j, key);
  if (!v) return std::nullopt;
  return jf::number(*v, jf::join(path, key));
}

std::vector<std::string> read_strings(const json& j, const std::string& key,
                                      const std::string& path) {
  std::vector<std::string> out;
  const json& a = jf::optional_array(j, key, path);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_string()) jf::fail(jf::item(jf::join(path, key), i), "expected a string");
    out.push_back(a[i].get<std::string>());
  }
  return out;
}

// Items read from the array at `path`, inserted in one go (linear in the file, whatever its
// order); a duplicate id is reported at the element that repeats it.
template <typename T>
class ItemBatch {
public:
  ItemBatch(std::string path, const char* what) : path_(std::move(path)), what_(what) {}
  void add(T item, std::size_t index) {
    if (item.id != 0 && !ids_.insert(item.id).second)
      jf::fail(jf::item(path_, index),
               std::string(what_) + " id " + std::to_string(item.id) + " already exists");
    items_.push_back(std::move(item));
  }
  template <typename Insert>
  void insert_into(Insert insert) {
    try {
      insert(std::move(items_));
    } catch (const std::invalid_argument& e) {
      jf::fail(path_, e.what());
    }
  }

private:
  std::string path_;
  const char* what_;
  std::unordered_set<int> ids_;
  std::vector<T> items_;
};

// A time span [start_s, end_s] of an element at `path`.
std::pair<double, double> read_span(const json& e, const std::string& path) {
  const double start = jf::require_number(e, "start_s", path);
  const double end = jf::require_number(e, "end_s", path);
  if (end < start) jf::fail(path + ".end_s", "before start_s");
  return {start, end};
}

void read_structure(const json& j, const std::string& root, AnnotationDocument& d) {
  StructureDecisions& decisions = d.structure_decisions;
  if (const json* s = jf::find(j, "structure_decisions")) {
    const std::string path = root + ".structure_decisions";
    jf::require_object(*s, path);
    const json& classes = jf::optional_array(*s, "classes", path);
    std::unordered_set<int> ids;
    for (std::size_t i = 0; i < classes.size(); ++i) {
      const std::string at = jf::item(path + ".classes", i);
      const json& e = jf::require_object(classes[i], at);
      StructureDecisions::Class c;
      c.id = jf::optional_int(e, "id", at, 0);
      if (c.id <= 0) jf::fail(at + ".id", "expected a positive id");
      if (!ids.insert(c.id).second)
        jf::fail(at + ".id", "class id " + std::to_string(c.id) + " already exists");
      c.name = jf::optional_string(e, "name", at);
      decisions.classes.push_back(std::move(c));
    }
    const json& occurrences = jf::optional_array(*s, "occurrences", path);
    for (std::size_t i = 0; i < occurrences.size(); ++i) {
      const std::string at = jf::item(path + ".occurrences", i);
      const json& e = jf::require_object(occurrences[i], at);
      StructureDecisions::Occurrence o;
      std::tie(o.start_s, o.end_s) = read_span(e, at);
      o.class_id = jf::optional_int(e, "class", at, 0);
      if (!ids.contains(o.class_id)) jf::fail(at + ".class", "no class with this id");
      decisions.occurrences.push_back(o);
    }
    std::stable_sort(decisions.occurrences.begin(), decisions.occurrences.end(),
                     [](const auto& a, const auto& b) { return a.start_s < b.start_s; });
  }
  const json& structure = jf::optional_array(j, "structure", root);
  for (std::size_t i = 0; i < structure.size(); ++i) {
    const std::string at = jf::item(root + ".structure", i);
    const json& e = jf::require_object(structure[i], at);
    StructurePrimitive p;
    std::tie(p.start_s, p.end_s) = read_span(e, at);
    p.label = jf::optional_string(e, "class", at);
    p.name = jf::optional_string(e, "name", at);
    p.mirrored = jf::optional_bool(e, "mirrored", at, false);
    p.decided = jf::optional_bool(e, "decided", at, false);
    d.structure.push_back(std::move(p));
  }
  std::stable_sort(d.structure.begin(), d.structure.end(),
                   [](const auto& a, const auto& b) { return a.start_s < b.start_s; });
}

}  // namespace

json provenance_to_json(const Provenance& p) {
  return {{"parameters", p.parameters},
          {"program_version", p.program_version},
          {"date", p.date},
          {"method", p.method},
          {"beat_source", p.beat_source}};
}

Provenance provenance_from_json(const json& j) {
  const std::string path = "provenance";
  jf::require_object(j, path);
  Provenance p;
  if (const json* params = jf::find(j, "parameters")) {
    if (!params->is_object()) jf::fail(path + ".parameters", "expected an object");
    p.parameters = *params;
  }
  p.program_version = jf::optional_string(j, "program_version", path);
  p.date = jf::optional_string(j, "date", path);
  p.method = jf::optional_string(j, "method", path);
  p.beat_source = jf::optional_string(j, "beat_source", path);
  return p;
}

json annotation_to_json(const AnnotationDocument& d) {
  json key_poses = json::array();
  for (const KeyPose& k : d.key_poses())
    key_poses.push_back({{"id", k.id},
                         {"time_s", k.time_s},
                         {"status", std::string(key_pose_status_key(k.status))},
                         {"note", k.note},
                         {"parts", k.parts},
                         {"detected_time_s", optional_time(k.detected_time_s)}});
  json beats = json::array();
  for (const Beat& b : d.beats())
    beats.push_back({{"id", b.id},
                     {"time_s", b.time_s},
                     {"edited", b.edited},
                     {"detected_time_s", optional_time(b.detected_time_s)}});
  json deleted_key_poses = json::array();
  for (const DeletedKeyPose& t : d.deleted_key_poses())
    deleted_key_poses.push_back({{"id", t.id}, {"time_s", t.time_s}, {"parts", t.parts}});
  json notes = json::array();
  for (const TimelineNote& n : d.notes())
    notes.push_back({{"id", n.id}, {"time_s", n.time_s}, {"text", n.text}});
  json j = {{"beat_period_s", d.beat_period_s},
            {"frame_rate", d.frame_rate},
            {"motion_start_s", d.motion_start_s},
            {"duration_s", d.duration_s},
            {"key_poses", key_poses},
            {"beats", beats},
            {"deleted_detected_beats", d.deleted_detected_beats()},
            {"deleted_key_poses", deleted_key_poses},
            {"notes", notes}};
  json classes = json::array();
  for (const auto& c : d.structure_decisions.classes)
    classes.push_back({{"id", c.id}, {"name", c.name}});
  json decided = json::array();
  for (const auto& o : d.structure_decisions.occurrences)
    decided.push_back({{"start_s", o.start_s}, {"end_s", o.end_s}, {"class", o.class_id}});
  j["structure_decisions"] = {{"classes", classes}, {"occurrences", decided}};
  json structure = json::array();
  for (const StructurePrimitive& p : d.structure)
    structure.push_back({{"start_s", p.start_s},
                         {"end_s", p.end_s},
                         {"class", p.label},
                         {"name", p.name},
                         {"mirrored", p.mirrored},
                         {"decided", p.decided}});
  j["structure"] = structure;
  if (d.reference)
    j["reference"] = {{"source_path", path_to_json(d.reference->source_path)},
                      {"format", d.reference->format},
                      {"times_s", d.reference->times_s},
                      {"labels", d.reference->labels}};
  return j;
}

AnnotationDocument annotation_from_json(const json& j) {
  const std::string root = "annotations";
  jf::require_object(j, root);
  AnnotationDocument d;
  d.beat_period_s = jf::optional_number(j, "beat_period_s", root, 0.0);
  d.frame_rate = jf::optional_number(j, "frame_rate", root, 0.0);
  d.motion_start_s = jf::optional_number(j, "motion_start_s", root, 0.0);
  d.duration_s = jf::optional_number(j, "duration_s", root, 0.0);
  if (d.beat_period_s < 0 || d.frame_rate < 0 || d.duration_s < 0)
    jf::fail(root, "negative beat period, frame rate or duration");

  const json& key_poses = jf::optional_array(j, "key_poses", root);
  ItemBatch<KeyPose> key_pose_batch(root + ".key_poses", "key pose");
  for (std::size_t i = 0; i < key_poses.size(); ++i) {
    const std::string path = jf::item(root + ".key_poses", i);
    const json& e = jf::require_object(key_poses[i], path);
    KeyPose k;
    k.id = jf::optional_int(e, "id", path, 0);
    k.time_s = jf::require_number(e, "time_s", path);
    const std::string status = jf::optional_string(e, "status", path, "detected");
    const auto parsed = key_pose_status_from_key(status);
    if (!parsed) jf::fail(path + ".status", "unknown status '" + status + "'");
    k.status = *parsed;
    k.note = jf::optional_string(e, "note", path);
    k.parts = read_strings(e, "parts", path);
    k.detected_time_s = read_optional_time(e, "detected_time_s", path);
    key_pose_batch.add(std::move(k), i);
  }
  key_pose_batch.insert_into([&](std::vector<KeyPose> all) { d.insert_key_poses(std::move(all)); });
  const json& beats = jf::optional_array(j, "beats", root);
  ItemBatch<Beat> beat_batch(root + ".beats", "beat");
  for (std::size_t i = 0; i < beats.size(); ++i) {
    const std::string path = jf::item(root + ".beats", i);
    Beat b;
    if (beats[i].is_number()) {  // a plain list of times is accepted too
      b.time_s = jf::number(beats[i], path);
      b.detected_time_s = b.time_s;
    } else {
      const json& e = jf::require_object(beats[i], path);
      b.id = jf::optional_int(e, "id", path, 0);
      b.time_s = jf::require_number(e, "time_s", path);
      b.edited = jf::optional_bool(e, "edited", path, false);
      b.detected_time_s = read_optional_time(e, "detected_time_s", path);
    }
    beat_batch.add(std::move(b), i);
  }
  beat_batch.insert_into([&](std::vector<Beat> all) { d.insert_beats(std::move(all)); });
  const json& deleted = jf::optional_array(j, "deleted_detected_beats", root);
  for (std::size_t i = 0; i < deleted.size(); ++i)
    d.deleted_detected_beats().push_back(
        jf::number(deleted[i], jf::item(root + ".deleted_detected_beats", i)));
  const json& tombstones = jf::optional_array(j, "deleted_key_poses", root);
  for (std::size_t i = 0; i < tombstones.size(); ++i) {
    const std::string path = jf::item(root + ".deleted_key_poses", i);
    const json& e = jf::require_object(tombstones[i], path);
    DeletedKeyPose t;
    t.id = jf::optional_int(e, "id", path, 0);
    if (t.id <= 0) jf::fail(path + ".id", "expected a positive id");
    t.time_s = jf::require_number(e, "time_s", path);
    t.parts = read_strings(e, "parts", path);
    if (d.key_pose(t.id)) jf::fail(path + ".id", "also the id of a key pose");
    d.add_deleted_key_pose(std::move(t));
  }
  const json& notes = jf::optional_array(j, "notes", root);
  ItemBatch<TimelineNote> note_batch(root + ".notes", "note");
  for (std::size_t i = 0; i < notes.size(); ++i) {
    const std::string path = jf::item(root + ".notes", i);
    const json& e = jf::require_object(notes[i], path);
    TimelineNote n;
    n.id = jf::optional_int(e, "id", path, 0);
    n.time_s = jf::require_number(e, "time_s", path);
    n.text = jf::optional_string(e, "text", path);
    note_batch.add(std::move(n), i);
  }
  note_batch.insert_into([&](std::vector<TimelineNote> all) { d.insert_notes(std::move(all)); });
  read_structure(j, root, d);
  if (const json* r = jf::find(j, "reference")) {
    const std::string path = root + ".reference";
    jf::require_object(*r, path);
    ReferenceAnnotation ref;
    if (const json* source = jf::find(*r, "source_path"))
      ref.source_path = path_from_json(*source, path + ".source_path");
    ref.format = jf::optional_string(*r, "format", path);
    const json& times = jf::optional_array(*r, "times_s", path);
    for (std::size_t i = 0; i < times.size(); ++i)
      ref.times_s.push_back(jf::number(times[i], jf::item(path + ".times_s", i)));
    ref.labels = read_strings(*r, "labels", path);
    if (!ref.labels.empty() && ref.labels.size() != ref.times_s.size())
      jf::fail(path + ".labels", "not one label per time");
    d.reference = std::move(ref);
  }
  return d;
}

}  // namespace kp
