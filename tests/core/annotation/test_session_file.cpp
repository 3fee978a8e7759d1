#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "annotation/session_file.h"
#include "common/file_error.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("kp_session_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string load_error(const fs::path& p) {
  try {
    read_session(p.string());
  } catch (const FileError& e) {
    return std::string(e.what());
  }
  return "no error";
}

Session sample(const fs::path& dir) {
  Session s;
  s.music_path = (dir / "audio" / "会津磐梯山.wav").string();
  s.motion_path = (dir / "mocap" / "female.c3d").string();
  s.offset_s = 0.125;
  s.tempo_bpm = 85.0;
  s.downbeat_s = 2.11;
  s.downbeat_follows_music = true;
  s.parameters = Parameters::preset("paper");
  KeyPose k;
  k.time_s = 1.216;
  k.status = KeyPoseStatus::Moved;
  k.detected_time_s = 1.2;
  k.note = "とめ";
  s.annotations.insert_key_pose(k);
  s.annotations.insert_beat({0, 0.5, false, 0.5});
  s.annotations.provenance = {{{"x", 1}}, "0.1.0", "2026-12-14T10:00:00Z", "music", "music"};
  s.annotations.frame_rate = 120;
  s.view = {{"zoom", 2.5}};
  s.preset = "paper";
  s.motion_options.up_axis = "y";
  s.motion_options.units_to_metres = 0.001;
  s.motion_options.skeleton_path = (dir / "mocap" / "143.asf").string();
  s.body_mapping = {{"left_hand", {"LWRA", "LWRB"}}, {"head", "LFHD"}};
  s.annotations.add_deleted_key_pose({7, 2.4, {"left_hand", "com"}});
  return s;
}

TEST(SessionFile, RoundTripWithRelativePathsAndJapaneseNames) {
  const fs::path dir = fresh_dir("roundtrip");
  const fs::path file = dir / "sessions" / "会津磐梯山.json";
  fs::create_directories(file.parent_path());
  const Session s = sample(dir);
  write_session(file.string(), s);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(file));
  EXPECT_EQ(j["schema"], kSessionSchema);
  EXPECT_EQ(j["inputs"]["music"], "../audio/会津磐梯山.wav");
  EXPECT_EQ(j["inputs"]["motion"], "../mocap/female.c3d");
  const Session back = read_session(file.string());
  EXPECT_EQ(back.music_path, s.music_path);
  EXPECT_EQ(back.motion_path, s.motion_path);
  EXPECT_DOUBLE_EQ(back.offset_s, 0.125);
  EXPECT_EQ(back.tempo_bpm, 85.0);
  EXPECT_FALSE(back.first_beat_s);
  EXPECT_EQ(back.downbeat_s, 2.11);
  EXPECT_TRUE(back.downbeat_follows_music);
  EXPECT_FALSE(back.tempo_follows_music);
  EXPECT_EQ(back.parameters, s.parameters);
  EXPECT_EQ(back.annotations, s.annotations);
  EXPECT_EQ(back.view, s.view);
  EXPECT_EQ(back.preset, "paper");
  EXPECT_EQ(back.motion_options.up_axis, "y");
  EXPECT_EQ(back.motion_options.units_to_metres, 0.001);
  EXPECT_FALSE(back.motion_options.frame_rate);
  EXPECT_EQ(back.motion_options.skeleton_path, s.motion_options.skeleton_path);
  EXPECT_EQ(j["motion_import"]["skeleton_path"], "../mocap/143.asf");
  EXPECT_EQ(back.body_mapping, s.body_mapping);
  ASSERT_EQ(back.annotations.deleted_key_poses().size(), 1u);
  EXPECT_EQ(back.annotations.deleted_key_poses()[0].id, 7);
  EXPECT_FALSE(back.recovery_of);
  // Moving the whole folder keeps the session working: the paths follow.
  const fs::path moved = fresh_dir("roundtrip_moved") / "copy";
  fs::rename(dir, moved);
  const Session relocated = read_session((moved / "sessions" / "会津磐梯山.json").string());
  EXPECT_EQ(relocated.music_path, (moved / "audio" / "会津磐梯山.wav").string());
}

