#include "annotation/annotation_document.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace kp {
namespace {

constexpr std::array<std::string_view, kKeyPoseStatusCount> kStatusKeys = {
    "detected", "accepted", "moved", "rejected", "added"};

// Items sorted by time, ties by id, so that the order never depends on insertion history.
template <typename T>
bool earlier(const T& a, const T& b) {
  return a.time_s < b.time_s || (a.time_s == b.time_s && a.id < b.id);
}

template <typename T>
int index_of(const std::vector<T>& items, int id) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].id == id) return int(i);
  return -1;
}

template <typename T>
void insert_sorted(std::vector<T>& items, T item) {
  items.insert(std::upper_bound(items.begin(), items.end(), item, earlier<T>), std::move(item));
}

// Moves items[index] to its sorted place after its time changed.
template <typename T>
void resort(std::vector<T>& items, int index) {
  T item = std::move(items[index]);
  items.erase(items.begin() + index);
  insert_sorted(items, std::move(item));
}

template <typename T>
std::optional<T> remove_by_id(std::vector<T>& items, int id) {
  const int i = index_of(items, id);
  if (i < 0) return std::nullopt;
  T item = std::move(items[i]);
  items.erase(items.begin() + i);
  return item;
}

void check_time(double t) {
  if (!std::isfinite(t)) throw std::invalid_argument("time is not a finite number");
}

}  // namespace

std::string_view key_pose_status_key(KeyPoseStatus status) { return kStatusKeys[int(status)]; }

std::optional<KeyPoseStatus> key_pose_status_from_key(std::string_view key) {
  for (int i = 0; i < kKeyPoseStatusCount; ++i)
    if (kStatusKeys[i] == key) return KeyPoseStatus(i);
  return std::nullopt;
}

int AnnotationDocument::take_id(int requested, int& next_id) {
  if (requested < 0) throw std::invalid_argument("negative id");
  if (requested == 0) return next_id++;
  next_id = std::max(next_id, requested + 1);
  return requested;
}

// ---- key poses ----

const KeyPose* AnnotationDocument::key_pose(int id) const {
  const int i = key_pose_index(id);
  return i < 0 ? nullptr : &key_poses_[i];
}

int AnnotationDocument::key_pose_index(int id) const { return index_of(key_poses_, id); }

int AnnotationDocument::insert_key_pose(KeyPose key_pose) {
  check_time(key_pose.time_s);
  if (key_pose.id != 0 && key_pose_index(key_pose.id) >= 0)
    throw std::invalid_argument("key pose id " + std::to_string(key_pose.id) + " already exists");
  key_pose.id = take_id(key_pose.id, next_key_pose_id_);
  const int id = key_pose.id;
  insert_sorted(key_poses_, std::move(key_pose));
  return id;
}

std::optional<KeyPose> AnnotationDocument::remove_key_pose(int id) {
  return remove_by_id(key_poses_, id);
}

bool AnnotationDocument::set_key_pose_time(int id, double time_s) {
  check_time(time_s);
  const int i = key_pose_index(id);
  if (i < 0) return false;
  key_poses_[i].time_s = time_s;
  resort(key_poses_, i);
  return true;
}

bool AnnotationDocument::set_key_pose_status(int id, KeyPoseStatus status) {
  const int i = key_pose_index(id);
  if (i < 0) return false;
  key_poses_[i].status = status;
  return true;
}

bool AnnotationDocument::set_key_pose_note(int id, std::string note) {
  const int i = key_pose_index(id);
  if (i < 0) return false;
  key_poses_[i].note = std::move(note);
  return true;
}

bool AnnotationDocument::replace_key_pose(const KeyPose& key_pose) {
  check_time(key_pose.time_s);
  const int i = key_pose_index(key_pose.id);
  if (i < 0) return false;
  key_poses_[i] = key_pose;
  resort(key_poses_, i);
  return true;
}

int AnnotationDocument::reviewed_count() const {
  return int(std::count_if(key_poses_.begin(), key_poses_.end(),
                           [](const KeyPose& k) { return k.reviewed(); }));
}

