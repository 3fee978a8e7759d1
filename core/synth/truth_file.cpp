#include "synth/truth_file.h"

#include <cmath>

#include "common/file_error.h"
#include "common/json_file.h"
#include "common/version.h"

namespace kp::synth {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxTruthBytes = 256u << 20;

int frame_of(double t, double fps) {
  return int(std::lround(t * fps));
}

const json& field(const json& j, const char* key, const std::string& file,
                  const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw FileError(file, where, std::string("missing field \"") + key + "\"");
  return j.at(key);
}

double number(const json& j, const char* key, const std::string& file, const std::string& where) {
  const json& v = field(j, key, file, where);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw FileError(file, where + "." + key, "not a finite number");
  return v.get<double>();
}

std::vector<std::string> strings(const json& j, const std::string& file, const std::string& where) {
  if (!j.is_array()) throw FileError(file, where, "not an array of names");
  std::vector<std::string> out;
  for (const json& v : j) {
    if (!v.is_string()) throw FileError(file, where, "not an array of names");
    out.push_back(v.get<std::string>());
  }
  return out;
}

const json& array(const json& j, const char* key, const std::string& file) {
  const json& v = field(j, key, file, "top level");
  if (!v.is_array()) throw FileError(file, key, "not an array");
  return v;
}

// Calls parse(record, "key[i]") for each element of the array j[key].
template <class Parse>
void for_each_record(const json& j, const char* key, const std::string& file, Parse parse) {
  const json& records = array(j, key, file);
  for (std::size_t i = 0; i < records.size(); ++i)
    parse(records[i], std::string(key) + "[" + std::to_string(i) + "]");
}

}  // namespace

json settings_to_json(const SynthSettings& s) {
  json j;
  j["seed"] = s.seed;
  j["duration_s"] = s.duration_s;
  j["bpm"] = s.bpm;
  j["accelerate_to_bpm"] = s.accelerate_to_bpm ? json(*s.accelerate_to_bpm) : json(nullptr);
  j["tempo_map"] = s.tempo_map;
  j["fps"] = s.fps;
  j["sample_rate"] = s.sample_rate;
  j["intro_s"] = s.intro_s;
  j["intro"] = s.intro == IntroKind::Drone ? "drone" : "silence";
  j["drums"] = s.drums;
  j["offbeat_notes"] = s.offbeat_notes;
  j["offbeat_level"] = s.offbeat_level;
  j["stereo"] = s.stereo;
  j["noise_mm"] = s.noise_mm;
  j["gaps"] = s.gaps;
  j["gap_min_s"] = s.gap_min_s;
  j["gap_max_s"] = s.gap_max_s;
  j["offset_s"] = s.offset_s;
  j["drift_ppm"] = s.drift_ppm;
  j["jitter_s"] = s.dance.jitter_s;
  j["sloppy_probability"] = s.dance.sloppy_probability;
  j["decoys"] = s.dance.decoys;
  j["hold_max_s"] = s.dance.hold_max_s;
  j["pause_probability"] = s.dance.pause_probability;
  j["phrase_beats"] = {s.dance.phrase_min_beats, s.dance.phrase_max_beats};
  // Written only when used, so that the files of every other performance stay as they were.
  if (s.phrases)
    j["phrases"] = {{"phrase_count", s.phrases->phrase_count},
                    {"moves", {s.phrases->moves_min, s.phrases->moves_max}},
                    {"mirror_probability", s.phrases->mirror_probability}};
  if (s.second_dancer)
    j["second_dancer"] = {{"legs", s.second_dancer->body.legs},
                          {"arms", s.second_dancer->body.arms},
                          {"torso", s.second_dancer->body.torso},
                          {"timing_error_s", s.second_dancer->timing_error_s}};
  // The harder material's settings, only where they differ from the original generator (so
  // that the files of the original settings stay as they were).
  const SynthSettings plain;
  if (s.style != plain.style) j["style"] = s.style == MusicStyle::FolkVoice ? "folk" : "plucked";
  if (s.beats_per_bar != plain.beats_per_bar || s.subdivision != plain.subdivision)
    j["meter"] = {{"beats_per_bar", s.beats_per_bar}, {"subdivision", s.subdivision}};
  if (s.swing != plain.swing) j["swing"] = s.swing;
  if (s.syncopation != plain.syncopation) j["syncopation"] = s.syncopation;
  if (s.rubato != plain.rubato) j["rubato"] = s.rubato;
  if (s.dance.continuous)
    j["continuous_dancer"] = {{"stop_every_beats", s.dance.stop_every_beats},
                              {"bounce_m", s.dance.bounce_m},
                              {"dip", {s.dance.dip_min, s.dance.dip_max}}};
  return j;
}

