#pragma once
// The key and mouse reference (Help > Keys and Mouse): built from the actions themselves each time
// it is shown, so it can never disagree with what the keys do. Actions are grouped by the menu
// they live in ("Edit > Snap" for a submenu); actions in no menu are grouped by their toolbar or
// view. Mouse gestures, which have no QAction, are a fixed list below the keys.
#include <QDialog>
#include <QList>
#include <QPointer>
#include <QString>

class QLabel;
class QLineEdit;
class QTreeWidget;

namespace kp::ui {

struct KeyReferenceEntry {
  QString action;       // what the user reads in the menu, without '&' or "..."
  QString keys;         // "Ctrl+Z, Ctrl+Y", or the gesture for mouse entries
  QString description;  // status tip or tooltip, when it says more than the action's text
};

struct KeyReferenceGroup {
  QString title;
  QList<KeyReferenceEntry> entries;
};

// Every visible action under root that has at least one shortcut, each listed once: under its
// menu if it is in one (menus in menu-bar order, submenus after their parent), otherwise under
// its toolbar or the view that holds it.
QList<KeyReferenceGroup> key_reference(QWidget* root);

// The mouse gestures of the timeline, the 3D view and the gallery, in the current language.
QList<KeyReferenceGroup> mouse_reference();

class KeyReferenceDialog : public QDialog {
  Q_OBJECT
public:
  // source: the window whose actions are listed (usually the main window).
  explicit KeyReferenceDialog(QWidget* source, QWidget* parent = nullptr);

  // Rebuilds the list from the source's actions (done on every show and language change).
  void rebuild();
  // Shows only rows whose action, keys or description contain text (case-insensitive).
  void set_filter(const QString& text);
  QTreeWidget* tree() const { return tree_; }

protected:
  void showEvent(QShowEvent* event) override;
  void changeEvent(QEvent* event) override;

private:
  void retranslate();

  QPointer<QWidget> source_;
  QLabel* filter_label_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QTreeWidget* tree_ = nullptr;
};

}  // namespace kp::ui
