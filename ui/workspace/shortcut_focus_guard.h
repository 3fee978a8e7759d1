#pragma once
// Keys go where the user is: the review's single-key shortcuts (A, R, Return, Del, B, arrows,
// Space, ...) are window-wide actions, but while a text field, spin box, combo box or slider has
// the focus its keys are its own. This filter, installed on the application, answers Qt's
// ShortcutOverride for such a widget so that the key reaches it (Return commits a spin box
// instead of adding a key pose; Ctrl+Z undoes a text field's own text, and a spin box's value,
// which is a step of the session's history, unless its typing is not committed yet), and Escape
// in it gives the focus back to the timeline.
#include <QObject>
#include <QPointer>

class QWidget;

namespace kp::ui {

class ShortcutFocusGuard : public QObject {
  Q_OBJECT
public:
  // `home`: where Escape in a text field sends the focus (the timeline).
  explicit ShortcutFocusGuard(QWidget* home, QObject* parent = nullptr);
  ~ShortcutFocusGuard() override;

  // True for the widgets whose keys are their own (text fields, spin boxes, combo boxes,
  // sliders).
  static bool ownsItsKeys(const QWidget* widget);
  static bool sessionValueCommitted(const QWidget* box);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  QPointer<QWidget> home_;
};

}  // namespace kp::ui
