#include "review/autosave.h"

#include <algorithm>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUndoStack>

#include "common/file_error.h"

namespace kp::ui {

QString defaultRecoveryDirectory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery";
}

SessionAutosave::SessionAutosave(Snapshot snapshot, QObject* parent)
    : QObject(parent), snapshot_(std::move(snapshot)), recovery_dir_(defaultRecoveryDirectory()) {
  // Distinct per process and start, so two windows never share an untitled recovery file.
  untitled_name_ = QString("untitled-%1-%2")
                       .arg(QCoreApplication::applicationPid())
                       .arg(QDateTime::currentMSecsSinceEpoch());
  periodic_.setInterval(30000);
  idle_.setInterval(2000);
  idle_.setSingleShot(true);
  connect(&periodic_, &QTimer::timeout, this, &SessionAutosave::saveNow);
  connect(&idle_, &QTimer::timeout, this, &SessionAutosave::saveNow);
  periodic_.start();
}

SessionAutosave::~SessionAutosave() = default;

void SessionAutosave::setSessionPath(const QString& path) {
  const QString old_recovery = recoveryPath();
  session_path_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  if (old_recovery != recoveryPath()) {
    // Only a file this autosave wrote goes: another one there is a pending recovery of that
    // session, which the user has not decided about.
    if (written_) QFile::remove(old_recovery);
    written_ = false;
    if (dirty_) idle_.start();
  }
}

void SessionAutosave::setRecoveryDirectory(const QString& directory) {
  recovery_dir_ = directory;
}

QString SessionAutosave::recoveryPath() const {
  QString name = untitled_name_;
  if (!session_path_.isEmpty()) {
    // The session's name (for a person looking in the folder) and a hash of its full path (two
    // sessions called "dance.json" in different folders).
    const QByteArray hash =
        QCryptographicHash::hash(session_path_.toUtf8(), QCryptographicHash::Sha1).toHex().left(10);
    name = QFileInfo(session_path_).completeBaseName() + "-" + QString::fromLatin1(hash);
  }
  return recovery_dir_ + "/" + name + kRecoverySuffix;
}

void SessionAutosave::setIntervals(int periodic_ms, int idle_ms) {
  periodic_.setInterval(periodic_ms);
  idle_.setInterval(idle_ms);
  periodic_.start();
}

void SessionAutosave::watch(QUndoStack* stack) {
  connect(stack, &QUndoStack::indexChanged, this, &SessionAutosave::noteEdit);
}

void SessionAutosave::noteEdit() {
  dirty_ = true;
  idle_.start();  // restarts: the save waits until the burst is over
}

bool SessionAutosave::saveNow() {
  if (!dirty_) return true;
  if (!QDir().mkpath(recovery_dir_)) {
    emit failed(tr("Cannot create the recovery folder %1").arg(recovery_dir_));
    return false;
  }
  const QString path = recoveryPath();
  try {
    Session session = snapshot_();
    session.recovery_of = session_path_.toStdString();
    write_session(path.toStdString(), session);
  } catch (const std::exception& e) {
    emit failed(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  dirty_ = false;
  written_ = true;
  emit saved(path);
  return true;
}

void SessionAutosave::discard() {
  dirty_ = false;
  written_ = false;
  idle_.stop();
  QFile::remove(recoveryPath());
}

void SessionAutosave::nothingUnsaved() {
  dirty_ = false;
  idle_.stop();
  if (written_) discard();
}

QList<RecoveryFile> findRecoveryFiles(const QString& directory, const QString& sessionPath) {
  const QString wanted =
      sessionPath.isEmpty() ? QString() : QFileInfo(sessionPath).absoluteFilePath();
  QList<RecoveryFile> found;
  const QDir dir(directory);
  const QFileInfoList files =
      dir.entryInfoList({QString("*") + kRecoverySuffix}, QDir::Files, QDir::Time);
  for (const QFileInfo& info : files) {
    Session session;
    try {
      session = read_session(info.absoluteFilePath().toStdString());
    } catch (const std::exception&) {
      continue;
    }
    const QString of = QString::fromStdString(session.recovery_of.value_or(std::string()));
    if (!wanted.isEmpty() && of != wanted) continue;
    const QFileInfo session_info(of);
    if (!of.isEmpty() && session_info.exists() && session_info.lastModified() > info.lastModified())
      continue;  // the session was saved after this autosave: nothing to recover
    found.append({info.absoluteFilePath(), of, info.lastModified()});
  }
  std::stable_sort(found.begin(), found.end(), [](const RecoveryFile& a, const RecoveryFile& b) {
    return a.savedAt > b.savedAt;
  });
  return found;
}

Session loadRecovery(const QString& path) {
  return read_session(path.toStdString());
}

}  // namespace kp::ui
