// MainWindow's motion import: the import dialog's questions (asked once per file), the body
// mapping dialog and the notice for a partial body. The answers go to the session
// (ui/review_session.h); the mapping is remembered per marker set
// (workspace/remembered_mappings.h).
#include <QFileInfo>

#include "main_window.h"
#include "motion/rule_inputs.h"
#include "review_session.h"
#include "workspace/body_mapping_dialog.h"
#include "workspace/message_banner.h"
#include "workspace/motion_import_dialog.h"
#include "workspace/remembered_mappings.h"

namespace kp::ui {

void MainWindow::askMotionImport(const AnalysisSnapshot& snapshot) {
  if (!snapshot.motion || !snapshot.motion_info) return;
  const QString path = session_->motionPath();
  // Once per file, and never when a session (or this dialog) already gave the answers.
  if (path == import_asked_for_ || session_->motionOptions().up_axis) return;
  import_asked_for_ = path;
  if (!MotionImportDialog::needsAsking(*snapshot.motion_info) || !isVisible() ||
      property("noDialogs").toBool())
    return;
  auto* dialog = new MotionImportDialog(snapshot.motion, *snapshot.motion_info, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] {
    session_->setMotionImport(dialog->options(), session_->bodyMapping());
  });
  connect(dialog, &MotionImportDialog::bodyMappingRequested, this,
          &MainWindow::openBodyMappingDialog);
  dialog->open();  // window-modal but asynchronous: the analysis already shown stays usable
}

void MainWindow::openBodyMappingDialog() {
  const auto clip = snapshot_ ? snapshot_->motion : nullptr;
  if (!clip) {
    showError(tr("Open a motion file first: the mapping is made on its markers."));
    return;
  }
  auto* dialog = new BodyMappingDialog(clip, session_->mapping(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog, clip] {
    RememberedMappings().remember(*clip, dialog->mapping());
    session_->setMapping(dialog->mapping());
  });
  dialog->open();
}

void MainWindow::showMotionFileNotes(const MotionFileInfo& info) {
  QStringList notes;
  for (const std::string& note : info.notes) notes << QString::fromStdString(note);
  banner_->show(MessageBanner::Kind::Notice, tr("%1 was read with repairs: %2.")
                                                 .arg(QFileInfo(session_->motionPath()).fileName(),
                                                      notes.join(QStringLiteral("; "))));
}

void MainWindow::showMissingRuleInputs(const AnalysisResult& result) {
  const std::string missing = missing_rule_inputs_text(result.missing_rule_inputs);
  if (missing.empty()) return;
  banner_->show(MessageBanner::Kind::Notice,
                tr("Part of the body is missing, so some speed curves are not measured: %1. "
                   "Key poses need two of the hands and feet and the centre of mass.")
                    .arg(QString::fromStdString(missing)));
}

}  // namespace kp::ui
