#pragma once
// Crash recovery for the open session: a SessionAutosave of the ReviewSession
// (ui/review/autosave.h) that writes while the session has unsaved changes and removes its file
// as soon as it has none (saved, undone back to the saved state, discarded), so that a clean
// exit leaves no recovery file behind and a crash leaves the latest one. Autosaves are kept per
// session file: opening another session never overwrites one.
#include <QObject>

#include "review/autosave.h"

namespace kp::ui {

class ReviewSession;

class SessionRecovery : public QObject {
  Q_OBJECT
public:
  explicit SessionRecovery(ReviewSession* session, QObject* parent = nullptr);

  SessionAutosave* autosave() const { return autosave_; }
  // Recovery files newer than their session, newest first (what the start-up prompt offers).
  QList<RecoveryFile> pending() const;
  // The one of the session at `path`, when it is newer than the session.
  std::optional<RecoveryFile> pendingFor(const QString& path) const;

  // The session's path changed (opened, saved as, restored): the autosave follows its name.
  void followPath(const QString& path);
  // A recovery file was loaded (its session is now open and dirty): its edits are autosaved at
  // once under the session's own recovery name, and the loaded file goes once they are safe.
  void recovered(const QString& recovery_path);
  // The user chose to throw the unsaved changes away (Discard on close or open).
  void discard();
  // The window closes: nothing unsaved removes the recovery file; unsaved edits are autosaved.
  void windowClosing();

signals:
  void failed(const QString& message);

private:
  void sessionChanged();
  ReviewSession* session_;
  SessionAutosave* autosave_;
};

}  // namespace kp::ui