TEST(SessionFile, WritesAtomicallyLeavingNoTemporaryFiles) {
  const fs::path dir = fresh_dir("atomic");
  const fs::path file = dir / "s.json";
  write(file, "old");
  write_session(file.string(), sample(dir));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  EXPECT_NO_THROW(read_session(file.string()));
  // A directory that does not exist: one FileError, and the old file is untouched.
  EXPECT_THROW(write_session((dir / "missing" / "s.json").string(), sample(dir)), FileError);
}

TEST(SessionFile, OtherVersionsAndMalformedFilesGiveOneClearError) {
  const fs::path dir = fresh_dir("errors");
  const fs::path f = dir / "bad.json";
  write(f, R"({"schema": "keypose.session/6", "inputs": {}})");
  EXPECT_EQ(load_error(f), f.string() +
                               " (schema): written by a newer Keypose Studio (schema "
                               "\"keypose.session/6\"); this version reads \"keypose.session/5\"");
  write(f, R"({"schema": "keypose.session/0"})");
  EXPECT_EQ(load_error(f), f.string() +
                               " (schema): an older session format "
                               "(\"keypose.session/0\") that this version cannot read");
  write(f, R"({"schema": "keypose.analysis/1"})");
  EXPECT_EQ(load_error(f), f.string() +
                               " (schema): not a Keypose session (schema "
                               "\"keypose.analysis/1\")");
  write(f, "{\n  \"schema\": \"keypose.session/1\",\n  \"inputs\": {\"offset_s\": 0.5,,}\n}");
  EXPECT_EQ(load_error(f).rfind(f.string() + " (line 3, column 30): not valid JSON", 0), 0u)
      << load_error(f);
  write(f, R"({"schema": "keypose.session/1", "inputs": {"offset_s": "soon"}})");
  EXPECT_EQ(load_error(f), f.string() + " (inputs.offset_s): expected a number");
  write(f, R"({"schema": "keypose.session/1", "parameters": {"no.such.key": 1}})");
  EXPECT_EQ(load_error(f).rfind(f.string() + " (parameters): ", 0), 0u) << load_error(f);
  write(f, R"({"schema": "keypose.session/1", "annotations": {"key_poses": [{"time_s": null}]}})");
  EXPECT_EQ(load_error(f), f.string() + " (annotations.key_poses[0].time_s): missing");
  write(f, "");
  EXPECT_EQ(load_error(f).rfind(f.string() + " (line 1, column 1): not valid JSON", 0), 0u);
  EXPECT_EQ(
      load_error(dir / "absent.json").rfind((dir / "absent.json").string() + ": cannot open", 0),
      0u);
  write(f, "[1, 2]");
  EXPECT_EQ(load_error(f), f.string() + " (top level): not a Keypose session");
}

TEST(SessionFile, VersionOneFilesAreMigratedWithEveryDecisionKept) {
  // A session as Keypose Studio 0.1 wrote it (schema /1: no motion import, preset or tombstones).
  const fs::path dir = fresh_dir("migrate");
  const fs::path f = dir / "old.json";
  write(f, R"({"schema": "keypose.session/1", "program_version": "0.1.0",
    "inputs": {"music": "m.wav", "motion": "d.c3d", "offset_s": 0.25, "method": "music"},
    "parameters": {}, "provenance": {"date": "2026-12-01T10:00:00Z", "method": "music"},
    "annotations": {"beat_period_s": 0.7, "key_poses": [
      {"id": 3, "time_s": 1.4, "status": "accepted", "parts": ["com"], "detected_time_s": 1.4},
      {"id": 5, "time_s": 2.9, "status": "moved", "note": "とめ", "detected_time_s": 2.8},
      {"id": 6, "time_s": 3.5, "status": "rejected", "detected_time_s": 3.5}],
      "beats": [0.7, 1.4], "notes": [{"id": 1, "time_s": 2.0, "text": "chorus"}]}})");
  const Session s = read_session(f.string());
  EXPECT_EQ(s.music_path, (dir / "m.wav").string());
  EXPECT_DOUBLE_EQ(s.offset_s, 0.25);
  ASSERT_EQ(s.annotations.key_poses().size(), 3u);
  EXPECT_EQ(s.annotations.key_pose(3)->status, KeyPoseStatus::Accepted);
  EXPECT_EQ(s.annotations.key_pose(5)->note, "とめ");
  EXPECT_EQ(s.annotations.key_pose(6)->status, KeyPoseStatus::Rejected);
  EXPECT_EQ(s.annotations.beats().size(), 2u);
  EXPECT_EQ(s.annotations.notes().size(), 1u);
  EXPECT_TRUE(s.annotations.deleted_key_poses().empty());
  EXPECT_EQ(s.preset, "");
  EXPECT_FALSE(s.motion_options.up_axis);
  EXPECT_TRUE(s.body_mapping.is_null());
  EXPECT_EQ(s.drift_ppm, 0.0);
  // Written back, it is a current file that reads the same.
  write_session(f.string(), s);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(f))["schema"], kSessionSchema);
  EXPECT_EQ(read_session(f.string()).annotations, s.annotations);
}

