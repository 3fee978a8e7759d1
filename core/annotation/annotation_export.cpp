// CSV (and its sidecar), JSON and Audacity label exports (docs/export-formats.md).
#include "annotation/annotation_export.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/path_json.h"
#include "common/version.h"

namespace kp {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string joined(const std::vector<std::string>& parts, char separator) {
  std::string out;
  for (const std::string& p : parts) {
    if (!out.empty()) out += separator;
    out += p;
  }
  return out;
}

// A label must stay on one line and inside its tab-separated cell.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return text;
}

constexpr const char* kCsvHeader =
    "id,time_s,frame,status,detected_time_s,parts,note,primitive_class,primitive_class_name";

// The primitive of the structure that starts at a key pose (null when none does: the last key
// pose, a rejected one, or a structure not found yet).
const StructurePrimitive* primitive_starting_at(const AnnotationDocument& d, const KeyPose& k) {
  if (!k.active()) return nullptr;
  const auto it =
      std::lower_bound(d.structure.begin(), d.structure.end(), k.time_s - 1e-6,
                       [](const StructurePrimitive& p, double t) { return p.start_s < t; });
  return it != d.structure.end() && it->start_s <= k.time_s + 1e-6 ? &*it : nullptr;
}

std::string primitive_label(const StructurePrimitive& p) {
  return p.mirrored ? p.label + "'" : p.label;
}

// Times to the microsecond, so that 0.512 + 6 * 0.704 prints as 4.736, not 4.736000000000001.
double microseconds(double t) {
  return std::round(t * 1e6) / 1e6;
}

// A JSON array of `n` elements, element(i) made one at a time, in the text json_text() gives it as
// the value of a top-level member (elements at 4 spaces of indent).
template <typename Element>
std::string pretty_array(std::size_t n, Element element) {
  if (n == 0) return "[]";
  std::string out = "[\n";
  out.reserve(n * 160);
  for (std::size_t i = 0; i < n; ++i) {
    out += "    ";
    for (const char c : json_text(element(i))) {
      out += c;
      if (c == '\n') out += "    ";
    }
    out += i + 1 < n ? ",\n" : "\n";
  }
  return out + "  ]";
}

}  // namespace

std::string format_decimal(double value, int decimals) {
  if (!std::isfinite(value)) return "nan";
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  std::string out(buffer, r.ptr);
  if (out.find_first_not_of("-0.") == std::string::npos && out[0] == '-') out.erase(0, 1);  // -0
  return out;
}

std::vector<KeyPose> exported_key_poses(const AnnotationDocument& d, const ExportOptions& options) {
  std::vector<KeyPose> out;
  for (const KeyPose& k : d.key_poses())
    if (options.include_rejected || k.active()) out.push_back(k);
  return out;
}

std::string key_poses_csv(const AnnotationDocument& d, const ExportOptions& options) {
  std::string out = std::string(kCsvHeader) + "\n";
  for (const KeyPose& k : exported_key_poses(d, options)) {
    const int frame = d.frame_of(k.time_s);
    out += std::to_string(k.id) + "," + format_decimal(k.time_s, 6) + "," +
           (frame >= 0 ? std::to_string(frame) : std::string()) + "," +
           std::string(key_pose_status_key(k.status)) + "," +
           (k.detected_time_s ? format_decimal(*k.detected_time_s, 6) : std::string()) + "," +
           csv_field(joined(k.parts, ';')) + "," + csv_field(k.note);
    const StructurePrimitive* p = primitive_starting_at(d, k);
    out += "," + (p ? primitive_label(*p) : std::string()) + "," +
           (p ? csv_field(p->name) : std::string()) + "\n";
  }
  return out;
}

