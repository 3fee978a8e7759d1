// ELAN .eaf export (EAF 3.0, https://www.mpi.nl/tools/elan/EAFv3.0.xsd): HEADER with the music as
// media, TIME_ORDER, a tier of key poses, one of beats and one of the structure's primitives
// (their movement class), and the linguistic type they use.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "annotation/annotation_export.h"
#include "annotation/xml_reader.h"
#include "common/atomic_file.h"

namespace kp {
namespace {

constexpr long long kPointLengthMs = 40;  // a key pose is a point; ELAN needs an interval

std::string mime_type_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".wav") return "audio/x-wav";
  if (ext == ".mp3") return "audio/mpeg";
  if (ext == ".mp4") return "video/mp4";
  return "unknown";
}

// A path as URL text, percent-encoding what a URL cannot hold (UTF-8 bytes too).
std::string url_encoded(const std::string& path) {
  std::string out;
  static constexpr char hex[] = "0123456789ABCDEF";
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += char(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// The absolute file:/// URL of a path (a relative one is taken from the current folder).
std::string file_url(const std::string& path) {
  return "file://" +
         url_encoded(std::filesystem::absolute(path).lexically_normal().generic_string());
}

// The media's URL relative to the folder of the .eaf ("./music.wav", "../audio/music.wav"), as
// ELAN writes RELATIVE_MEDIA_URL; "" when they share no root.
std::string relative_url(const std::string& media_path, const std::string& eaf_path) {
  namespace fs = std::filesystem;
  const fs::path media = fs::absolute(media_path).lexically_normal();
  const fs::path folder = fs::absolute(eaf_path).lexically_normal().parent_path();
  const fs::path relative = media.lexically_relative(folder);
  if (relative.empty()) return {};
  const std::string text = relative.generic_string();
  return url_encoded(text.rfind("../", 0) == 0 ? text : "./" + text);
}

struct Interval {
  long long start_ms, end_ms;
  std::string value;
};

// Intervals of the given points, each shortened so it ends before the next one starts.
std::vector<Interval> point_intervals(const std::vector<std::pair<double, std::string>>& points) {
  std::vector<Interval> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const long long start = std::llround(points[i].first * 1000.0);
    long long end = start + kPointLengthMs;
    if (i + 1 < points.size()) end = std::min(end, std::llround(points[i + 1].first * 1000.0));
    out.push_back({start, std::max(end, start + 1), points[i].second});
  }
  return out;
}

}  // namespace

std::string elan_eaf(const AnnotationDocument& d, const ExportSource& source,
                     const ExportOptions& options, const std::string& eaf_path) {
  std::vector<std::pair<double, std::string>> key_poses, beats;
  for (const KeyPose& k : exported_key_poses(d, options)) {
    if (k.time_s < 0) continue;  // ELAN times are not negative
    std::string value(key_pose_status_key(k.status));
    if (!k.note.empty()) value += ": " + k.note;
    key_poses.emplace_back(k.time_s, value);
  }
  for (const Beat& b : d.beats())
    if (b.time_s >= 0) beats.emplace_back(b.time_s, b.edited ? "beat (edited)" : "beat");
  // The structure's primitives as they are: intervals from key pose to key pose.
  std::vector<Interval> structure;
  for (const StructurePrimitive& p : d.structure) {
    const long long start = std::llround(p.start_s * 1000.0), end = std::llround(p.end_s * 1000.0);
    if (start < 0 || end <= start) continue;
    std::string value = p.mirrored ? p.label + "'" : p.label;
    if (!p.name.empty()) value += " " + p.name;
    structure.push_back({start, end, value});
  }
  const std::vector<Interval> tiers[] = {point_intervals(key_poses), point_intervals(beats),
                                         structure};
  const char* tier_names[] = {"keyposes", "beats", "structure"};

  std::string date = d.provenance.date.empty() ? "1970-01-01T00:00:00Z" : d.provenance.date;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<ANNOTATION_DOCUMENT AUTHOR=\"Keypose Studio\" DATE=\"" + xml_escape(date) +
         "\" FORMAT=\"3.0\" VERSION=\"3.0\" "
         "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.mpi.nl/tools/elan/EAFv3.0.xsd\">\n";
  out += "  <HEADER MEDIA_FILE=\"\" TIME_UNITS=\"milliseconds\">\n";
  if (!source.music_path.empty()) {
    out += "    <MEDIA_DESCRIPTOR MEDIA_URL=\"" + xml_escape(file_url(source.music_path)) +
           "\" MIME_TYPE=\"" + mime_type_of(source.music_path) + "\"";
    const std::string relative =
        eaf_path.empty() ? std::string() : relative_url(source.music_path, eaf_path);
    if (!relative.empty()) out += " RELATIVE_MEDIA_URL=\"" + xml_escape(relative) + "\"";
    // audio time = motion time + offset: the music's origin is `offset` into the music.
    const long long origin = std::llround(source.offset_s * 1000.0);
    if (origin > 0) out += " TIME_ORIGIN=\"" + std::to_string(origin) + "\"";
    out += "/>\n";
  }
  const std::size_t annotation_count = tiers[0].size() + tiers[1].size() + tiers[2].size();
  out += "    <PROPERTY NAME=\"lastUsedAnnotationId\">" + std::to_string(annotation_count) +
         "</PROPERTY>\n";
  out += "  </HEADER>\n  <TIME_ORDER>\n";
  int slot = 0;
  for (const auto& tier : tiers)
    for (const Interval& a : tier) {
      out += "    <TIME_SLOT TIME_SLOT_ID=\"ts" + std::to_string(++slot) + "\" TIME_VALUE=\"" +
             std::to_string(a.start_ms) + "\"/>\n";
      out += "    <TIME_SLOT TIME_SLOT_ID=\"ts" + std::to_string(++slot) + "\" TIME_VALUE=\"" +
             std::to_string(a.end_ms) + "\"/>\n";
    }
  out += "  </TIME_ORDER>\n";
  slot = 0;
  int id = 0;
  for (int t = 0; t < 3; ++t) {
    out +=
        std::string("  <TIER LINGUISTIC_TYPE_REF=\"default-lt\" TIER_ID=\"") + tier_names[t] + "\"";
    if (tiers[t].empty()) {
      out += "/>\n";
      continue;
    }
    out += ">\n";
    for (const Interval& a : tiers[t]) {
      out += "    <ANNOTATION>\n      <ALIGNABLE_ANNOTATION ANNOTATION_ID=\"a" +
             std::to_string(++id) + "\" TIME_SLOT_REF1=\"ts" + std::to_string(slot + 1) +
             "\" TIME_SLOT_REF2=\"ts" + std::to_string(slot + 2) + "\">\n";
      slot += 2;
      out += "        <ANNOTATION_VALUE>" + xml_escape(a.value) + "</ANNOTATION_VALUE>\n";
      out += "      </ALIGNABLE_ANNOTATION>\n    </ANNOTATION>\n";
    }
    out += "  </TIER>\n";
  }
  out +=
      "  <LINGUISTIC_TYPE GRAPHIC_REFERENCES=\"false\" LINGUISTIC_TYPE_ID=\"default-lt\" "
      "TIME_ALIGNABLE=\"true\"/>\n";
  out += "</ANNOTATION_DOCUMENT>\n";
  return out;
}

void write_elan_eaf(const std::string& path, const AnnotationDocument& d,
                    const ExportSource& source, const ExportOptions& options) {
  write_text_atomically(path, elan_eaf(d, source, options, path));
}

}  // namespace kp