TEST(SessionFile, TombstonesAndMotionImportAreChecked) {
  const fs::path dir = fresh_dir("tombstones");
  const fs::path f = dir / "bad.json";
  write(f, R"({"schema": "keypose.session/2", "annotations": {"key_poses": [{"id": 4, "time_s": 1}],
               "deleted_key_poses": [{"id": 4, "time_s": 2}]}})");
  EXPECT_EQ(load_error(f),
            f.string() + " (annotations.deleted_key_poses[0].id): also the id of a key pose");
  write(f, R"({"schema": "keypose.session/2", "motion_import": {"up_axis": "w"}})");
  EXPECT_EQ(load_error(f), f.string() + " (motion_import.up_axis): expected \"x\", \"y\" or \"z\"");
  write(f, R"({"schema": "keypose.session/2", "motion_import": {"body_mapping": [1]}})");
  EXPECT_EQ(load_error(f), f.string() + " (motion_import.body_mapping): expected an object");
  // A tombstone's id is never given to a new key pose.
  write(
      f,
      R"({"schema": "keypose.session/2", "annotations": {"deleted_key_poses": [{"id": 9, "time_s": 2}]}})");
  Session s = read_session(f.string());
  EXPECT_EQ(s.annotations.insert_key_pose({}), 10);
}

TEST(SessionFile, VersionTwoFilesKeepTheirOffsetAndGainADriftOfZero) {
  const fs::path dir = fresh_dir("migrate2");
  const fs::path f = dir / "two.json";
  write(f, R"({"schema": "keypose.session/2", "inputs": {"offset_s": -1.5},
               "preset": "builtin:default", "motion_import": {"up_axis": "z"},
               "annotations": {"key_poses": [{"id": 2, "time_s": 1, "status": "accepted"}],
                               "deleted_key_poses": [{"id": 7, "time_s": 3}]}})");
  Session s = read_session(f.string());
  EXPECT_DOUBLE_EQ(s.offset_s, -1.5);
  EXPECT_EQ(s.drift_ppm, 0.0);
  EXPECT_EQ(s.preset, "builtin:default");
  EXPECT_EQ(s.motion_options.up_axis, "z");
  EXPECT_EQ(s.annotations.key_pose(2)->status, KeyPoseStatus::Accepted);
  ASSERT_EQ(s.annotations.deleted_key_poses().size(), 1u);
  // A drift set and saved comes back; one beyond any recording's is refused.
  s.drift_ppm = -312.5;
  write_session(f.string(), s);
  EXPECT_DOUBLE_EQ(read_session(f.string()).drift_ppm, -312.5);
  write(f, R"({"schema": "keypose.session/3", "inputs": {"drift_ppm": 5000}})");
  EXPECT_EQ(load_error(f), f.string() +
                               " (inputs.drift_ppm): a clock drift beyond 1000 ppm is "
                               "not a recording's");
  write(f, R"({"schema": "keypose.session/3", "inputs": {"offset_s": -1e12}})");
  EXPECT_EQ(load_error(f),
            f.string() + " (inputs.offset_s): an offset beyond an hour is not a recording's");
}