json truth_to_json(const Performance& p, const WrittenFiles& files) {
  const double fps = p.settings.fps;
  const double offset = p.settings.offset_s;
  json j;
  j["schema"] = kTruthSchema;
  j["program_version"] = kProgramVersion;
  j["generator"] = settings_to_json(p.settings);
  j["clocks"] = {{"offset_s", offset},
                 {"drift_ppm", p.settings.drift_ppm},
                 {"meaning", "audio time = offset_s + motion time * (1 + drift_ppm / 1e6)"}};
  json tempo = json::array();
  for (const TempoNode& n : p.tempo.nodes())
    tempo.push_back({{"time_s_audio", n.time_s}, {"bpm", n.bpm}});
  double mean_period = 0.0;
  if (p.beats_s.size() > 1)
    mean_period = (p.beats_s.back() - p.beats_s.front()) / double(p.beats_s.size() - 1);
  j["tempo"] = {{"constant", p.tempo.is_constant()},
                {"map", tempo},
                {"mean_period_s", mean_period},
                {"mean_bpm", mean_period > 0 ? 60.0 / mean_period : 0.0}};
  j["beats"] = p.beats_s;
  j["beats_audio"] = p.beats_audio_s;
  j["offbeat_notes_audio"] = p.score.offbeat_onsets_s;
  if (p.settings.beats_per_bar != 4 || p.settings.subdivision != 2 ||
      p.settings.style != MusicStyle::Plucked || p.settings.swing != 0.5 ||
      p.settings.syncopation > 0.0 || p.settings.rubato > 0.0) {
    // Bars start on beat 0 (the score's accent); only for the harder material, see above.
    json downbeats = json::array();
    for (std::size_t i = 0; i < p.beats_s.size(); i += std::size_t(p.settings.beats_per_bar))
      downbeats.push_back(p.beats_s[i]);
    j["meter"] = p.settings.beats_per_bar;
    j["downbeats"] = downbeats;
  }
  json keys = json::array();
  for (std::size_t i = 0; i < p.dance.key_poses.size(); ++i) {
    const TruthKeyPose& k = p.dance.key_poses[i];
    json part_times = json::object();
    for (std::size_t q = 0; q < k.parts.size(); ++q)
      part_times[k.parts[q]] = p.motion_time(k.part_times_s[q]);
    const double t = p.motion_time(k.time_s);
    keys.push_back({{"time_s", t},
                    {"frame", frame_of(t, fps)},
                    {"beat_index", k.beat_index},
                    {"parts", k.parts},
                    {"part_times_s", part_times},
                    {"sloppy", k.sloppy_part.empty() ? json(nullptr) : json(k.sloppy_part)},
                    {"hold_s", k.hold_s},
                    {"com_speed", p.key_pose_com_speed[i]}});
  }
  j["keyposes"] = keys;
  json decoys = json::array();
  for (std::size_t i = 0; i < p.dance.decoys.size(); ++i) {
    const TruthDecoy& d = p.dance.decoys[i];
    const double t = p.motion_time(d.time_s);
    decoys.push_back({{"time_s", t},
                      {"frame", frame_of(t, fps)},
                      {"beat_index", d.beat_index},
                      {"still_parts", d.still_parts},
                      {"com_speed", p.decoy_com_speed[i]}});
  }
  j["decoys"] = decoys;
  json segments = json::array();
  for (const DanceSegment& s : p.dance.segments)
    segments.push_back({{"kind", segment_kind_key(s.kind)},
                        {"start_s", p.motion_time(s.start_s)},
                        {"end_s", p.motion_time(s.end_s)}});
  j["segments"] = segments;
  if (p.settings.phrases) {  // the movement class of each primitive between two key poses
    json primitives = json::array();
    for (const TruthPrimitive& q : p.primitives)
      primitives.push_back({{"start_s", p.motion_time(q.start_s)},
                            {"end_s", p.motion_time(q.end_s)},
                            {"first_beat", q.first_beat},
                            {"last_beat", q.last_beat},
                            {"class", q.label},
                            {"mirrored", q.mirrored},
                            {"phrase", q.phrase},
                            {"move", q.move}});
    j["primitives"] = primitives;
    j["structure"] = structure_string(p.primitives);
  }
  if (p.settings.second_dancer)  // one per key pose: how late (+) this dancer arrives there
    j["timing_errors_s"] = p.timing_errors_s;
  json gaps = json::array();
  for (const TruthGap& g : p.gaps)
    gaps.push_back({{"marker", g.marker},
                    {"first_frame", g.first_frame},
                    {"frame_count", g.frame_count},
                    {"start_s", g.start_s},
                    {"end_s", g.end_s}});
  j["gaps"] = gaps;
  j["motion"] = {{"fps", fps},
                 {"frame_count", p.markers.frame_count},
                 {"duration_s", p.markers.duration_s()},
                 {"markers", p.markers.point_names},
                 {"joints", p.joints.point_names},
                 {"units", "C3D: mm, Z-up; BVH: cm, Y-up"}};
  j["music"] = {{"sample_rate", p.music.sample_rate},
                {"channels", p.music_stereo.empty() ? 1 : 2},
                {"duration_s", p.music.duration_s()}};
  const auto name = [&](const std::string& path) {
    return path.empty() ? json(nullptr) : json(path.substr(path.find_last_of('/') + 1));
  };
  j["files"] = {{"music", name(files.music)}, {"c3d", name(files.c3d)}, {"bvh", name(files.bvh)}};
  return j;
}

