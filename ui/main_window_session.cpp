// MainWindow's session files: opening (with its recovery offer), saving, the unsaved-changes
// prompt, crash recovery and the view state saved with a session. The session itself is
// ReviewSession's (ui/review_session.h); this file only asks the user and calls it.
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QStatusBar>

#include "main_window.h"
#include "review_session.h"
#include "time_cursor.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"
#include "workspace/file_kinds.h"
#include "workspace/message_banner.h"
#include "workspace/recent_files.h"
#include "workspace/session_recovery.h"
#include "workspace/status_summary.h"

namespace kp::ui {

bool MainWindow::askToRecover(const QString& text) {
  QMessageBox box(QMessageBox::Question, tr("Recover unsaved work"), text, QMessageBox::NoButton,
                  this);
  box.setObjectName(QStringLiteral("recoverSession"));
  QPushButton* recover = box.addButton(tr("&Recover"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
  recover->setAccessibleName(tr("Recover the autosaved edits"));
  discard->setAccessibleName(tr("Discard the autosaved edits"));
  box.setDefaultButton(recover);
  box.exec();
  return box.clickedButton() == recover;
}

void MainWindow::showSessionTitle() {
  // "[*]" shows the unsaved marker where the platform puts it (QWidget::windowModified).
  const QString name =
      session_->path().isEmpty() ? tr("Untitled") : QFileInfo(session_->path()).fileName();
  setWindowTitle(tr("%1[*] - Keypose Studio").arg(name));
  setWindowModified(session_->isDirty());
}

void MainWindow::openFromCommandLine(const QString& session, const QString& music,
                                     const QString& motion) {
  if (!session.isEmpty()) {
    openSession(session);
    return;
  }
  if (!music.isEmpty()) session_->setMusic(music);
  if (!motion.isEmpty()) session_->setMotion(motion);
}

void MainWindow::openFile(const QString& path) {
  switch (file_kind(path)) {
    case FileKind::Music:
      session_->setMusic(path);
      break;
    case FileKind::Motion:
      session_->setMotion(path);
      break;
    case FileKind::Session:
      openSession(path);
      return;
    case FileKind::Unknown:
      showError(tr("%1: not a music, motion or session file this program reads.").arg(path));
      return;
  }
  recent_->add(path);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) openFile(url.toLocalFile());
  event->acceptProposedAction();
}

void MainWindow::showAnalysisFailure(const QString& message, const QString& file) {
  status_->hideProgress();
  // A file just opened that cannot be read is not kept: the session goes on with the files it
  // had (analysed again from them), and the recent list forgets it.
  if (session_->withdrawUnreadable(file)) {
    recent_->remove(file);
    showError(tr("%1 cannot be read, so the session keeps its files: %2")
                  .arg(QFileInfo(file).fileName(), message));
  } else {
    showError(tr("The analysis failed: %1").arg(message));
  }
  emit analysisFailed(message);
}

QString MainWindow::dialogFolder() const {
  // The session's folder, else the folder of its motion or music, else the dialog's own choice.
  for (const QString& file : {session_->path(), session_->motionPath(), session_->musicPath()})
    if (!file.isEmpty()) return QFileInfo(file).absolutePath();
  return {};
}

void MainWindow::openMusicDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open music"), dialogFolder(), tr("Music (%1)").arg(music_patterns().join(' ')));
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::openMotionDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open motion"), dialogFolder(),
                                   tr("Motion capture (%1)").arg(motion_patterns().join(' ')));
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::openSessionDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), dialogFolder(),
                                                    tr("Sessions (*.json)"));
  if (!path.isEmpty()) openSession(path);
}

