#pragma once
// A small reviewed document with every status, notes with characters that need quoting, and
// Japanese text, shared by the golden-file and round-trip tests.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "annotation/annotation_document.h"
#include "annotation/annotation_export.h"

namespace kp::test {

inline AnnotationDocument reviewed_document() {
  AnnotationDocument d;
  d.beat_period_s = 0.704;
  d.frame_rate = 120;
  d.duration_s = 6.0;
  d.provenance = {{{"hand.stop_speed_ratio", 0.2}, {"variant", "default"}},
                  "0.0.9-test",
                  "2026-12-14T10:00:00Z",
                  "music",
                  "music"};
  auto add = [&](double t, KeyPoseStatus s, std::optional<double> detected, std::string note,
                 std::vector<std::string> parts) {
    KeyPose k;
    k.time_s = t;
    k.status = s;
    k.detected_time_s = detected;
    k.note = std::move(note);
    k.parts = std::move(parts);
    d.insert_key_pose(k);
  };
  add(0.512, KeyPoseStatus::Accepted, 0.512, "", {"left_hand", "right_hand", "com"});
  add(1.216, KeyPoseStatus::Moved, 1.2, "arms \"high\", then down", {"left_hand", "com"});
  add(1.920, KeyPoseStatus::Rejected, 1.92, "not a stop", {"feet", "com"});
  add(2.624, KeyPoseStatus::Detected, 2.624, "", {"right_hand", "feet", "com"});
  add(3.1, KeyPoseStatus::Added, std::nullopt, "手を合わせる", {});
  for (int i = 0; i < 8; ++i) d.insert_beat({0, 0.512 + 0.704 * i, false, 0.512 + 0.704 * i});
  Beat edited = d.beats()[3];
  edited.time_s = 2.63;
  edited.edited = true;
  d.replace_beat(edited);
  d.insert_note({0, 2.0, "二番"});
  // The primitives between the active key poses, one class merged and named by the master.
  d.structure = {{0.512, 1.216, "A", "手拍子", false, true},
                 {1.216, 2.624, "B", "", false, false},
                 {2.624, 3.1, "A", "手拍子", true, true}};
  return d;
}

inline ExportSource reviewed_source() {
  return {"/archive/aizu/会津磐梯山.wav", "/archive/aizu/female.c3d", 0.25};
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One folder per process: ctest runs each test of a fixture as its own process, in parallel, so a
// shared name would let one test's set-up delete another's files.
inline std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kp_annotation_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace kp::test
