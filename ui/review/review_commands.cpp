#include "review/review_commands.h"

#include "review/key_pose_model.h"

namespace kp::ui {

ReplaceKeyPoseCommand::ReplaceKeyPoseCommand(KeyPoseModel* model, KeyPose before, KeyPose after,
                                             const QString& text)
    : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}
void ReplaceKeyPoseCommand::undo() { model_->commandReplaceKeyPose(before_); }
void ReplaceKeyPoseCommand::redo() { model_->commandReplaceKeyPose(after_); }

KeyPoseExistenceCommand::KeyPoseExistenceCommand(KeyPoseModel* model, KeyPose key_pose,
                                                 bool insert, const QString& text)
    : QUndoCommand(text), model_(model), key_pose_(std::move(key_pose)), insert_(insert) {}
void KeyPoseExistenceCommand::undo() { apply(!insert_); }
void KeyPoseExistenceCommand::redo() { apply(insert_); }
void KeyPoseExistenceCommand::apply(bool insert) {
  if (insert)
    key_pose_.id = model_->commandInsertKeyPose(key_pose_);
  else
    model_->commandRemoveKeyPose(key_pose_.id);
}

ReplaceBeatCommand::ReplaceBeatCommand(KeyPoseModel* model, Beat before, Beat after,
                                       const QString& text)
    : QUndoCommand(text), model_(model), before_(before), after_(after) {}
void ReplaceBeatCommand::undo() { model_->commandReplaceBeat(before_); }
void ReplaceBeatCommand::redo() { model_->commandReplaceBeat(after_); }

BeatExistenceCommand::BeatExistenceCommand(KeyPoseModel* model, Beat beat, bool insert,
                                           const QString& text)
    : QUndoCommand(text), model_(model), beat_(beat), insert_(insert) {}
void BeatExistenceCommand::undo() { apply(!insert_); }
void BeatExistenceCommand::redo() { apply(insert_); }
void BeatExistenceCommand::apply(bool insert) {
  if (insert)
    beat_.id = model_->commandInsertBeat(beat_);
  else
    model_->commandRemoveBeat(beat_.id);
}

NoteExistenceCommand::NoteExistenceCommand(KeyPoseModel* model, TimelineNote note, bool insert,
                                           const QString& text)
    : QUndoCommand(text), model_(model), note_(std::move(note)), insert_(insert) {}
void NoteExistenceCommand::undo() { apply(!insert_); }
void NoteExistenceCommand::redo() { apply(insert_); }
void NoteExistenceCommand::apply(bool insert) {
  if (insert)
    note_.id = model_->commandInsertNote(note_);
  else
    model_->commandRemoveNote(note_.id);
}

NoteTextCommand::NoteTextCommand(KeyPoseModel* model, int id, std::string before,
                                 std::string after, const QString& text)
    : QUndoCommand(text), model_(model), id_(id), before_(std::move(before)),
      after_(std::move(after)) {}
void NoteTextCommand::undo() { model_->commandSetNoteText(id_, before_); }
void NoteTextCommand::redo() { model_->commandSetNoteText(id_, after_); }

DocumentSwapCommand::DocumentSwapCommand(KeyPoseModel* model, AnnotationDocument before,
                                         AnnotationDocument after, const QString& text)
    : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}
void DocumentSwapCommand::undo() { model_->commandSetDocument(before_); }
void DocumentSwapCommand::redo() { model_->commandSetDocument(after_); }

}  // namespace kp::ui