bool MainWindow::maybeSave() {
  if (!session_->isDirty()) return true;
  if (property("noDialogs").toBool()) return true;  // the autosave keeps the edits
  QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                  tr("The review of %1 has changes that are not saved.")
                      .arg(session_->path().isEmpty() ? tr("an untitled session")
                                                      : QFileInfo(session_->path()).fileName()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setInformativeText(tr("Save them before going on?"));
  box.setDefaultButton(QMessageBox::Save);
  box.setObjectName(QStringLiteral("unsavedChanges"));
  switch (box.exec()) {
    case QMessageBox::Save:
      return save();
    case QMessageBox::Discard:
      recovery_->discard();
      return true;
    default:
      return false;
  }
}

void MainWindow::openSession(const QString& path) {
  if (!maybeSave()) return;
  // An autosave of this session newer than the file: offered before anything can replace it.
  if (const std::optional<RecoveryFile> found = recovery_->pendingFor(path);
      found && !property("noDialogs").toBool()) {
    if (askToRecover(tr("%1 has edits that were not saved, autosaved at %2. Recover them?")
                         .arg(QFileInfo(path).fileName(),
                              QLocale().toString(found->savedAt, QLocale::ShortFormat)))) {
      if (restoreRecovery(found->path)) recent_->add(path);
      return;
    }
    QFile::remove(found->path);
  }
  try {
    session_->open(path);
    recent_->add(path);
  } catch (const std::exception& e) {
    showError(tr("The session cannot be opened: %1").arg(QString::fromStdString(e.what())));
  }
}

nlohmann::json MainWindow::viewState() const {
  return {{"timeline", {{"start_s", viewport_->start()}, {"end_s", viewport_->end()}}},
          {"cursor_s", cursor_->time()},
          {"log_frequency", timeline_->logFrequency()}};
}

void MainWindow::restoreViewState() {
  const nlohmann::json& view = session_->view();
  if (!view.is_object()) return;
  try {
    if (view.contains("log_frequency") && view["log_frequency"].is_boolean())
      timeline_->setLogFrequency(view["log_frequency"].get<bool>());
    const nlohmann::json range = view.value("timeline", nlohmann::json());
    if (range.is_object() && range.value("end_s", 0.0) > range.value("start_s", 0.0))
      viewport_->setRange(range.value("start_s", 0.0), range.value("end_s", 0.0));
    if (view.contains("cursor_s") && view["cursor_s"].is_number())
      cursor_->setTime(view["cursor_s"].get<double>());
  } catch (const nlohmann::json::exception&) {
    // View settings are a convenience: a malformed one is ignored.
  }
}

bool MainWindow::save() {
  if (session_->path().isEmpty()) return saveAs();
  try {
    session_->setView(viewState());
    session_->save(session_->path());
    statusBar()->showMessage(tr("Saved %1").arg(session_->path()), 5000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("The session cannot be saved: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool MainWindow::saveAs() {
  // Suggested: the session's own name, else the motion's (or music's) name, in its folder.
  QString suggestion = session_->path();
  if (suggestion.isEmpty()) {
    const QString source =
        !session_->motionPath().isEmpty() ? session_->motionPath() : session_->musicPath();
    if (!source.isEmpty())
      suggestion = QFileInfo(source).absolutePath() + "/" + QFileInfo(source).completeBaseName() +
                   "-review.json";
  }
  QString path =
      QFileDialog::getSaveFileName(this, tr("Save session"), suggestion, tr("Sessions (*.json)"));
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += ".json";
  try {
    session_->setView(viewState());
    session_->save(path);
  } catch (const std::exception& e) {
    showError(tr("The session cannot be saved: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  recent_->add(path);
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  return true;
}

void MainWindow::offerRecovery() {
  const QList<RecoveryFile> found = recovery_->pending();
  if (found.isEmpty() || property("noDialogs").toBool()) return;
  const RecoveryFile& newest = found.front();
  const QString of =
      newest.sessionPath.isEmpty() ? tr("a session never saved") : newest.sessionPath;
  if (askToRecover(tr("Keypose Studio did not close cleanly. Edits of %1 autosaved at %2 can be "
                      "recovered.")
                       .arg(of, QLocale().toString(newest.savedAt, QLocale::ShortFormat))))
    restoreRecovery(newest.path);
  else
    QFile::remove(newest.path);
}

bool MainWindow::restoreRecovery(const QString& recovery_path) {
  try {
    Session session = loadRecovery(recovery_path);
    const QString of = QString::fromStdString(session.recovery_of.value_or(std::string()));
    session_->restore(std::move(session), of);
    recovery_->recovered(recovery_path);
    return true;
  } catch (const std::exception& e) {
    showError(tr("The recovery file cannot be read: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

}  // namespace kp::ui
