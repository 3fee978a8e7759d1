#include "review/key_pose_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/analysis_result.h"
#include "review/review_commands.h"

namespace kp::ui {
namespace {

// The row `key_pose` takes among the others (itself excluded) in the document's time order.
int sorted_row(const AnnotationDocument& d, const KeyPose& key_pose) {
  int row = 0;
  for (const KeyPose& other : d.key_poses()) {
    if (other.id == key_pose.id) continue;
    if (other.time_s < key_pose.time_s ||
        (other.time_s == key_pose.time_s && other.id < key_pose.id))
      ++row;
  }
  return row;
}

// What a move does to a status: confirming a detection where the master put it.
KeyPoseStatus status_after_move(KeyPoseStatus status) {
  return status == KeyPoseStatus::Added ? KeyPoseStatus::Added : KeyPoseStatus::Moved;
}

}  // namespace

KeyPoseModel::KeyPoseModel(QObject* parent) : QAbstractListModel(parent) {}

// ---- list model ----

int KeyPoseModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : keyPoseCount();
}

QVariant KeyPoseModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() < 0 || index.row() >= keyPoseCount()) return {};
  const KeyPose& k = document_.key_poses()[index.row()];
  switch (role) {
    case Qt::DisplayRole:
      return tr("%1 s").arg(k.time_s, 0, 'f', 3);
    case Qt::ToolTipRole:
      return k.note.empty() ? QVariant() : QVariant(QString::fromStdString(k.note));
    case IdRole:
      return k.id;
    case TimeRole:
      return k.time_s;
    case StatusRole:
      return int(k.status);
    case StatusKeyRole:
      return QString::fromUtf8(key_pose_status_key(k.status).data());
    case NoteRole:
      return QString::fromStdString(k.note);
    case PartsRole: {
      QStringList parts;
      for (const std::string& p : k.parts) parts << QString::fromStdString(p);
      return parts;
    }
    case DetectedTimeRole:
      return k.detected_time_s ? QVariant(*k.detected_time_s) : QVariant();
    case FrameRole:
      return document_.frame_of(k.time_s);
    default:
      return {};
  }
}

QHash<int, QByteArray> KeyPoseModel::roleNames() const {
  QHash<int, QByteArray> names = QAbstractListModel::roleNames();
  names.insert({{IdRole, "id"},
                {TimeRole, "time"},
                {StatusRole, "status"},
                {StatusKeyRole, "statusKey"},
                {NoteRole, "note"},
                {PartsRole, "parts"},
                {DetectedTimeRole, "detectedTime"},
                {FrameRole, "frame"}});
  return names;
}

int KeyPoseModel::rowOfId(int id) const {
  return document_.key_pose_index(id);
}

int KeyPoseModel::idAtRow(int row) const {
  return row >= 0 && row < keyPoseCount() ? document_.key_poses()[row].id : -1;
}

// ---- document ----

void KeyPoseModel::resetDocument(AnnotationDocument document) {
  cancelDrag();
  undo_stack_.clear();
  commandSetDocument(document);
  emit documentReset();
}

MergeReport KeyPoseModel::applyDetection(const AnalysisResult& result) {
  cancelDrag();
  AnnotationDocument after = document_;
  const MergeReport report = merge_detection(after, result, MergePolicy::KeepDecisions);
  // Derived: the decisions are untouched, so this is neither an edit nor an undo step. The
  // undo commands keep working across it because they address key poses by id, and the merge
  // keeps the ids of the decisions and of every detection it finds again.
  if (after != document_) commandSetDocument(after);
  return report;
}

MergeReport KeyPoseModel::startOver(const AnalysisResult& result) {
  cancelDrag();
  AnnotationDocument after = document_;
  const MergeReport report = merge_detection(after, result, MergePolicy::Overwrite);
  // The master asked to throw their decisions away: that is an edit, and undoable.
  undo_stack_.push(new DocumentSwapCommand(this, document_, std::move(after),
                                           tr("Replace key poses with new detection")));
  return report;
}

void KeyPoseModel::setReference(std::optional<ReferenceAnnotation> reference) {
  const QString text =
      reference ? tr("Load reference annotation") : tr("Remove reference annotation");
  AnnotationDocument after = document_;
  after.reference = std::move(reference);
  undo_stack_.push(new DocumentSwapCommand(this, document_, std::move(after), text));
}

