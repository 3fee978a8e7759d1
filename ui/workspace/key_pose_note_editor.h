#pragma once
// The selected key pose (the one at the cursor, which the A, R and Delete keys act on): its time
// and review status, and its note in a line edit, in a narrow column. The note is handed on when
// editing finishes (Enter or leaving the field), so one edit is one undo step; Escape puts the
// stored note back.
#include <QWidget>

#include "annotation/annotation_document.h"

class QLabel;
class QLineEdit;

namespace kp::ui {

class KeyPoseNoteEditor : public QWidget {
  Q_OBJECT
public:
  explicit KeyPoseNoteEditor(QWidget* parent = nullptr);

  // The key pose to show; null: none at the cursor (the field is disabled).
  void showKeyPose(const KeyPose* key_pose);
  int keyPoseId() const { return id_; }
  QLineEdit* noteField() const { return note_; }
  QString summary() const;  // what the label says

signals:
  void noteEdited(int id, const QString& note);

protected:
  void changeEvent(QEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void retranslate();
  void commit();
  void fitWidth();  // as wide as twelve lines of text are high: follows the text size

  QLabel* label_ = nullptr;
  QLabel* what_ = nullptr;
  QLineEdit* note_ = nullptr;
  int id_ = 0;
  double time_s_ = 0.0;
  KeyPoseStatus status_ = KeyPoseStatus::Detected;
  QString stored_;  // the note as the model has it
};

}  // namespace kp::ui
