#pragma once
// The annotation document: what an expert's review produces. Key poses (each with a stable id, a
// review status and a note), the beat lines (which a master may correct), free notes on the
// timeline, the provenance of the detected set, and an optional reference annotation to score
// against. Every time is seconds on the MOTION clock (docs/architecture.md).
//
// The document is plain data with small invariant-keeping edits (sorted by time, unique ids); the
// undo history lives in the UI (ui/review/key_pose_model.h), which calls these edits.
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "annotation/structure_decisions.h"

namespace kp {

// detected: as the analysis found it, not yet reviewed. accepted: confirmed where it is. moved:
// confirmed at a corrected time. rejected: the master says it is not a key pose (kept, so that a
// re-run does not bring it back). added: placed by the master where nothing was detected.
enum class KeyPoseStatus { Detected = 0, Accepted, Moved, Rejected, Added };
inline constexpr int kKeyPoseStatusCount = 5;

std::string_view key_pose_status_key(KeyPoseStatus status);  // "detected", "accepted", ...
std::optional<KeyPoseStatus> key_pose_status_from_key(std::string_view key);

struct KeyPose {
  int id = 0;           // stable for the document's lifetime; 0 = "assign one"
  double time_s = 0.0;  // current time (motion clock)
  KeyPoseStatus status = KeyPoseStatus::Detected;
  std::string note;
  std::vector<std::string> parts;         // candidate group keys that supported the detection
  std::optional<double> detected_time_s;  // where the detection put it; none for added ones

  bool reviewed() const { return status != KeyPoseStatus::Detected; }
  // Counts as a key pose for exports, primitives and scoring (everything but rejected).
  bool active() const { return status != KeyPoseStatus::Rejected; }
  bool operator==(const KeyPose&) const = default;
};

// A detected key pose the master deleted (a tombstone). It is shown in no lane and exported
// nowhere but the session; on every re-run it suppresses the detection nearest to it (see
// annotation/detection_merge.h), so that a deletion survives re-runs, saves and recovery.
struct DeletedKeyPose {
  int id = 0;                      // the id the key pose had (never given to another)
  double time_s = 0.0;             // where the detection had put it (motion clock)
  std::vector<std::string> parts;  // what supported that detection (breaks ties only)
  bool operator==(const DeletedKeyPose&) const = default;
};

struct Beat {
  int id = 0;  // stable; 0 = "assign one"
  double time_s = 0.0;
  bool edited = false;                    // moved or added by hand
  std::optional<double> detected_time_s;  // none for a beat added by hand
  bool operator==(const Beat&) const = default;
};

struct TimelineNote {
  int id = 0;
  double time_s = 0.0;
  std::string text;
  bool operator==(const TimelineNote&) const = default;
};

// How the detected key pose set was made (docs/architecture.md).
struct Provenance {
  nlohmann::json parameters = nlohmann::json::object();  // kp::Parameters::to_json()
  std::string program_version;
  std::string date;         // ISO 8601 UTC, e.g. "2026-12-14T18:06:07Z"
  std::string method;       // "music" or "motion"
  std::string beat_source;  // "music", "motion", "tempo" (AnalysisResult::beat_source)
  bool operator==(const Provenance&) const = default;
};

// A reference annotation (e.g. the master's manual one) loaded to score the key poses against.
struct ReferenceAnnotation {
  std::string source_path;          // as loaded (UTF-8)
  std::string format;               // "json", "csv", "audacity", "eaf"
  std::vector<double> times_s;      // ascending, motion clock
  std::vector<std::string> labels;  // one per time (may be empty strings)
  bool operator==(const ReferenceAnnotation&) const = default;
};

// One primitive of the dance's structure as last shown: the classes found between the key poses
// with the master's decisions applied (annotation/structure_decisions.h). Derived, like the
// resolved key poses: kept in the session so that exports and `keypose export --session` have
// it without the motion.
struct StructurePrimitive {
  double start_s = 0.0, end_s = 0.0;  // motion clock
  std::string label;                  // "A", "B", ...
  std::string name;                   // the master's name of the class ("" = none)
  bool mirrored = false;              // left and right swapped (written A')
  bool decided = false;               // the class is the master's (merged, split, moved, named)
  bool operator==(const StructurePrimitive&) const = default;
};

class AnnotationDocument {
public:
  // ---- key poses: kept sorted by time (ties by id) ----
  const std::vector<KeyPose>& key_poses() const { return key_poses_; }
  const KeyPose* key_pose(int id) const;
  int key_pose_index(int id) const;  // -1 when absent
  // Inserts (id 0 gets a fresh id; an id already present throws std::invalid_argument).
  // Returns the id.
  int insert_key_pose(KeyPose key_pose);
  // Inserts many at once in O(N log N) whatever their order (a reader of a 200k session): the
  // same checks as insert_key_pose, the document unchanged when one fails.
  void insert_key_poses(std::vector<KeyPose> key_poses);
  std::optional<KeyPose> remove_key_pose(int id);
  // Removes every key pose for which drop(k) is true, in one pass (a re-run drops thousands).
  template <typename Predicate>
  void remove_key_poses_if(Predicate drop) {
    std::erase_if(key_poses_, [&](const KeyPose& k) {
      if (!drop(k)) return false;
      key_pose_times_.erase(k.id);
      return true;
    });
  }
  // Each returns false when the id is absent.
  bool set_key_pose_time(int id, double time_s);
  bool set_key_pose_status(int id, KeyPoseStatus status);
  bool set_key_pose_note(int id, std::string note);
  bool replace_key_pose(const KeyPose& key_pose);  // same id, every field