SynthTruth read_synth_truth(const std::string& path) {
  const json j = read_json_text_file(path, kMaxTruthBytes, "a truth file");
  if (!j.is_object() || !j.contains("schema") || j["schema"] != kTruthSchema)
    throw FileError(path, "schema",
                    std::string("not a synthetic truth file (expected \"") + kTruthSchema + "\")");
  SynthTruth t;
  try {
    const json& clocks = field(j, "clocks", path, "top level");
    t.offset_s = number(clocks, "offset_s", path, "clocks");
    t.drift_ppm = clocks.contains("drift_ppm") ? number(clocks, "drift_ppm", path, "clocks") : 0.0;
    const json& motion = field(j, "motion", path, "top level");
    t.frame_rate = number(motion, "fps", path, "motion");
    t.duration_s = number(motion, "duration_s", path, "motion");
    for (const json& n : array(field(j, "tempo", path, "top level"), "map", path))
      t.tempo.push_back(
          {number(n, "time_s_audio", path, "tempo.map"), number(n, "bpm", path, "tempo.map")});
    for (const json& b : array(j, "beats", path)) {
      if (!b.is_number()) throw FileError(path, "beats", "not a number");
      t.beats_s.push_back(b.get<double>());
    }
    for_each_record(j, "keyposes", path, [&](const json& r, const std::string& where) {
      TruthKeyPose k;
      k.time_s = number(r, "time_s", path, where);
      k.beat_index = int(number(r, "beat_index", path, where));
      k.parts = strings(field(r, "parts", path, where), path, where + ".parts");
      const json& times = field(r, "part_times_s", path, where);
      for (const std::string& part : k.parts)
        k.part_times_s.push_back(number(times, part.c_str(), path, where));
      const json& sloppy = field(r, "sloppy", path, where);
      if (sloppy.is_string()) k.sloppy_part = sloppy.get<std::string>();
      k.hold_s = number(r, "hold_s", path, where);
      t.key_poses.push_back(std::move(k));
    });
    for_each_record(j, "decoys", path, [&](const json& r, const std::string& where) {
      t.decoys.push_back(
          {number(r, "time_s", path, where), int(number(r, "beat_index", path, where)),
           strings(field(r, "still_parts", path, where), path, where + ".still_parts")});
    });
    for_each_record(j, "gaps", path, [&](const json& r, const std::string& where) {
      const json& marker = field(r, "marker", path, where);
      if (!marker.is_string()) throw FileError(path, where + ".marker", "not a name");
      t.gaps.push_back({marker.get<std::string>(), int(number(r, "first_frame", path, where)),
                        int(number(r, "frame_count", path, where)),
                        number(r, "start_s", path, where), number(r, "end_s", path, where)});
    });
    t.generator = field(j, "generator", path, "top level");
  } catch (const json::exception& e) {
    throw FileError(path, "", std::string("malformed truth file: ") + e.what());
  }
  return t;
}

}  // namespace kp::synth
