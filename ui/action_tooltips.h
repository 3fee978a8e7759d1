#pragma once
// Every shortcut shown where the user looks for it: each action's tooltip gets its keys appended
// ("Accept (A)"), and controls that a screen reader would announce without a name get one from
// their action, label or tooltip. Both stay right when the language changes or an action's text
// or shortcut changes later, because the work is redone then; what a view owner set explicitly is
// never overwritten.
#include <QList>
#include <QString>

class QAction;
class QKeySequence;
class QWidget;

namespace kp::ui {

// The action's text as a user reads it: accelerator '&' removed ("&&" kept as "&"), trailing
// ellipsis removed. "&Open..." -> "Open".
QString plain_action_text(const QString& text);

// The shortcuts as the user types them, in the platform's notation: "Ctrl+Z, Ctrl+Y".
QString shortcut_text(const QList<QKeySequence>& shortcuts);

// What an action does, in words, without its keys: its status tip, else its tooltip (without the
// shortcuts this file appended) when that says more than its text; empty otherwise.
QString action_description(const QAction& action);

// Every action reachable from root: its own actions, its children's and their menus' (submenus
// included), each once, in the order they were found.
QList<QAction*> reachable_actions(QWidget* root);

// Appends each reachable action's shortcuts to its tooltip, gives names and descriptions to the
// controls under root that lack them, and keeps both up to date (language changes, action
// changes). Safe to call again after new views were added. Returns the number of actions seen.
int add_shortcuts_to_tooltips(QWidget* root);

}  // namespace kp::ui