  // Tombstones of deleted detected key poses, sorted by time. Adding one reserves its id.
  const std::vector<DeletedKeyPose>& deleted_key_poses() const { return deleted_key_poses_; }
  void add_deleted_key_pose(DeletedKeyPose tombstone);
  bool remove_deleted_key_pose(int id);  // false when there is none with that id
  template <typename Predicate>
  void remove_deleted_key_poses_if(Predicate drop) {
    std::erase_if(deleted_key_poses_, drop);
  }

  // Detected key poses a re-run dropped, by time: a later detection near one takes its id back
  // (a threshold changed and changed back gives the same ids). Kept for the document's life in
  // memory only: not saved, not compared (detection_merge.cpp).
  void retire_detected_key_pose(int id, double time_s);
  // The id retired nearest time_s within `window` (and forgets it); 0 when there is none.
  int take_retired_key_pose_id(double time_s, double window);

  // Reviewed = anything but "detected"; the "N of M reviewed" count.
  int reviewed_count() const;
  // The first key pose still to review after time_s (wrapping round to the start); nullopt when
  // everything is reviewed.
  std::optional<int> next_to_review(double after_time_s) const;
  // The times of the active (not rejected) key poses, ascending.
  std::vector<double> active_key_pose_times() const;

  // ---- beats: kept sorted by time ----
  const std::vector<Beat>& beats() const { return beats_; }
  const Beat* beat(int id) const;
  int beat_index(int id) const;
  int insert_beat(Beat beat);
  void insert_beats(std::vector<Beat> beats);  // as insert_key_poses
  std::optional<Beat> remove_beat(int id);
  template <typename Predicate>
  void remove_beats_if(Predicate drop) {
    std::erase_if(beats_, [&](const Beat& b) {
      if (!drop(b)) return false;
      beat_times_.erase(b.id);
      return true;
    });
  }
  bool set_beat_time(int id, double time_s);
  bool replace_beat(const Beat& beat);
  std::vector<double> beat_times() const;
  // Detected beats the master deleted: a re-run does not bring them back (times, motion clock).
  std::vector<double>& deleted_detected_beats() { return deleted_detected_beats_; }
  const std::vector<double>& deleted_detected_beats() const { return deleted_detected_beats_; }
  double beat_period_s = 0.0;  // t_rhythm of the detection (0 when unknown)

  // ---- free notes on the timeline ----
  const std::vector<TimelineNote>& notes() const { return notes_; }
  const TimelineNote* note(int id) const;
  int insert_note(TimelineNote note);
  void insert_notes(std::vector<TimelineNote> notes);  // as insert_key_poses
  std::optional<TimelineNote> remove_note(int id);
  bool set_note_text(int id, std::string text);

  // ---- the dance's structure ----
  StructureDecisions structure_decisions;     // the master's
  std::vector<StructurePrimitive> structure;  // derived: as last resolved, in time order

  // ---- everything else ----
  Provenance provenance;
  std::optional<ReferenceAnnotation> reference;
  double frame_rate = 0.0;      // motion frames per second (0 when unknown): frame numbers
  double motion_start_s = 0.0;  // time of motion frame 0
  double duration_s = 0.0;      // length of the motion (or music) for timeline strips

  // Nearest motion frame of a time (frame_rate must be > 0; else -1).
  int frame_of(double time_s) const;

  // Same content (the id counters, an implementation detail, are not compared).
  bool operator==(const AnnotationDocument& other) const;

private:
  std::vector<KeyPose> key_poses_;
  std::vector<Beat> beats_;
  std::vector<TimelineNote> notes_;
  std::vector<double> deleted_detected_beats_;
  std::vector<DeletedKeyPose> deleted_key_poses_;
  std::vector<std::pair<double, int>> retired_key_poses_;  // (time, id), ascending
  // id -> time of every item: with the items sorted by (time, id), finding an id is a binary
  // search and a duplicate id is one lookup, never a scan (reading N items was O(N^2)).
  std::unordered_map<int, double> key_pose_times_, beat_times_, note_times_;
  int next_key_pose_id_ = 1;
  int next_beat_id_ = 1;
  int next_note_id_ = 1;
};

// The segments between consecutive active key poses (docs/method.md), ascending.
struct Primitive {
  int index = 0;
  double start_s = 0.0;
  double end_s = 0.0;
  int from_key_pose_id = 0;
  int to_key_pose_id = 0;
};
std::vector<Primitive> motion_primitives(const AnnotationDocument& document);

// The rows of a resolved structure, and its structure string ("A A B A' C").
std::vector<StructurePrimitive> structure_primitives(const DanceStructure& structure);
std::string structure_text(const std::vector<StructurePrimitive>& primitives);

// The document as the "annotations" object of a session file, and back (everything but the
// provenance, which the session stores beside it). from_json throws std::invalid_argument naming
// the offending field ("key_poses[3].time_s: ..."); the session reader turns it into a FileError.
nlohmann::json annotation_to_json(const AnnotationDocument& document);
AnnotationDocument annotation_from_json(const nlohmann::json& j);
nlohmann::json provenance_to_json(const Provenance& provenance);
Provenance provenance_from_json(const nlohmann::json& j);

}  // namespace kp
