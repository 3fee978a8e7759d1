#pragma once
// The undo commands of the review model. Each stores the full before and after state of the one
// item it changes (a key pose, a beat, a note) or of the whole document (a detection re-run), so
// that undo and redo restore exactly, ids included.
#include <QUndoCommand>

#include "annotation/annotation_document.h"

namespace kp::ui {

class KeyPoseModel;

// Any change to one key pose (accept, reject, move, note): before and after share the id.
class ReplaceKeyPoseCommand : public QUndoCommand {
public:
  ReplaceKeyPoseCommand(KeyPoseModel* model, KeyPose before, KeyPose after, const QString& text);
  void undo() override;
  void redo() override;

private:
  KeyPoseModel* model_;
  KeyPose before_, after_;
};

// Adding (insert = true) or deleting (insert = false) one key pose. The first redo of an add
// assigns the id; later redos reuse it.
class KeyPoseExistenceCommand : public QUndoCommand {
public:
  KeyPoseExistenceCommand(KeyPoseModel* model, KeyPose key_pose, bool insert, const QString& text);
  void undo() override;
  void redo() override;
  int id() const { return key_pose_.id; }

private:
  void apply(bool insert);
  KeyPoseModel* model_;
  KeyPose key_pose_;
  bool insert_;
};

class ReplaceBeatCommand : public QUndoCommand {
public:
  ReplaceBeatCommand(KeyPoseModel* model, Beat before, Beat after, const QString& text);
  void undo() override;
  void redo() override;

private:
  KeyPoseModel* model_;
  Beat before_, after_;
};

class BeatExistenceCommand : public QUndoCommand {
public:
  BeatExistenceCommand(KeyPoseModel* model, Beat beat, bool insert, const QString& text);
  void undo() override;
  void redo() override;
  int id() const { return beat_.id; }

private:
  void apply(bool insert);
  KeyPoseModel* model_;
  Beat beat_;
  bool insert_;
};

class NoteExistenceCommand : public QUndoCommand {
public:
  NoteExistenceCommand(KeyPoseModel* model, TimelineNote note, bool insert, const QString& text);
  void undo() override;
  void redo() override;
  int id() const { return note_.id; }

private:
  void apply(bool insert);
  KeyPoseModel* model_;
  TimelineNote note_;
  bool insert_;
};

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

}  // namespace kp::ui
