#pragma once
// Autosave for crash recovery (the promise: "after a crash the next start offers recovery, losing
// nothing older than the last autosave"). Every 30 s, and ~2 s after each burst of edits, the
// session is written (atomically) to a recovery file in the recovery directory
// (QStandardPaths::AppDataLocation/recovery by default, so that the next start finds it whatever
// session was open). A clean save or a clean exit deletes it. The session itself is never touched:
// saving it remains the user's decision.
//
// The workspace passes a function that assembles the current Session (document, inputs,
// parameters, view settings), calls watch(undoStack) so that every edit counts, and shows the
// recovery prompt from findRecoveryFiles() at start-up.
#include <functional>

#include <QDateTime>
#include <QList>
#include <QObject>
#include <QString>
#include <QTimer>

#include "annotation/session_file.h"

class QUndoStack;

namespace kp::ui {

// QStandardPaths::AppDataLocation + "/recovery".
QString defaultRecoveryDirectory();
// Recovery files end with this.
inline constexpr const char* kRecoverySuffix = ".keypose-recovery";

class SessionAutosave : public QObject {
  Q_OBJECT
public:
  using Snapshot = std::function<Session()>;
  explicit SessionAutosave(Snapshot snapshot, QObject* parent = nullptr);
  ~SessionAutosave() override;  // leaves the recovery file: only discard() removes it

  // The session being edited ("" = not saved yet). Changing it moves the recovery file's name.
  void setSessionPath(const QString& path);
  QString sessionPath() const { return session_path_; }
  void setRecoveryDirectory(const QString& directory);
  QString recoveryDirectory() const { return recovery_dir_; }
  QString recoveryPath() const;  // where the next autosave goes

  // periodic_ms: the regular save (30 s); idle_ms: the pause that ends a burst of edits (2 s).
  void setIntervals(int periodic_ms, int idle_ms);
  // Every index change of the stack (do, undo, redo) counts as an edit.
  void watch(QUndoStack* stack);
  bool hasUnsavedEdits() const { return dirty_; }

public slots:
  void noteEdit();
  bool saveNow();  // writes if there are edits not yet autosaved; false on failure
  void discard();  // the user threw the unsaved changes away: the recovery file goes
  // Nothing is unsaved any more (saved, or undone back to the saved state): removes the recovery
  // file only if this autosave wrote it, never a pending one it found there.
  void nothingUnsaved();

signals:
  void saved(const QString& recovery_path);
  void failed(const QString& message);

private:
  Snapshot snapshot_;
  QString session_path_;
  QString recovery_dir_;
  QString untitled_name_;
  QTimer periodic_;
  QTimer idle_;
  bool dirty_ = false;
  bool written_ = false;  // the file at recoveryPath() is this autosave's own
};

struct RecoveryFile {
  QString path;         // the recovery file
  QString sessionPath;  // the session it recovers ("" = a session never saved)
  QDateTime savedAt;    // when it was written
};

// Recovery files in `directory` newer than their session (or whose session is gone or was never
// saved), newest first. With sessionPath, only those of that session. Unreadable files are
// skipped (they cannot be offered).
QList<RecoveryFile> findRecoveryFiles(const QString& directory, const QString& sessionPath = {});
// The session in a recovery file (throws FileError). Its recovery_of says where it belongs.
Session loadRecovery(const QString& path);

}  // namespace kp::ui
