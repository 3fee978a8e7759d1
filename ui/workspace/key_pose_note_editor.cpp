#include "workspace/key_pose_note_editor.h"

#include <QEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include "skeleton/key_pose_thumbnail.h"

namespace kp::ui {

KeyPoseNoteEditor::KeyPoseNoteEditor(QWidget* parent) : QWidget(parent) {
  what_ = new QLabel(this);
  what_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  what_->setWordWrap(true);
  label_ = new QLabel(this);
  note_ = new QLineEdit(this);
  note_->installEventFilter(this);
  label_->setBuddy(note_);
  // A column beside the gallery, so that the strip keeps the dock's whole height.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(what_);
  layout->addSpacing(4);
  layout->addWidget(label_);
  layout->addWidget(note_);
  layout->addStretch(1);
  fitWidth();
  connect(note_, &QLineEdit::editingFinished, this, &KeyPoseNoteEditor::commit);
  retranslate();
  showKeyPose(nullptr);
}

void KeyPoseNoteEditor::showKeyPose(const KeyPose* key_pose) {
  // Copied first: committing edits the document key_pose points into.
  const int id = key_pose ? key_pose->id : 0;
  const double time_s = key_pose ? key_pose->time_s : 0.0;
  const KeyPoseStatus status = key_pose ? key_pose->status : KeyPoseStatus::Detected;
  const QString note = key_pose ? QString::fromStdString(key_pose->note) : QString();
  // Leaving a key pose while typing keeps what was typed, for the one it was typed for.
  if (id != id_ && note_->isModified()) commit();
  id_ = id;
  time_s_ = time_s;
  status_ = status;
  stored_ = note;
  // An undo or another view changed the note: show it, unless it is being typed right now.
  if (!note_->isModified() && note_->text() != stored_) note_->setText(stored_);
  note_->setEnabled(id_ != 0);
  what_->setText(summary());
}

QString KeyPoseNoteEditor::summary() const {
  if (!id_) return tr("No key pose at the cursor");
  return tr("Key pose at %1 s, %2")
      .arg(time_s_, 0, 'f', 2)
      .arg(KeyPoseThumbnail::statusName(status_));
}

void KeyPoseNoteEditor::commit() {
  if (!note_->isModified()) return;
  note_->setModified(false);
  if (id_ && note_->text() != stored_) {
    stored_ = note_->text();
    emit noteEdited(id_, stored_);
  }
}

bool KeyPoseNoteEditor::eventFilter(QObject* watched, QEvent* event) {
  if (watched != note_ ||
      (event->type() != QEvent::ShortcutOverride && event->type() != QEvent::KeyPress))
    return QWidget::eventFilter(watched, event);
  const int key = static_cast<QKeyEvent*>(event)->key();
  // While typing, Enter and Escape belong to the field, not to the window's keys (Enter adds a
  // key pose, Escape cancels the analysis).
  const bool enter = key == Qt::Key_Return || key == Qt::Key_Enter;
  const bool escape = key == Qt::Key_Escape && note_->isModified();
  if (event->type() == QEvent::ShortcutOverride && (enter || escape)) {
    event->accept();
    return false;  // the key press then comes to the field
  }
  if (event->type() == QEvent::KeyPress && escape) {
    note_->setText(stored_);  // forget the typing
    note_->setModified(false);
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void KeyPoseNoteEditor::fitWidth() {
  setFixedWidth(fontMetrics().height() * 12);
}

void KeyPoseNoteEditor::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  if (event->type() == QEvent::FontChange) fitWidth();  // File > Preferences, text size
  QWidget::changeEvent(event);
}

void KeyPoseNoteEditor::retranslate() {
  label_->setText(tr("&Note:"));
  note_->setPlaceholderText(tr("A note on this key pose"));
  note_->setAccessibleName(tr("Key pose note"));
  note_->setToolTip(
      tr("A note on the key pose at the cursor; saved in the session and exported. "
         "Enter keeps it, Escape forgets the typing."));
  what_->setAccessibleName(tr("Selected key pose"));
  what_->setText(summary());
}

}  // namespace kp::ui