TEST(SessionFile, StructureDecisionsAndTheShownStructureRoundTrip) {
  const fs::path dir = fresh_dir("structure");
  const fs::path f = dir / "s.json";
  Session s = sample(dir);
  s.annotations.structure_decisions.classes = {{3, "手拍子"}, {5, ""}};
  s.annotations.structure_decisions.occurrences = {{1.0, 2.0, 3}, {2.0, 3.5, 5}, {3.5, 4.5, 3}};
  s.annotations.structure = {{1.0, 2.0, "A", "手拍子", false, true},
                             {2.0, 3.5, "B", "", true, true},
                             {3.5, 4.5, "A", "手拍子", true, true},
                             {4.5, 6.0, "C", "", false, false}};
  write_session(f.string(), s);
  const Session back = read_session(f.string());
  EXPECT_EQ(back.annotations.structure_decisions, s.annotations.structure_decisions);
  EXPECT_EQ(back.annotations.structure, s.annotations.structure);
  EXPECT_EQ(structure_text(back.annotations.structure), "A B' A' C");
  // A decision naming a class that does not exist is refused with where it is.
  write(f, R"({"schema": "keypose.session/4", "annotations": {"structure_decisions":
               {"classes": [{"id": 1, "name": "x"}], "occurrences": [{"start_s": 1, "end_s": 2,
               "class": 2}]}}})");
  EXPECT_EQ(load_error(f), f.string() +
                               " (annotations.structure_decisions.occurrences[0].class): no class "
                               "with this id");
  write(f, R"({"schema": "keypose.session/4", "annotations": {"structure":
               [{"start_s": 3, "end_s": 2, "class": "A"}]}})");
  EXPECT_EQ(load_error(f), f.string() + " (annotations.structure[0].end_s): before start_s");
}

TEST(SessionFile, VersionThreeFilesGainNoStructureDecisions) {
  const fs::path dir = fresh_dir("migrate3");
  const fs::path f = dir / "three.json";
  write(f, R"({"schema": "keypose.session/3", "inputs": {"offset_s": 0.25, "drift_ppm": 40},
               "annotations": {"key_poses": [{"id": 2, "time_s": 1, "status": "rejected"}]}})");
  const Session s = read_session(f.string());
  EXPECT_DOUBLE_EQ(s.drift_ppm, 40.0);
  EXPECT_EQ(s.annotations.key_pose(2)->status, KeyPoseStatus::Rejected);
  EXPECT_TRUE(s.annotations.structure_decisions.empty());
  EXPECT_TRUE(s.annotations.structure.empty());
}

TEST(SessionFile, VersionFourFilesKeepTheirRhythmAndGainNoMarkedDownbeat) {
  const fs::path dir = fresh_dir("migrate4");
  const fs::path f = dir / "four.json";
  write(f, R"({"schema": "keypose.session/4", "inputs": {"music": "m.wav", "tempo_bpm": 92,
               "first_beat_s": 1.5},
               "annotations": {"key_poses": [{"id": 3, "time_s": 2, "status": "accepted"}]}})");
  const Session s = read_session(f.string());
  EXPECT_EQ(s.tempo_bpm, 92.0);
  EXPECT_EQ(s.first_beat_s, 1.5);
  EXPECT_FALSE(s.downbeat_s);
  // Its tempo was given with the music open: the music's, as a /4 program treated it.
  EXPECT_TRUE(s.tempo_follows_music);
  EXPECT_FALSE(s.downbeat_follows_music);
  write(f, R"({"schema": "keypose.session/4", "inputs": {"tempo_bpm": 92}})");
  EXPECT_FALSE(read_session(f.string()).tempo_follows_music);  // no music: the dancer's
  EXPECT_EQ(s.annotations.key_pose(3)->status, KeyPoseStatus::Accepted);
  write_session(f.string(), s);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(f));
  EXPECT_EQ(j["schema"], "keypose.session/5");
  EXPECT_TRUE(j["inputs"]["downbeat_s"].is_null());
}

TEST(SessionFile, RecoveryMarkerRoundTrips) {
  const fs::path dir = fresh_dir("recovery");
  Session s = sample(dir);
  s.recovery_of = (dir / "s.json").string();
  write_session((dir / "s.json.recovery").string(), s);
  EXPECT_EQ(read_session((dir / "s.json.recovery").string()).recovery_of, s.recovery_of);
}

TEST(SessionFile, PathsRelativeAndResolved) {
  EXPECT_EQ(path_relative_to("/a/b/c.wav", "/a/d"), "../b/c.wav");
  EXPECT_EQ(path_relative_to("/a/b/c.wav", "/a/b"), "c.wav");
  EXPECT_EQ(path_relative_to("", "/a"), "");
  EXPECT_EQ(path_resolved_from("../b/c.wav", "/a/d"), "/a/b/c.wav");
  EXPECT_EQ(path_resolved_from("/x/y.wav", "/a/d"), "/x/y.wav");
}

}  // namespace
}  // namespace kp