int KeyPoseModel::nextToReview(double afterTime_s) const {
  return document_.next_to_review(afterTime_s).value_or(-1);
}

// ---- key pose edits ----

bool KeyPoseModel::pushKeyPoseChange(int id, const KeyPose& after, const QString& text) {
  const KeyPose* before = document_.key_pose(id);
  if (!before) return false;
  if (*before != after) undo_stack_.push(new ReplaceKeyPoseCommand(this, *before, after, text));
  return true;
}

bool KeyPoseModel::acceptKeyPose(int id) {
  const KeyPose* k = document_.key_pose(id);
  if (!k) return false;
  KeyPose after = *k;
  // Moved and added ones are already confirmed where they are.
  if (k->status == KeyPoseStatus::Detected || k->status == KeyPoseStatus::Rejected)
    after.status = KeyPoseStatus::Accepted;
  return pushKeyPoseChange(id, after, tr("Accept key pose"));
}

bool KeyPoseModel::rejectKeyPose(int id) {
  const KeyPose* k = document_.key_pose(id);
  if (!k) return false;
  KeyPose after = *k;
  after.status = KeyPoseStatus::Rejected;
  return pushKeyPoseChange(id, after, tr("Reject key pose"));
}

int KeyPoseModel::acceptAndNext(int id) {
  const KeyPose* k = document_.key_pose(id);
  if (!k) return nextToReview(-1e300);
  const double t = k->time_s;
  acceptKeyPose(id);
  return nextToReview(t);
}

int KeyPoseModel::rejectAndNext(int id) {
  const KeyPose* k = document_.key_pose(id);
  if (!k) return nextToReview(-1e300);
  const double t = k->time_s;
  rejectKeyPose(id);
  return nextToReview(t);
}

bool KeyPoseModel::moveKeyPose(int id, double time_s) {
  const KeyPose* k = document_.key_pose(id);
  if (!k || !std::isfinite(time_s)) return false;
  if (k->time_s == time_s) return true;
  KeyPose after = *k;
  after.time_s = time_s;
  after.status = status_after_move(k->status);
  return pushKeyPoseChange(id, after, tr("Move key pose"));
}

int KeyPoseModel::addKeyPose(double time_s) {
  if (!std::isfinite(time_s)) return -1;
  KeyPose k;
  k.time_s = time_s;
  k.status = KeyPoseStatus::Added;
  auto* command = new KeyPoseExistenceCommand(this, k, true, tr("Add key pose"));
  undo_stack_.push(command);  // redo() runs now and assigns the id
  return command->id();
}

bool KeyPoseModel::deleteKeyPose(int id) {
  const KeyPose* k = document_.key_pose(id);
  if (!k) return false;
  if (drag_.kind == DragKind::KeyPose && drag_.id == id) cancelDrag();
  undo_stack_.push(new KeyPoseExistenceCommand(this, *k, false, tr("Delete key pose")));
  return true;
}

bool KeyPoseModel::setKeyPoseNote(int id, const QString& note) {
  const KeyPose* k = document_.key_pose(id);
  if (!k) return false;
  KeyPose after = *k;
  after.note = note.toStdString();
  return pushKeyPoseChange(id, after, tr("Edit key pose note"));
}

// ---- drags ----

bool KeyPoseModel::beginKeyPoseDrag(int id) {
  const KeyPose* k = document_.key_pose(id);
  if (!k) return false;
  cancelDrag();
  drag_ = {DragKind::KeyPose, id, *k, {}};
  return true;
}

void KeyPoseModel::dragKeyPose(double time_s) {
  if (drag_.kind != DragKind::KeyPose || !std::isfinite(time_s)) return;
  const KeyPose* k = document_.key_pose(drag_.id);
  if (!k) return;
  KeyPose live = *k;
  live.time_s = time_s;
  commandReplaceKeyPose(live);
}

void KeyPoseModel::endKeyPoseDrag() {
  if (drag_.kind != DragKind::KeyPose) return;
  const Drag drag = drag_;
  drag_ = {};
  const KeyPose* k = document_.key_pose(drag.id);
  if (!k) return;
  const double final_time = k->time_s;
  commandReplaceKeyPose(drag.key_pose_before);  // the command starts from the state before
  if (final_time == drag.key_pose_before.time_s) return;
  KeyPose after = drag.key_pose_before;
  after.time_s = final_time;
  after.status = status_after_move(after.status);
  pushKeyPoseChange(drag.id, after, tr("Move key pose"));
}

