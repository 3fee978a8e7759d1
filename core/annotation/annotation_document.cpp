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

using TimeIndex = std::unordered_map<int, double>;

// The item's place: a binary search for (its time, id) among the sorted items.
template <typename T>
int index_of(const std::vector<T>& items, const TimeIndex& times, int id) {
  const auto t = times.find(id);
  if (t == times.end()) return -1;
  T probe;
  probe.id = id;
  probe.time_s = t->second;
  const auto it = std::lower_bound(items.begin(), items.end(), probe, earlier<T>);
  return it != items.end() && it->id == id ? int(it - items.begin()) : -1;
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
std::optional<T> remove_by_id(std::vector<T>& items, TimeIndex& times, int id) {
  const int i = index_of(items, times, id);
  if (i < 0) return std::nullopt;
  T item = std::move(items[i]);
  items.erase(items.begin() + i);
  times.erase(id);
  return item;
}

void check_time(double t) {
  if (!std::isfinite(t)) throw std::invalid_argument("time is not a finite number");
}

template <typename T>
const T* find_by_id(const std::vector<T>& items, const TimeIndex& times, int id) {
  const int i = index_of(items, times, id);
  return i < 0 ? nullptr : &items[i];
}

// Checks an item for insertion and gives it its id (a fresh one for id 0); ids are never
// reused, so the counter only grows. `what` names the kind of item in the error for a duplicate.
template <typename T>
void admit(T& item, const TimeIndex& times, int& next_id, const char* what) {
  check_time(item.time_s);
  if (item.id < 0) throw std::invalid_argument("negative id");
  if (item.id != 0 && times.count(item.id))
    throw std::invalid_argument(std::string(what) + " id " + std::to_string(item.id) +
                                " already exists");
  if (item.id == 0)
    item.id = next_id++;
  else
    next_id = std::max(next_id, item.id + 1);
}

template <typename T>
int insert_with_id(std::vector<T>& items, TimeIndex& times, T item, int& next_id,
                   const char* what) {
  admit(item, times, next_id, what);
  const int id = item.id;
  times.emplace(id, item.time_s);
  insert_sorted(items, std::move(item));
  return id;
}

// Many at once: each admitted as by insert_with_id (into a copy of the index and counter, so a
// failure changes nothing), then one sort and one merge with the items already there.
template <typename T>
void insert_many(std::vector<T>& items, TimeIndex& times, std::vector<T> added, int& next_id,
                 const char* what) {
  TimeIndex new_times = times;
  int new_next = next_id;
  new_times.reserve(times.size() + added.size());
  for (T& item : added) {
    admit(item, new_times, new_next, what);
    new_times.emplace(item.id, item.time_s);
  }
  std::sort(added.begin(), added.end(), earlier<T>);
  const std::size_t old_size = items.size();
  items.insert(items.end(), std::make_move_iterator(added.begin()),
               std::make_move_iterator(added.end()));
  std::inplace_merge(items.begin(), items.begin() + long(old_size), items.end(), earlier<T>);
  times = std::move(new_times);
  next_id = new_next;
}

template <typename T>
bool set_time(std::vector<T>& items, TimeIndex& times, int id, double time_s) {
  check_time(time_s);
  const int i = index_of(items, times, id);
  if (i < 0) return false;
  items[i].time_s = time_s;
  times[id] = time_s;
  resort(items, i);
  return true;
}

template <typename T>
bool replace_item(std::vector<T>& items, TimeIndex& times, const T& item) {
  check_time(item.time_s);
  const int i = index_of(items, times, item.id);
  if (i < 0) return false;
  items[i] = item;
  times[item.id] = item.time_s;
  resort(items, i);
  return true;
}

}  // namespace

std::string_view key_pose_status_key(KeyPoseStatus status) {
  return kStatusKeys[int(status)];
}

std::optional<KeyPoseStatus> key_pose_status_from_key(std::string_view key) {
  for (int i = 0; i < kKeyPoseStatusCount; ++i)
    if (kStatusKeys[i] == key) return KeyPoseStatus(i);
  return std::nullopt;
}

// ---- key poses ----

const KeyPose* AnnotationDocument::key_pose(int id) const {
  return find_by_id(key_poses_, key_pose_times_, id);
}

int AnnotationDocument::key_pose_index(int id) const {
  return index_of(key_poses_, key_pose_times_, id);
}

int AnnotationDocument::insert_key_pose(KeyPose key_pose) {
  return insert_with_id(key_poses_, key_pose_times_, std::move(key_pose), next_key_pose_id_,
                        "key pose");
}

void AnnotationDocument::insert_key_poses(std::vector<KeyPose> key_poses) {
  insert_many(key_poses_, key_pose_times_, std::move(key_poses), next_key_pose_id_, "key pose");
}

std::optional<KeyPose> AnnotationDocument::remove_key_pose(int id) {
  return remove_by_id(key_poses_, key_pose_times_, id);
}

bool AnnotationDocument::set_key_pose_time(int id, double time_s) {
  return set_time(key_poses_, key_pose_times_, id, time_s);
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
  return replace_item(key_poses_, key_pose_times_, key_pose);
}

