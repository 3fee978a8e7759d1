#include "session_commands.h"

#include "review_session.h"

namespace kp::ui {

SessionInputsCommand::SessionInputsCommand(ReviewSession* session, Session before, Session after,
                                           const QString& text, QString merge_key)
    : QUndoCommand(text),
      session_(session),
      before_(std::move(before)),
      after_(std::move(after)),
      merge_key_(std::move(merge_key)) {
  last_change_.start();
}

void SessionInputsCommand::undo() {
  session_->commandSetInputs(before_);
  if (withdraw_) setObsolete(true);  // QUndoStack deletes an obsolete command once undone
}

bool SessionInputsCommand::opens(const std::string& file) const {
  return (after_.motion_path == file && before_.motion_path != file) ||
         (after_.music_path == file && before_.music_path != file);
}

void SessionInputsCommand::redo() {
  session_->commandSetInputs(after_);
}

bool SessionInputsCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const SessionInputsCommand*>(other);
  if (merge_key_.isEmpty() || next->merge_key_ != merge_key_ ||
      last_change_.elapsed() > kMergeWindowMs)
    return false;
  after_ = next->after_;
  last_change_.restart();
  return true;
}

}  // namespace kp::ui
