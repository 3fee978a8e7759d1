#pragma once
// The review model: an AnnotationDocument behind a list model, every edit an undo command on its
// own QUndoStack (annotation edits only; view settings keep a history of their own,
// docs/architecture.md). Timeline lanes, the gallery and tables read the document through this
// model and edit it only through these slots, so that every change is undoable and announced.
//
// One drag is one undo step: beginKeyPoseDrag(id), any number of dragKeyPose(id, t) (the
// document follows live, nothing is pushed), then endKeyPoseDrag() pushes one MoveKeyPose command
// from the time before the drag to the last one; cancelDrag() puts it back. Beats the same way.
#include <QAbstractListModel>
#include <QUndoStack>

#include "annotation/annotation_document.h"
#include "annotation/detection_merge.h"

namespace kp {
struct AnalysisResult;
}

namespace kp::ui {

class KeyPoseModel : public QAbstractListModel {
  Q_OBJECT
public:
  enum Role {
    IdRole = Qt::UserRole + 1,
    TimeRole,          // double, seconds (motion clock)
    StatusRole,        // int (kp::KeyPoseStatus)
    StatusKeyRole,     // QString "accepted", ...
    NoteRole,          // QString
    PartsRole,         // QStringList of candidate group keys
    DetectedTimeRole,  // double, or invalid QVariant for added ones
    FrameRole,         // int, -1 when the frame rate is unknown
  };

  explicit KeyPoseModel(QObject* parent = nullptr);

  // ---- QAbstractListModel: one row per key pose, in time order ----
  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QHash<int, QByteArray> roleNames() const override;
  int rowOfId(int id) const;  // -1 when absent
  int idAtRow(int row) const;

  // ---- the document ----
  const AnnotationDocument& document() const { return document_; }
  // Replaces everything (opening a session): resets the model and clears the undo history.
  void resetDocument(AnnotationDocument document);
  QUndoStack* undoStack() { return &undo_stack_; }

  // A new detection (open, threshold or offset change): derived, so it is applied over the
  // master's decisions by identity (detection_merge.h) and is never an undo step.
  MergeReport applyDetection(const AnalysisResult& result);
  // Throws the decisions away for this detection ("start over"): one undo step.
  MergeReport startOver(const AnalysisResult& result);
  // Loads or clears the reference annotation (undoable too: it changes the scores shown).
  void setReference(std::optional<ReferenceAnnotation> reference);

  // ---- counts and review order ----
  int keyPoseCount() const { return int(document_.key_poses().size()); }
  int reviewedCount() const { return document_.reviewed_count(); }
  // The next key pose still to review after afterTime_s (wrapping), or -1.
  int nextToReview(double afterTime_s) const;

  // ---- key pose edits (each one undo step; an unknown id does nothing and returns false) ----
  bool acceptKeyPose(int id);
  bool rejectKeyPose(int id);
  // Accept/reject and return the id of the next one to review (-1 when none): the A and R keys.
  int acceptAndNext(int id);
  int rejectAndNext(int id);
  bool moveKeyPose(int id, double time_s);  // a typed-in or nudged move
  int addKeyPose(double time_s);            // returns the new id (status "added")
  bool deleteKeyPose(int id);
  bool setKeyPoseNote(int id, const QString& note);

  bool beginKeyPoseDrag(int id);
  void dragKeyPose(double time_s);  // the key pose of the current drag follows
  void endKeyPoseDrag();            // pushes one command (none if it did not move)

  // ---- beat edits ----
  bool moveBeat(int id, double time_s);
  int addBeat(double time_s);
  bool deleteBeat(int id);
  bool beginBeatDrag(int id);
  void dragBeat(double time_s);
  void endBeatDrag();

  void cancelDrag();  // either kind: restores the time before the drag, pushes nothing
  bool dragging() const { return drag_.kind != DragKind::None; }

  // ---- free notes ----
  int addNote(double time_s, const QString& text);
  bool setNoteText(int id, const QString& text);
  bool deleteNote(int id);

  // ---- the dance's structure (annotation/structure_decisions.h) ----
  // The master's class decisions: one undo step (nothing when they are the same).
  void setStructureDecisions(StructureDecisions decisions, const QString& text);
  // The structure as shown, resolved from the detection and the decisions: derived, never an
  // undo step (ui/structure/structure_resolver.h keeps it current).
  void applyStructure(std::vector<StructurePrimitive> rows);

signals:
  void keyPoseChanged(int id);  // time, status or note of one key pose
  void keyPosesChanged();       // inserted, removed or reordered (also after any reset)
  void beatsChanged();
  void notesChanged();
  void referenceChanged();
  void reviewedCountChanged(int reviewed, int total);
  void documentReset();
  void structureDecisionsChanged();

public:
  // ---- used by the undo commands (ui/review/review_commands.*), not by views ----
  int commandInsertKeyPose(const KeyPose& key_pose);  // returns the id
  void commandRemoveKeyPose(int id);
  void commandReplaceKeyPose(const KeyPose& key_pose);
  int commandInsertBeat(const Beat& beat);
  void commandRemoveBeat(int id);
  void commandReplaceBeat(const Beat& beat);
  int commandInsertNote(const TimelineNote& note);
  void commandRemoveNote(int id);
  void commandSetNoteText(int id, const std::string& text);
  void commandSetDocument(const AnnotationDocument& document);  // whole-document swap
  void commandSetStructureDecisions(const StructureDecisions& decisions);

private:
  enum class DragKind { None, KeyPose, Beat };
  struct Drag {
    DragKind kind = DragKind::None;
    int id = 0;
    KeyPose key_pose_before;
    Beat beat_before;
  };
  void announceCounts();
  bool pushKeyPoseChange(int id, const KeyPose& after, const QString& text);
  bool pushBeatChange(const Beat& after, const QString& text);

  AnnotationDocument document_;
  QUndoStack undo_stack_;
  Drag drag_;
};

}  // namespace kp::ui