std::string key_poses_json(const AnnotationDocument& d, const ExportSource& source,
                           const ExportOptions& options) {
  using ordered = nlohmann::ordered_json;
  const std::vector<KeyPose> exported = exported_key_poses(d, options);
  const std::vector<Primitive> primitives = motion_primitives(d);
  // The three long lists are written one element at a time (a tree of 200k objects costs more to
  // build and free than to write) and put in their place in the document's text.
  const std::string keyposes = pretty_array(exported.size(), [&](std::size_t i) {
    const KeyPose& k = exported[i];
    const int frame = d.frame_of(k.time_s);
    return ordered{{"id", k.id},
                   {"time_s", microseconds(k.time_s)},
                   {"frame", frame >= 0 ? ordered(frame) : ordered(nullptr)},
                   {"status", std::string(key_pose_status_key(k.status))},
                   {"detected_time_s", k.detected_time_s ? ordered(microseconds(*k.detected_time_s))
                                                         : ordered(nullptr)},
                   {"parts", k.parts},
                   {"note", k.note}};
  });
  const std::string beats = pretty_array(d.beats().size(), [&](std::size_t i) {
    const Beat& b = d.beats()[i];
    return ordered{{"time_s", microseconds(b.time_s)}, {"edited", b.edited}};
  });
  const std::string segments = pretty_array(primitives.size(), [&](std::size_t i) {
    return ordered{{"start_s", microseconds(primitives[i].start_s)},
                   {"end_s", microseconds(primitives[i].end_s)}};
  });
  // The classes in order of first occurrence, and each primitive's.
  ordered classes = ordered::array(), structure = ordered::array();
  std::vector<std::string> seen;
  for (const StructurePrimitive& p : d.structure) {
    structure.push_back({{"start_s", microseconds(p.start_s)},
                         {"end_s", microseconds(p.end_s)},
                         {"class", p.label},
                         {"mirrored", p.mirrored}});
    if (std::find(seen.begin(), seen.end(), p.label) != seen.end()) continue;
    seen.push_back(p.label);
    const auto count =
        std::count_if(d.structure.begin(), d.structure.end(),
                      [&](const StructurePrimitive& q) { return q.label == p.label; });
    classes.push_back(
        {{"label", p.label}, {"name", p.name}, {"occurrences", count}, {"decided", p.decided}});
  }
  ordered notes = ordered::array();
  for (const TimelineNote& n : d.notes())
    notes.push_back({{"time_s", microseconds(n.time_s)}, {"text", n.text}});
  ordered j;
  j["schema"] = "keypose.keyposes/1";
  j["program_version"] = kProgramVersion;
  j["inputs"] = {{"audio", path_to_json<ordered>(source.music_path)},
                 {"motion", path_to_json<ordered>(source.motion_path)},
                 {"offset_s", source.offset_s},
                 {"method", d.provenance.method}};
  if (source.drift_ppm != 0.0) j["inputs"]["drift_ppm"] = source.drift_ppm;
  j["provenance"] = {{"program_version", d.provenance.program_version},
                     {"date", d.provenance.date},
                     {"method", d.provenance.method},
                     {"beat_source", d.provenance.beat_source}};
  j["tempo"] = {{"period_s", d.beat_period_s},
                {"bpm", d.beat_period_s > 0 ? 60.0 / d.beat_period_s : 0.0}};
  j["frame_rate"] = d.frame_rate;
  j["reviewed"] = d.reviewed_count();
  j["beats"] = nullptr;  // beats, keyposes, segments: put in place below
  j["keyposes"] = nullptr;
  j["segments"] = nullptr;
  j["structure"] = {
      {"text", structure_text(d.structure)}, {"classes", classes}, {"primitives", structure}};
  j["notes"] = notes;
  j["parameters"] = ordered::parse(d.provenance.parameters.dump());
  const std::string text = json_text(j);
  std::string out;
  out.reserve(text.size() + beats.size() + keyposes.size() + segments.size() + 1);
  std::size_t from = 0;
  for (const auto& [key, value] : {std::pair{"beats", &beats}, std::pair{"keyposes", &keyposes},
                                   std::pair{"segments", &segments}}) {
    // A top-level member is the only one at two spaces of indent at the start of a line (a
    // string's line breaks are written as \n), so its null is found without a parser.
    const std::string member = std::string("\n  \"") + key + "\": null";
    const std::size_t at = text.find(member, from);
    if (at == std::string::npos) continue;
    const std::size_t null_at = at + member.size() - 4;
    out.append(text, from, null_at - from);
    out += *value;
    from = null_at + 4;
  }
  out.append(text, from, std::string::npos);
  return out + "\n";
}

