#pragma once
// The undo commands of the review model. Each stores the full before and after state of the one
// item it changes (a key pose, a beat, a note) or of the whole document (a detection re-run), so
// that undo and redo restore exactly, ids included.
#include <QUndoCommand>

#include "annotation/annotation_document.h"

namespace kp::ui {

class KeyPoseModel;

// Any change to one item (accept, reject, move, note; a beat moved): before and after share the
// id. T is KeyPose or Beat.
template <typename T>
class ReplaceCommand : public QUndoCommand {
public:
  ReplaceCommand(KeyPoseModel* model, T before, T after, const QString& text);
  void undo() override;
  void redo() override;

private:
  KeyPoseModel* model_;
  T before_, after_;
};

// Adding (insert = true) or deleting (insert = false) one item. The first redo of an add assigns
// the id; later redos reuse it. T is KeyPose, Beat or TimelineNote.
template <typename T>
class ExistenceCommand : public QUndoCommand {
public:
  ExistenceCommand(KeyPoseModel* model, T item, bool insert, const QString& text);
  void undo() override;
  void redo() override;
  int id() const { return item_.id; }

private:
  void apply(bool insert);
  KeyPoseModel* model_;
  T item_;
  bool insert_;
};

using ReplaceKeyPoseCommand = ReplaceCommand<KeyPose>;
using ReplaceBeatCommand = ReplaceCommand<Beat>;
using KeyPoseExistenceCommand = ExistenceCommand<KeyPose>;
using BeatExistenceCommand = ExistenceCommand<Beat>;
using NoteExistenceCommand = ExistenceCommand<TimelineNote>;

class NoteTextCommand : public QUndoCommand {
public:
  NoteTextCommand(KeyPoseModel* model, int id, std::string before, std::string after,
                  const QString& text);
  void undo() override;
  void redo() override;

private:
  KeyPoseModel* model_;
  int id_;
  std::string before_, after_;
};

// A whole-document change (re-running detection, loading a reference).
class DocumentSwapCommand : public QUndoCommand {
public:
  DocumentSwapCommand(KeyPoseModel* model, AnnotationDocument before, AnnotationDocument after,
                      const QString& text);
  void undo() override;
  void redo() override;

private:
  KeyPoseModel* model_;
  AnnotationDocument before_, after_;
};

// The master's structure decisions (merge, split, move, name): only they change, so a detection
// applied since is not undone with them.
class StructureDecisionsCommand : public QUndoCommand {
public:
  StructureDecisionsCommand(KeyPoseModel* model, StructureDecisions before,
                            StructureDecisions after, const QString& text);
  void undo() override;
  void redo() override;

private:
  KeyPoseModel* model_;
  StructureDecisions before_, after_;
};

}  // namespace kp::ui
