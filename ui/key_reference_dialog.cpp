#include "key_reference_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QSet>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

#include "action_tooltips.h"

namespace kp::ui {
namespace {

KeyReferenceEntry entry_for(const QAction& action) {
  return {plain_action_text(action.text()), shortcut_text(action.shortcuts()),
          action_description(action)};
}

bool is_listed_action(const QAction& action) {
  return !action.isSeparator() && action.isVisible() && !action.text().isEmpty();
}

// One group per menu, then one per submenu (after its parent, titled by its path).
void collect_menu(const QMenu& menu, const QString& title, QList<KeyReferenceGroup>& groups,
                  QSet<const QAction*>& listed) {
  KeyReferenceGroup group{title, {}};
  QList<std::pair<const QMenu*, QString>> submenus;
  for (const QAction* action : menu.actions()) {
    if (listed.contains(action)) continue;
    listed.insert(action);
    if (!is_listed_action(*action)) continue;
    if (const auto* submenu = action->menu<QMenu*>()) {
      //: The path of a submenu in the key reference, e.g. "Edit > Snap".
      const QString path = KeyReferenceDialog::tr("%1 > %2");
      submenus.append({submenu, path.arg(title, plain_action_text(submenu->title()))});
      continue;
    }
    if (!action->shortcuts().isEmpty()) group.entries << entry_for(*action);
  }
  if (!group.entries.isEmpty()) groups << group;
  for (const auto& [submenu, path] : submenus) collect_menu(*submenu, path, groups, listed);
}

// Where an action that is in no menu lives, as the user would name it: its toolbar, its dock, or
// the named view that holds it.
QString home_of(const QAction& action, const QWidget* root) {
  for (QObject* object : action.associatedObjects()) {
    auto* widget = qobject_cast<QWidget*>(object);
    if (!widget || qobject_cast<QMenu*>(widget)) continue;
    if (auto* toolbar = qobject_cast<QToolBar*>(widget)) return toolbar->windowTitle();
    for (; widget && widget != root; widget = widget->parentWidget()) {
      if (auto* dock = qobject_cast<QDockWidget*>(widget)) return dock->windowTitle();
      if (!widget->accessibleName().isEmpty()) return widget->accessibleName();
    }
  }
  return KeyReferenceDialog::tr("Other keys");
}

QTreeWidgetItem* add_group(QTreeWidget& tree, const KeyReferenceGroup& group) {
  auto* header = new QTreeWidgetItem(&tree, QStringList{group.title});
  QFont bold;  // only the weight is set, so the size still follows the interface font
  bold.setBold(true);
  header->setFont(0, bold);
  header->setFirstColumnSpanned(true);
  for (const KeyReferenceEntry& entry : group.entries) {
    auto* row =
        new QTreeWidgetItem(header, QStringList{entry.action, entry.keys, entry.description});
    row->setToolTip(2, entry.description);
  }
  header->setExpanded(true);
  return header;
}

}  // namespace

QList<KeyReferenceGroup> key_reference(QWidget* root) {
  QList<KeyReferenceGroup> groups;
  if (!root) return groups;
  QSet<const QAction*> listed;
  QList<QMenuBar*> bars = root->findChildren<QMenuBar*>();
  if (auto* bar = qobject_cast<QMenuBar*>(root)) bars.prepend(bar);
  for (const QMenuBar* bar : bars)
    for (const QAction* action : bar->actions())
      if (const auto* menu = action->menu<QMenu*>(); menu && is_listed_action(*action))
        collect_menu(*menu, plain_action_text(menu->title()), groups, listed);

  QList<KeyReferenceGroup> others;
  for (const QAction* action : reachable_actions(root)) {
    if (listed.contains(action) || !is_listed_action(*action) || action->shortcuts().isEmpty())
      continue;
    listed.insert(action);
    const QString home = home_of(*action, root);
    auto group = std::find_if(others.begin(), others.end(),
                              [&home](const KeyReferenceGroup& g) { return g.title == home; });
    if (group == others.end()) group = others.insert(others.end(), KeyReferenceGroup{home, {}});
    group->entries << entry_for(*action);
  }
  return groups + others;
}

// What the mouse does in each view (ui/timeline/timeline_mouse.h, ui/skeleton/skeleton_gl_widget,
// ui/skeleton/key_pose_gallery): keep this list in step with them.
QList<KeyReferenceGroup> mouse_reference() {
  const auto row = [](const QString& action, const QString& gesture, const QString& what = {}) {
    return KeyReferenceEntry{action, gesture, what};
  };
  return {
      {KeyReferenceDialog::tr("Mouse: timeline"),
       {row(KeyReferenceDialog::tr("Move the time cursor"),
            KeyReferenceDialog::tr("Click or drag on a lane")),
        row(KeyReferenceDialog::tr("Zoom in and out"), KeyReferenceDialog::tr("Wheel"),
            KeyReferenceDialog::tr("Round the pointer; every lane zooms together.")),
        row(KeyReferenceDialog::tr("Scroll through time"),
            KeyReferenceDialog::tr("Shift+Wheel, or drag with the middle or right button")),
        row(KeyReferenceDialog::tr("Select a time range"), KeyReferenceDialog::tr("Shift+drag"),
            KeyReferenceDialog::tr("View > Zoom to selection then shows just that range.")),
        row(KeyReferenceDialog::tr("Move a key pose"),
            KeyReferenceDialog::tr("Drag it in the key pose lane"),
            KeyReferenceDialog::tr(
                "It snaps to beats, beat subdivisions and frames; a guide line shows the snap.")),
        row(KeyReferenceDialog::tr("Move a key pose freely"),
            KeyReferenceDialog::tr("Hold Shift while dragging it"),
            KeyReferenceDialog::tr("No snapping while Shift is held."))}},
      {KeyReferenceDialog::tr("Mouse: 3D view"),
       {row(KeyReferenceDialog::tr("Turn round the dancer"), KeyReferenceDialog::tr("Drag"),
            KeyReferenceDialog::tr("The up axis stays upright.")),
        row(KeyReferenceDialog::tr("Pan"),
            KeyReferenceDialog::tr("Shift+drag, or drag with the middle button")),
        row(KeyReferenceDialog::tr("Zoom"), KeyReferenceDialog::tr("Wheel"))}},
      {KeyReferenceDialog::tr("Mouse: key pose gallery"),
       {row(KeyReferenceDialog::tr("Go to a key pose"),
            KeyReferenceDialog::tr("Click its picture"))}},
  };
}

KeyReferenceDialog::KeyReferenceDialog(QWidget* source, QWidget* parent)
    : QDialog(parent), source_(source) {
  filter_label_ = new QLabel(this);
  filter_ = new QLineEdit(this);
  filter_->setClearButtonEnabled(true);
  filter_label_->setBuddy(filter_);
  tree_ = new QTreeWidget(this);
  tree_->setColumnCount(3);
  tree_->setRootIsDecorated(false);
  // Long descriptions (Japanese, large text) wrap onto more lines rather than being cut off.
  tree_->setWordWrap(true);
  tree_->setTextElideMode(Qt::ElideNone);
  tree_->header()->setStretchLastSection(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);

  auto* filter_row = new QHBoxLayout;
  filter_row->addWidget(filter_label_);
  filter_row->addWidget(filter_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(filter_row);
  layout->addWidget(tree_, 1);
  layout->addWidget(buttons);

  connect(filter_, &QLineEdit::textChanged, this, &KeyReferenceDialog::set_filter);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  retranslate();
  // Wide enough for the longest rows at the current text size, within the screen.
  const QFontMetrics metrics(font());
  QSize wanted(metrics.averageCharWidth() * 130, metrics.height() * 36);
  if (const QScreen* screen = this->screen())
    wanted = wanted.boundedTo(screen->availableGeometry().size() * 0.9);
  resize(wanted);
}

void KeyReferenceDialog::rebuild() {
  tree_->clear();
  for (const KeyReferenceGroup& group : key_reference(source_)) add_group(*tree_, group);
  for (const KeyReferenceGroup& group : mouse_reference()) add_group(*tree_, group);
  // Action and keys as wide as they need, but never more than a third of the view each, so the
  // description keeps room to wrap in.
  for (int column : {0, 1}) {
    tree_->resizeColumnToContents(column);
    tree_->setColumnWidth(column,
                          std::min(tree_->columnWidth(column), tree_->viewport()->width() / 3));
  }
  set_filter(filter_->text());
}

void KeyReferenceDialog::set_filter(const QString& text) {
  const QString needle = text.trimmed();
  for (int g = 0; g < tree_->topLevelItemCount(); ++g) {
    QTreeWidgetItem* group = tree_->topLevelItem(g);
    bool any = false;
    for (int r = 0; r < group->childCount(); ++r) {
      QTreeWidgetItem* row = group->child(r);
      bool match = needle.isEmpty();
      for (int c = 0; c < 3 && !match; ++c)
        match = row->text(c).contains(needle, Qt::CaseInsensitive);
      row->setHidden(!match);
      any = any || match;
    }
    group->setHidden(!any);
  }
}

void KeyReferenceDialog::showEvent(QShowEvent* event) {
  rebuild();
  QDialog::showEvent(event);
}

void KeyReferenceDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(event);
}

void KeyReferenceDialog::retranslate() {
  setWindowTitle(tr("Keys and Mouse"));
  filter_label_->setText(tr("&Search:"));
  filter_->setPlaceholderText(tr("An action or a key, e.g. Space"));
  filter_->setAccessibleName(tr("Search keys and actions"));
  tree_->setHeaderLabels({tr("Action"), tr("Keys or gesture"), tr("What it does")});
  tree_->setAccessibleName(tr("Keys and mouse gestures"));
  rebuild();
}

}  // namespace kp::ui
