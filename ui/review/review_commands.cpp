#include "review/review_commands.h"

#include "review/key_pose_model.h"

namespace kp::ui {
namespace {

// The model's primitive edits, by item type, for the command templates.
int insert(KeyPoseModel* m, const KeyPose& k) {
  return m->commandInsertKeyPose(k);
}
int insert(KeyPoseModel* m, const Beat& b) {
  return m->commandInsertBeat(b);
}
int insert(KeyPoseModel* m, const TimelineNote& n) {
  return m->commandInsertNote(n);
}
void remove(KeyPoseModel* m, const KeyPose& k) {
  m->commandRemoveKeyPose(k.id);
}
void remove(KeyPoseModel* m, const Beat& b) {
  m->commandRemoveBeat(b.id);
}
void remove(KeyPoseModel* m, const TimelineNote& n) {
  m->commandRemoveNote(n.id);
}
void replace(KeyPoseModel* m, const KeyPose& k) {
  m->commandReplaceKeyPose(k);
}
void replace(KeyPoseModel* m, const Beat& b) {
  m->commandReplaceBeat(b);
}

}  // namespace

template <typename T>
ReplaceCommand<T>::ReplaceCommand(KeyPoseModel* model, T before, T after, const QString& text)
    : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}
template <typename T>
void ReplaceCommand<T>::undo() {
  replace(model_, before_);
}
template <typename T>
void ReplaceCommand<T>::redo() {
  replace(model_, after_);
}

template <typename T>
ExistenceCommand<T>::ExistenceCommand(KeyPoseModel* model, T item, bool insert, const QString& text)
    : QUndoCommand(text), model_(model), item_(std::move(item)), insert_(insert) {}
template <typename T>
void ExistenceCommand<T>::undo() {
  apply(!insert_);
}
template <typename T>
void ExistenceCommand<T>::redo() {
  apply(insert_);
}
template <typename T>
void ExistenceCommand<T>::apply(bool insert_it) {
  if (insert_it)
    item_.id = insert(model_, item_);
  else
    remove(model_, item_);
}

template class ReplaceCommand<KeyPose>;
template class ReplaceCommand<Beat>;
template class ExistenceCommand<KeyPose>;
template class ExistenceCommand<Beat>;
template class ExistenceCommand<TimelineNote>;

NoteTextCommand::NoteTextCommand(KeyPoseModel* model, int id, std::string before, std::string after,
                                 const QString& text)
    : QUndoCommand(text),
      model_(model),
      id_(id),
      before_(std::move(before)),
      after_(std::move(after)) {}
void NoteTextCommand::undo() {
  model_->commandSetNoteText(id_, before_);
}
void NoteTextCommand::redo() {
  model_->commandSetNoteText(id_, after_);
}

DocumentSwapCommand::DocumentSwapCommand(KeyPoseModel* model, AnnotationDocument before,
                                         AnnotationDocument after, const QString& text)
    : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}
void DocumentSwapCommand::undo() {
  model_->commandSetDocument(before_);
}
void DocumentSwapCommand::redo() {
  model_->commandSetDocument(after_);
}

StructureDecisionsCommand::StructureDecisionsCommand(KeyPoseModel* model, StructureDecisions before,
                                                     StructureDecisions after, const QString& text)
    : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}
void StructureDecisionsCommand::undo() {
  model_->commandSetStructureDecisions(before_);
}
void StructureDecisionsCommand::redo() {
  model_->commandSetStructureDecisions(after_);
}

}  // namespace kp::ui
