#include "workspace/session_recovery.h"

#include <QFile>

#include "review/key_pose_model.h"
#include "workspace/open_performance.h"

namespace kp::ui {

SessionRecovery::SessionRecovery(OpenPerformance* performance, KeyPoseModel* review,
                                 QObject* parent)
    : QObject(parent), review_(review) {
  autosave_ = new SessionAutosave(
      [performance, review] {
        Session session = performance->session();
        session.annotations = review->document();
        return session;
      },
      this);
  autosave_->watch(review->undoStack());
  connect(autosave_, &SessionAutosave::failed, this, &SessionRecovery::failed);
}

QList<RecoveryFile> SessionRecovery::pending() const {
  return findRecoveryFiles(autosave_->recoveryDirectory());
}

void SessionRecovery::sessionOpened(const QString& path) {
  unsaved_recovery_ = false;
  autosave_->setSessionPath(path);
}

void SessionRecovery::sessionSaved(const QString& path) {
  unsaved_recovery_ = false;
  autosave_->setSessionPath(path);
  autosave_->discard();
}

void SessionRecovery::recovered(const QString& recovery_path, const QString& session_path) {
  autosave_->setSessionPath(session_path);
  unsaved_recovery_ = true;
  autosave_->noteEdit();
  // The loaded file is removed only once its content is safe in the new one.
  if (autosave_->saveNow() && recovery_path != autosave_->recoveryPath())
    QFile::remove(recovery_path);
}

void SessionRecovery::windowClosing() {
  if (review_->undoStack()->isClean() && !unsaved_recovery_)
    autosave_->discard();
  else
    autosave_->saveNow();
}

}  // namespace kp::ui