void AnnotationDocument::add_deleted_key_pose(DeletedKeyPose tombstone) {
  check_time(tombstone.time_s);
  next_key_pose_id_ = std::max(next_key_pose_id_, tombstone.id + 1);
  const auto at = std::upper_bound(
      deleted_key_poses_.begin(), deleted_key_poses_.end(), tombstone,
      [](const DeletedKeyPose& a, const DeletedKeyPose& b) { return a.time_s < b.time_s; });
  deleted_key_poses_.insert(at, std::move(tombstone));
}

void AnnotationDocument::retire_detected_key_pose(int id, double time_s) {
  // Enough for any threshold's worth of dropped detections; the oldest times go first.
  constexpr std::size_t kMostRetired = 100000;
  if (retired_key_poses_.size() >= kMostRetired)
    retired_key_poses_.erase(retired_key_poses_.begin());
  const std::pair<double, int> entry{time_s, id};
  retired_key_poses_.insert(
      std::upper_bound(retired_key_poses_.begin(), retired_key_poses_.end(), entry), entry);
}

int AnnotationDocument::take_retired_key_pose_id(double time_s, double window) {
  auto best = retired_key_poses_.end();
  const auto first = std::lower_bound(retired_key_poses_.begin(), retired_key_poses_.end(),
                                      std::pair{time_s - window, 0});
  for (auto it = first; it != retired_key_poses_.end() && it->first <= time_s + window; ++it) {
    // Not one in use again (a key pose given that id since) or a tombstone's.
    if (key_pose_times_.count(it->second) ||
        std::any_of(deleted_key_poses_.begin(), deleted_key_poses_.end(),
                    [&](const DeletedKeyPose& t) { return t.id == it->second; }))
      continue;
    if (best == retired_key_poses_.end() ||
        std::abs(it->first - time_s) < std::abs(best->first - time_s))
      best = it;
  }
  if (best == retired_key_poses_.end()) return 0;
  const int id = best->second;
  retired_key_poses_.erase(best);
  return id;
}

bool AnnotationDocument::remove_deleted_key_pose(int id) {
  return std::erase_if(deleted_key_poses_, [id](const DeletedKeyPose& t) { return t.id == id; }) >
         0;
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
  return find_by_id(beats_, beat_times_, id);
}

int AnnotationDocument::beat_index(int id) const {
  return index_of(beats_, beat_times_, id);
}

int AnnotationDocument::insert_beat(Beat beat) {
  return insert_with_id(beats_, beat_times_, std::move(beat), next_beat_id_, "beat");
}

void AnnotationDocument::insert_beats(std::vector<Beat> beats) {
  insert_many(beats_, beat_times_, std::move(beats), next_beat_id_, "beat");
}

std::optional<Beat> AnnotationDocument::remove_beat(int id) {
  return remove_by_id(beats_, beat_times_, id);
}

bool AnnotationDocument::set_beat_time(int id, double time_s) {
  return set_time(beats_, beat_times_, id, time_s);
}

bool AnnotationDocument::replace_beat(const Beat& beat) {
  return replace_item(beats_, beat_times_, beat);
}

std::vector<double> AnnotationDocument::beat_times() const {
  std::vector<double> times;
  times.reserve(beats_.size());
  for (const Beat& b : beats_) times.push_back(b.time_s);
  return times;
}

// ---- notes ----

const TimelineNote* AnnotationDocument::note(int id) const {
  return find_by_id(notes_, note_times_, id);
}

int AnnotationDocument::insert_note(TimelineNote note) {
  return insert_with_id(notes_, note_times_, std::move(note), next_note_id_, "note");
}

void AnnotationDocument::insert_notes(std::vector<TimelineNote> notes) {
  insert_many(notes_, note_times_, std::move(notes), next_note_id_, "note");
}

std::optional<TimelineNote> AnnotationDocument::remove_note(int id) {
  return remove_by_id(notes_, note_times_, id);
}

bool AnnotationDocument::set_note_text(int id, std::string text) {
  const int i = index_of(notes_, note_times_, id);
  if (i < 0) return false;
  notes_[i].text = std::move(text);
  return true;
}

bool AnnotationDocument::operator==(const AnnotationDocument& o) const {
  return key_poses_ == o.key_poses_ && beats_ == o.beats_ && notes_ == o.notes_ &&
         deleted_detected_beats_ == o.deleted_detected_beats_ &&
         deleted_key_poses_ == o.deleted_key_poses_ && beat_period_s == o.beat_period_s &&
         provenance == o.provenance && reference == o.reference && frame_rate == o.frame_rate &&
         motion_start_s == o.motion_start_s && duration_s == o.duration_s &&
         structure_decisions == o.structure_decisions && structure == o.structure;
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
      primitives.push_back(
          {int(primitives.size()), previous->time_s, k.time_s, previous->id, k.id});
    previous = &k;
  }
  return primitives;
}

std::vector<StructurePrimitive> structure_primitives(const DanceStructure& structure) {
  std::vector<StructurePrimitive> rows;
  rows.reserve(structure.occurrences.size());
  for (const PrimitiveOccurrence& o : structure.occurrences) {
    const PrimitiveClass& c = structure.classes[std::size_t(o.class_index)];
    rows.push_back({o.start_s, o.end_s, c.label, c.name, o.mirrored, c.decision_id > 0});
  }
  return rows;
}

std::string structure_text(const std::vector<StructurePrimitive>& primitives) {
  std::string text;
  for (const StructurePrimitive& p : primitives) {
    if (!text.empty()) text += ' ';
    text += p.label;
    if (p.mirrored) text += '\'';
  }
  return text;
}

}  // namespace kp