std::string csv_sidecar_path(const std::string& csv_path) {
  return csv_path + ".json";
}

std::string key_poses_csv_sidecar(const AnnotationDocument& d, const ExportSource& source,
                                  const std::string& csv_file_name, const ExportOptions& options) {
  using ordered = nlohmann::ordered_json;
  ordered columns = ordered::array();
  const auto column = [&](const char* name, const char* type, const char* unit,
                          const char* meaning) {
    ordered c = {{"name", name}, {"type", type}};
    if (unit) c["unit"] = unit;
    c["meaning"] = meaning;
    columns.push_back(c);
  };
  column("id", "integer", nullptr, "the key pose's stable id");
  column("time_s", "number", "s", "time on the motion clock");
  column("frame", "integer", "frame",
         "nearest motion frame, round((time_s - motion_start_s) * frame_rate_hz); empty when the "
         "frame rate is unknown");
  column("status", "string", nullptr, "detected, accepted, moved, rejected or added");
  column("detected_time_s", "number", "s", "where the analysis put it; empty for added ones");
  column("parts", "string", nullptr, "candidate groups that supported the detection, ;-separated");
  column("note", "string", nullptr, "the master's note");
  column("primitive_class", "string", nullptr,
         "movement class of the primitive that starts at this key pose (A, B, ...; A' mirrored); "
         "empty for the last key pose and rejected ones");
  column("primitive_class_name", "string", nullptr, "the master's name of that class, if any");
  ordered j;
  j["schema"] = "keypose.csv-sidecar/1";
  j["csv"] = csv_file_name;
  j["program_version"] = kProgramVersion;
  j["inputs"] = {{"audio", path_to_json<ordered>(source.music_path)},
                 {"motion", path_to_json<ordered>(source.motion_path)},
                 {"offset_s", source.offset_s}};
  if (source.drift_ppm != 0.0) j["inputs"]["drift_ppm"] = source.drift_ppm;
  j["provenance"] = {{"program_version", d.provenance.program_version},
                     {"date", d.provenance.date},
                     {"method", d.provenance.method},
                     {"beat_source", d.provenance.beat_source}};
  j["beat_period_s"] = d.beat_period_s;
  j["frame_rate_hz"] = d.frame_rate;
  j["motion_start_s"] = d.motion_start_s;
  j["rejected_included"] = options.include_rejected;
  j["columns"] = columns;
  j["parameters"] = ordered::parse(d.provenance.parameters.dump());
  return j.dump(2) + "\n";
}

std::string audacity_labels(const AnnotationDocument& d, const ExportOptions& options) {
  std::string out;
  for (const KeyPose& k : exported_key_poses(d, options)) {
    const std::string t = format_decimal(k.time_s, 6);
    std::string label = std::string(key_pose_status_key(k.status));
    if (!k.note.empty()) label += ": " + one_line(k.note);
    out += t + "\t" + t + "\t" + label + "\n";  // a point label: start == end
  }
  return out;
}

void write_key_poses_csv(const std::string& path, const AnnotationDocument& d,
                         const ExportSource& source, const ExportOptions& options) {
  const std::string name = std::filesystem::path(path).filename().string();
  write_text_atomically(csv_sidecar_path(path), key_poses_csv_sidecar(d, source, name, options));
  write_text_atomically(path, key_poses_csv(d, options));
}
void write_key_poses_json(const std::string& path, const AnnotationDocument& d,
                          const ExportSource& source, const ExportOptions& options) {
  write_text_atomically(path, key_poses_json(d, source, options));
}
void write_audacity_labels(const std::string& path, const AnnotationDocument& d,
                           const ExportOptions& options) {
  write_text_atomically(path, audacity_labels(d, options));
}

}  // namespace kp
