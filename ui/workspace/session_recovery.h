#pragma once
// Crash recovery for the open performance: a SessionAutosave of the performance and its review
// (ui/review/autosave.h), told when the session is opened, saved and closed, so that a clean save
// or a clean exit leaves no recovery file behind and a crash leaves the latest one.
#include <QObject>

#include "review/autosave.h"

namespace kp::ui {

class KeyPoseModel;
class OpenPerformance;

class SessionRecovery : public QObject {
  Q_OBJECT
public:
  SessionRecovery(OpenPerformance* performance, KeyPoseModel* review, QObject* parent = nullptr);

  SessionAutosave* autosave() const { return autosave_; }
  // Recovery files newer than their session, newest first (what the start-up prompt offers).
  QList<RecoveryFile> pending() const;

  void sessionOpened(const QString& path);  // the autosave follows the session's name
  void sessionSaved(const QString& path);   // a clean save: the recovery file goes
  // A recovery file was loaded (its session is now open): its edits are not in the session yet,
  // so they are autosaved at once under the session's own recovery name and kept until a save.
  void recovered(const QString& recovery_path, const QString& session_path);
  // The window closes: a clean document discards the recovery file, unsaved edits are autosaved.
  void windowClosing();

signals:
  void failed(const QString& message);

private:
  KeyPoseModel* review_;
  SessionAutosave* autosave_;
  bool unsaved_recovery_ = false;  // a loaded recovery not yet saved into its session
};

}  // namespace kp::ui
