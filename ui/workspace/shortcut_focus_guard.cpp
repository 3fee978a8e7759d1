#include "workspace/shortcut_focus_guard.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QTimer>

namespace kp::ui {

ShortcutFocusGuard::ShortcutFocusGuard(QWidget* home, QObject* parent)
    : QObject(parent), home_(home) {
  qApp->installEventFilter(this);
}

ShortcutFocusGuard::~ShortcutFocusGuard() {
  qApp->removeEventFilter(this);
}

bool ShortcutFocusGuard::ownsItsKeys(const QWidget* w) {
  // A spin box's or an editable combo box's own line edit counts as the box.
  return qobject_cast<const QLineEdit*>(w) || qobject_cast<const QAbstractSpinBox*>(w) ||
         qobject_cast<const QTextEdit*>(w) || qobject_cast<const QPlainTextEdit*>(w) ||
         qobject_cast<const QComboBox*>(w) || qobject_cast<const QAbstractSlider*>(w);
}

// A value box of the session (the offset, a threshold: QDoubleSpinBox) whose typing is committed
// (Return or a focus change since): its Ctrl+Z is the window's.
bool ShortcutFocusGuard::sessionValueCommitted(const QWidget* box) {
  const auto* d = qobject_cast<const QDoubleSpinBox*>(box);
  return d && d->cleanText() == d->textFromValue(d->value());
}

bool ShortcutFocusGuard::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (type != QEvent::ShortcutOverride && type != QEvent::KeyPress) return false;
  QWidget* focus = QApplication::focusWidget();
  if (watched != focus || !ownsItsKeys(focus)) return false;
  auto* key = static_cast<QKeyEvent*>(event);
  if (type == QEvent::KeyPress) {
    // Escape leaves the field and puts the keys back on the timeline, once the field has had
    // the key itself (a note editor forgets the typing on Escape).
    if (key->key() == Qt::Key_Escape && key->modifiers() == Qt::NoModifier && home_)
      QTimer::singleShot(0, home_, [home = home_] {
        if (home) home->setFocus(Qt::ShortcutFocusReason);
      });
    return false;
  }
  const bool text_field = !qobject_cast<const QAbstractSlider*>(focus) &&
                          !(qobject_cast<const QComboBox*>(focus) &&
                            !static_cast<const QComboBox*>(focus)->isEditable());
  const Qt::KeyboardModifiers commands = Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier;
  const bool single_key = !(key->modifiers() & commands);
  const bool undo_key = key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo) ||
                        (key->key() == Qt::Key_Y && key->modifiers() == Qt::ControlModifier);
  // A spin box's committed value is a step of the session's history (the offset, a threshold):
  // Ctrl+Z there is the window's, and takes the value back (the box's line edit would claim it
  // for its text). While its typing is not committed (no Return yet), the typing is undone.
  if (undo_key && sessionValueCommitted(focus)) {
    key->ignore();
    return true;
  }
  const bool own_undo = text_field && undo_key;
  if (single_key || own_undo) {
    key->accept();  // the widget takes the key; no window shortcut fires
    return true;
  }
  return false;
}

}  // namespace kp::ui