std::optional<int> AnnotationDocument::next_to_review(double after_time_s) const {
  for (const KeyPose& k : key_poses_)
    if (!k.reviewed() && k.time_s > after_time_s) return k.id;
  for (const KeyPose& k : key_poses_)  // wrap round to the start
    if (!k.reviewed()) return k.id;
  return std::nullopt;
}

std::vector<double> AnnotationDocument::active_key_pose_times() const {
  std::vector<double> times;
  for (const KeyPose& k : key_poses_)
    if (k.active()) times.push_back(k.time_s);
  return times;
}

// ---- beats ----

const Beat* AnnotationDocument::beat(int id) const {
  const int i = beat_index(id);
  return i < 0 ? nullptr : &beats_[i];
}

int AnnotationDocument::beat_index(int id) const { return index_of(beats_, id); }

int AnnotationDocument::insert_beat(Beat beat) {
  check_time(beat.time_s);
  if (beat.id != 0 && beat_index(beat.id) >= 0)
    throw std::invalid_argument("beat id " + std::to_string(beat.id) + " already exists");
  beat.id = take_id(beat.id, next_beat_id_);
  const int id = beat.id;
  insert_sorted(beats_, std::move(beat));
  return id;
}

std::optional<Beat> AnnotationDocument::remove_beat(int id) { return remove_by_id(beats_, id); }

bool AnnotationDocument::set_beat_time(int id, double time_s) {
  check_time(time_s);
  const int i = beat_index(id);
  if (i < 0) return false;
  beats_[i].time_s = time_s;
  resort(beats_, i);
  return true;
}

bool AnnotationDocument::replace_beat(const Beat& beat) {
  check_time(beat.time_s);
  const int i = beat_index(beat.id);
  if (i < 0) return false;
  beats_[i] = beat;
  resort(beats_, i);
  return true;
}

std::vector<double> AnnotationDocument::beat_times() const {
  std::vector<double> times;
  times.reserve(beats_.size());
  for (const Beat& b : beats_) times.push_back(b.time_s);
  return times;
}

// ---- notes ----

const TimelineNote* AnnotationDocument::note(int id) const {
  const int i = index_of(notes_, id);
  return i < 0 ? nullptr : &notes_[i];
}

int AnnotationDocument::insert_note(TimelineNote note) {
  check_time(note.time_s);
  if (note.id != 0 && index_of(notes_, note.id) >= 0)
    throw std::invalid_argument("note id " + std::to_string(note.id) + " already exists");
  note.id = take_id(note.id, next_note_id_);
  const int id = note.id;
  insert_sorted(notes_, std::move(note));
  return id;
}

std::optional<TimelineNote> AnnotationDocument::remove_note(int id) {
  return remove_by_id(notes_, id);
}

bool AnnotationDocument::set_note_text(int id, std::string text) {
  const int i = index_of(notes_, id);
  if (i < 0) return false;
  notes_[i].text = std::move(text);
  return true;
}

bool AnnotationDocument::operator==(const AnnotationDocument& o) const {
  return key_poses_ == o.key_poses_ && beats_ == o.beats_ && notes_ == o.notes_ &&
         deleted_detected_beats_ == o.deleted_detected_beats_ && beat_period_s == o.beat_period_s &&
         provenance == o.provenance && reference == o.reference && frame_rate == o.frame_rate &&
         motion_start_s == o.motion_start_s && duration_s == o.duration_s;
}

int AnnotationDocument::frame_of(double time_s) const {
  if (!(frame_rate > 0)) return -1;
  return int(std::lround((time_s - motion_start_s) * frame_rate));
}

std::vector<Primitive> motion_primitives(const AnnotationDocument& document) {
  std::vector<Primitive> primitives;
  const KeyPose* previous = nullptr;
  for (const KeyPose& k : document.key_poses()) {
    if (!k.active()) continue;
    if (previous && k.time_s > previous->time_s)
      primitives.push_back({int(primitives.size()), previous->time_s, k.time_s, previous->id, k.id});
    previous = &k;
  }
  return primitives;
}

}  // namespace kp
