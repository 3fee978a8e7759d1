#include "annotation/reference_import.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <numeric>

#include "annotation/json_document.h"
#include "annotation/session_file.h"
#include "annotation/xml_reader.h"
#include "common/file_error.h"
#include "eval/key_pose_reference.h"

namespace kp {
namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Sorts times ascending, keeping each label with its time.
void sort_by_time(ReferenceAnnotation& r) {
  std::vector<std::size_t> order(r.times_s.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return r.times_s[a] < r.times_s[b]; });
  ReferenceAnnotation sorted = r;
  for (std::size_t i = 0; i < order.size(); ++i) {
    sorted.times_s[i] = r.times_s[order[i]];
    if (!r.labels.empty()) sorted.labels[i] = r.labels[order[i]];
  }
  r = std::move(sorted);
}

bool is_session_json(const std::string& path) {
  try {
    const nlohmann::json j = parse_json_document(read_json_text(path), path);
    return j.is_object() && j.contains("schema") && j["schema"].is_string() &&
           j["schema"].get<std::string>().rfind("keypose.session/", 0) == 0;
  } catch (const FileError&) {
    return false;  // core/eval's reader reports the problem in its own words
  }
}

struct AnyReference {
  ReferenceAnnotation annotation;
  std::optional<double> beat_period_s;
};

AnyReference session_reference(const std::string& path) {
  const Session s = read_session(path);
  AnyReference any;
  if (s.annotations.beat_period_s > 0) any.beat_period_s = s.annotations.beat_period_s;
  ReferenceAnnotation& r = any.annotation;
  r.source_path = path;
  r.format = "json";
  for (const KeyPose& k : s.annotations.key_poses()) {
    if (!k.active()) continue;
    r.times_s.push_back(k.time_s);
    r.labels.push_back(k.note);
  }
  return any;
}

}  // namespace

ReferenceAnnotation read_elan_reference(const std::string& path, const std::string& tier) {
  const XmlElement root = parse_xml(read_json_text(path), path);
  if (root.name != "ANNOTATION_DOCUMENT")
    throw FileError(path, "line " + std::to_string(root.line),
                    "not an ELAN file (root <" + root.name + ">)");
  const auto orders = root.children_named("TIME_ORDER");
  if (orders.empty()) throw FileError(path, "", "no TIME_ORDER in this ELAN file");
  std::map<std::string, std::optional<double>> slots;  // id -> seconds (none when unaligned)
  for (const XmlElement* slot : orders.front()->children_named("TIME_SLOT")) {
    const std::string* id = slot->attribute("TIME_SLOT_ID");
    if (!id) throw FileError(path, "line " + std::to_string(slot->line), "TIME_SLOT without an id");
    const std::string* value = slot->attribute("TIME_VALUE");
    std::optional<double> seconds;
    if (value) {
      long long ms = 0;
      const auto r = std::from_chars(value->data(), value->data() + value->size(), ms);
      if (r.ec != std::errc() || r.ptr != value->data() + value->size() || ms < 0)
        throw FileError(path, "line " + std::to_string(slot->line),
                        "TIME_VALUE \"" + *value + "\" is not a whole number of milliseconds");
      seconds = double(ms) / 1000.0;
    }
    slots[*id] = seconds;
  }
  ReferenceAnnotation ref;
  ref.source_path = path;
  ref.format = "eaf";
  // No tier named: the key pose tier of a file this program wrote, else every tier.
  std::string wanted = tier;
  if (wanted.empty())
    for (const XmlElement* t : root.children_named("TIER"))
      if (const std::string* id = t->attribute("TIER_ID"); id && *id == "keyposes") wanted = *id;
  bool tier_found = wanted.empty();
  for (const XmlElement* t : root.children_named("TIER")) {
    const std::string* id = t->attribute("TIER_ID");
    if (!wanted.empty() && (!id || *id != wanted)) continue;
    tier_found = true;
    for (const XmlElement* annotation : t->children_named("ANNOTATION")) {
      for (const XmlElement* a : annotation->children_named("ALIGNABLE_ANNOTATION")) {
        const std::string* ref1 = a->attribute("TIME_SLOT_REF1");
        const auto slot = ref1 ? slots.find(*ref1) : slots.end();
        if (slot == slots.end())
          throw FileError(path, "line " + std::to_string(a->line),
                          "annotation refers to an unknown time slot");
        if (!slot->second) continue;
        const auto values = a->children_named("ANNOTATION_VALUE");
        std::string value = values.empty() ? std::string() : values.front()->text;
        if (is_rejected_label(value)) continue;  // a reviewed export's rejected key pose
        ref.times_s.push_back(*slot->second);
        ref.labels.push_back(std::move(value));
      }
    }
  }
  if (!tier_found) throw FileError(path, "", "no tier named \"" + tier + "\"");
  sort_by_time(ref);
  return ref;
}

namespace {

// The one reader behind import_reference and read_reference_key_poses.
AnyReference read_any_reference(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".eaf") return {read_elan_reference(path), std::nullopt};
  if (ext == ".json" && is_session_json(path)) return session_reference(path);
  if (ext != ".json" && ext != ".csv" && ext != ".tsv" && ext != ".txt" && ext != ".labels")
    throw FileError(path, "",
                    "unknown reference format (expected .eaf, .json, .csv, .tsv, .txt or .labels)");
  const KeyPoseReference read = read_key_pose_reference(path);
  AnyReference any;
  any.beat_period_s = read.beat_period_s;
  ReferenceAnnotation& r = any.annotation;
  r.source_path = path;
  r.format = read.format;
  r.times_s = read.times_s;
  r.labels.assign(r.times_s.size(), std::string());
  sort_by_time(r);
  return any;
}

}  // namespace

ReferenceAnnotation import_reference(const std::string& path) {
  return read_any_reference(path).annotation;
}

KeyPoseReference read_reference_key_poses(const std::string& path) {
  AnyReference any = read_any_reference(path);
  return {any.annotation.format, std::move(any.annotation.times_s), any.beat_period_s};
}

KeyPoseScore score_against_reference(const AnnotationDocument& d, double tolerance_s) {
  if (!d.reference) return {};
  const double tolerance = tolerance_s > 0       ? tolerance_s
                           : d.beat_period_s > 0 ? default_keypose_tolerance(d.beat_period_s)
                                                 : 0.1;
  return score_keyposes(d.active_key_pose_times(), d.reference->times_s, tolerance);
}

}  // namespace kp