bool KeyPoseModel::beginBeatDrag(int id) {
  const Beat* b = document_.beat(id);
  if (!b) return false;
  cancelDrag();
  drag_ = {DragKind::Beat, id, {}, *b};
  return true;
}

void KeyPoseModel::dragBeat(double time_s) {
  if (drag_.kind != DragKind::Beat || !std::isfinite(time_s)) return;
  const Beat* b = document_.beat(drag_.id);
  if (!b) return;
  Beat live = *b;
  live.time_s = time_s;
  commandReplaceBeat(live);
}

void KeyPoseModel::endBeatDrag() {
  if (drag_.kind != DragKind::Beat) return;
  const Drag drag = drag_;
  drag_ = {};
  const Beat* b = document_.beat(drag.id);
  if (!b) return;
  const double final_time = b->time_s;
  commandReplaceBeat(drag.beat_before);
  if (final_time == drag.beat_before.time_s) return;
  Beat after = drag.beat_before;
  after.time_s = final_time;
  after.edited = true;
  pushBeatChange(after, tr("Move beat"));
}

void KeyPoseModel::cancelDrag() {
  const Drag drag = drag_;
  drag_ = {};
  if (drag.kind == DragKind::KeyPose && document_.key_pose(drag.id))
    commandReplaceKeyPose(drag.key_pose_before);
  if (drag.kind == DragKind::Beat && document_.beat(drag.id)) commandReplaceBeat(drag.beat_before);
}

// ---- beats ----

bool KeyPoseModel::pushBeatChange(const Beat& after, const QString& text) {
  const Beat* before = document_.beat(after.id);
  if (!before) return false;
  if (*before != after) undo_stack_.push(new ReplaceBeatCommand(this, *before, after, text));
  return true;
}

bool KeyPoseModel::moveBeat(int id, double time_s) {
  const Beat* b = document_.beat(id);
  if (!b || !std::isfinite(time_s)) return false;
  Beat after = *b;
  after.time_s = time_s;
  after.edited = true;
  return pushBeatChange(after, tr("Move beat"));
}

int KeyPoseModel::addBeat(double time_s) {
  if (!std::isfinite(time_s)) return -1;
  Beat b;
  b.time_s = time_s;
  b.edited = true;
  auto* command = new BeatExistenceCommand(this, b, true, tr("Add beat"));
  undo_stack_.push(command);
  return command->id();
}

bool KeyPoseModel::deleteBeat(int id) {
  const Beat* b = document_.beat(id);
  if (!b) return false;
  if (drag_.kind == DragKind::Beat && drag_.id == id) cancelDrag();
  undo_stack_.push(new BeatExistenceCommand(this, *b, false, tr("Delete beat")));
  return true;
}

// ---- notes ----

int KeyPoseModel::addNote(double time_s, const QString& text) {
  if (!std::isfinite(time_s)) return -1;
  auto* command =
      new NoteExistenceCommand(this, {0, time_s, text.toStdString()}, true, tr("Add note"));
  undo_stack_.push(command);
  return command->id();
}

bool KeyPoseModel::setNoteText(int id, const QString& text) {
  const TimelineNote* n = document_.note(id);
  if (!n) return false;
  if (n->text != text.toStdString())
    undo_stack_.push(new NoteTextCommand(this, id, n->text, text.toStdString(), tr("Edit note")));
  return true;
}

bool KeyPoseModel::deleteNote(int id) {
  const TimelineNote* n = document_.note(id);
  if (!n) return false;
  undo_stack_.push(new NoteExistenceCommand(this, *n, false, tr("Delete note")));
  return true;
}

// ---- primitive edits, called by the commands ----

void KeyPoseModel::announceCounts() {
  emit reviewedCountChanged(reviewedCount(), keyPoseCount());
}

int KeyPoseModel::commandInsertKeyPose(const KeyPose& key_pose) {
  // Undoing the deletion of a detected key pose: its tombstone goes with it.
  if (key_pose.id != 0) document_.remove_deleted_key_pose(key_pose.id);
  if (key_pose.id != 0 && document_.key_pose(key_pose.id)) {
    commandReplaceKeyPose(key_pose);
    return key_pose.id;
  }
  // A fresh id is larger than every id in use, so it sorts last among equal times.
  KeyPose placed = key_pose;
  if (placed.id == 0) placed.id = std::numeric_limits<int>::max();
  const int row = sorted_row(document_, placed);
  beginInsertRows({}, row, row);
  const int id = document_.insert_key_pose(key_pose);
  endInsertRows();
  emit keyPosesChanged();
  announceCounts();
  return id;
}

