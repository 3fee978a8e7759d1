#include "workspace/session_recovery.h"

#include <QFile>
#include <QUndoStack>

#include "review_session.h"

namespace kp::ui {

SessionRecovery::SessionRecovery(ReviewSession* session, QObject* parent)
    : QObject(parent), session_(session) {
  autosave_ = new SessionAutosave([session] { return session->snapshot(); }, this);
  // Every edit, undo and redo counts, but only while there are unsaved changes: opening a
  // session, re-running the analysis or undoing back to the saved state writes nothing.
  connect(session->undoStack(), &QUndoStack::indexChanged, this, &SessionRecovery::sessionChanged);
  connect(session, &ReviewSession::dirtyChanged, this, &SessionRecovery::sessionChanged);
  connect(session, &ReviewSession::pathChanged, this, &SessionRecovery::followPath);
  connect(autosave_, &SessionAutosave::failed, this, &SessionRecovery::failed);
}

void SessionRecovery::sessionChanged() {
  if (session_->isDirty())
    autosave_->noteEdit();
  else
    autosave_->nothingUnsaved();
}

QList<RecoveryFile> SessionRecovery::pending() const {
  return findRecoveryFiles(autosave_->recoveryDirectory());
}

std::optional<RecoveryFile> SessionRecovery::pendingFor(const QString& path) const {
  const QList<RecoveryFile> found = findRecoveryFiles(autosave_->recoveryDirectory(), path);
  if (found.isEmpty()) return std::nullopt;
  return found.front();
}

void SessionRecovery::followPath(const QString& path) {
  autosave_->setSessionPath(path);
}

void SessionRecovery::recovered(const QString& recovery_path) {
  autosave_->setSessionPath(session_->path());
  autosave_->noteEdit();
  // The loaded file is removed only once its content is safe in the new one.
  if (autosave_->saveNow() && recovery_path != autosave_->recoveryPath())
    QFile::remove(recovery_path);
}

void SessionRecovery::discard() {
  autosave_->discard();
}

void SessionRecovery::windowClosing() {
  if (session_->isDirty())
    autosave_->saveNow();
  else
    autosave_->nothingUnsaved();
}

}  // namespace kp::ui