void KeyPoseModel::commandRemoveKeyPose(int id) {
  const int row = document_.key_pose_index(id);
  if (row < 0) return;
  beginRemoveRows({}, row, row);
  const std::optional<KeyPose> removed = document_.remove_key_pose(id);
  // A detected key pose the master deleted leaves a tombstone, so that no re-run, reopen or
  // recovery brings it back (annotation/detection_merge.h).
  if (removed && removed->detected_time_s)
    document_.add_deleted_key_pose({removed->id, *removed->detected_time_s, removed->parts});
  endRemoveRows();
  emit keyPosesChanged();
  announceCounts();
}

void KeyPoseModel::commandReplaceKeyPose(const KeyPose& key_pose) {
  const int row = document_.key_pose_index(key_pose.id);
  // A re-run may have dropped a detected key pose that an undo or redo now brings back as the
  // master had it: restore it.
  if (row < 0) {
    if (key_pose.id > 0 && key_pose.reviewed()) commandInsertKeyPose(key_pose);
    return;
  }
  const int new_row = sorted_row(document_, key_pose);
  const bool moves = new_row != row;
  if (moves) beginMoveRows({}, row, row, {}, new_row > row ? new_row + 1 : new_row);
  document_.replace_key_pose(key_pose);
  if (moves) {
    endMoveRows();
    emit keyPosesChanged();
  }
  const QModelIndex changed = index(new_row);
  emit dataChanged(changed, changed);
  emit keyPoseChanged(key_pose.id);
  announceCounts();
}

int KeyPoseModel::commandInsertBeat(const Beat& beat) {
  const int id = document_.insert_beat(beat);
  // Undoing the deletion of a detected beat: it is no longer "deleted by the master".
  if (beat.detected_time_s) {
    auto& deleted = document_.deleted_detected_beats();
    const auto it = std::find(deleted.begin(), deleted.end(), *beat.detected_time_s);
    if (it != deleted.end()) deleted.erase(it);
  }
  emit beatsChanged();
  return id;
}

void KeyPoseModel::commandRemoveBeat(int id) {
  const std::optional<Beat> removed = document_.remove_beat(id);
  if (!removed) return;
  // A detected beat the master deleted must not come back when detection re-runs.
  if (removed->detected_time_s)
    document_.deleted_detected_beats().push_back(*removed->detected_time_s);
  emit beatsChanged();
}

void KeyPoseModel::commandReplaceBeat(const Beat& beat) {
  if (document_.replace_beat(beat)) emit beatsChanged();
}

int KeyPoseModel::commandInsertNote(const TimelineNote& note) {
  const int id = document_.insert_note(note);
  emit notesChanged();
  return id;
}

void KeyPoseModel::commandRemoveNote(int id) {
  if (document_.remove_note(id)) emit notesChanged();
}

void KeyPoseModel::commandSetNoteText(int id, const std::string& text) {
  if (document_.set_note_text(id, text)) emit notesChanged();
}

void KeyPoseModel::setStructureDecisions(StructureDecisions decisions, const QString& text) {
  if (decisions == document_.structure_decisions) return;
  undo_stack_.push(new StructureDecisionsCommand(this, document_.structure_decisions,
                                                 std::move(decisions), text));
}

void KeyPoseModel::applyStructure(std::vector<StructurePrimitive> rows) {
  document_.structure = std::move(rows);
}

void KeyPoseModel::commandSetStructureDecisions(const StructureDecisions& decisions) {
  document_.structure_decisions = decisions;
  emit structureDecisionsChanged();
}

void KeyPoseModel::commandSetDocument(const AnnotationDocument& document) {
  const bool reference_changed = document.reference != document_.reference;
  const bool decisions_changed = document.structure_decisions != document_.structure_decisions;
  beginResetModel();
  document_ = document;
  endResetModel();
  emit keyPosesChanged();
  emit beatsChanged();
  emit notesChanged();
  if (reference_changed) emit referenceChanged();
  if (decisions_changed) emit structureDecisionsChanged();
  announceCounts();
}

}  // namespace kp::ui
