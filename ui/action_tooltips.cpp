#include "action_tooltips.h"

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAccessible>
#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPointer>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSet>
#include <QTextDocumentFragment>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

namespace kp::ui {
namespace {

// What we wrote, kept on the object, so that a later pass can tell its own work (which it may
// redo, e.g. in another language) from what the view owner set (which it leaves alone).
constexpr char kTooltipSet[] = "kp_tooltip_set";
constexpr char kTooltipBase[] = "kp_tooltip_base";
constexpr char kTooltipFromText[] = "kp_tooltip_from_text";
constexpr char kNameSet[] = "kp_accessible_name_set";
constexpr char kDescriptionSet[] = "kp_accessible_description_set";
constexpr char kWatched[] = "kp_tooltip_watched";
constexpr char kKeeperName[] = "kp_shortcut_tooltips";

// The tooltip QAction reports when none was set: its text with "..." and single '&' removed.
// Reproduced to recognise that case, because such a tooltip must follow the text when the
// language changes rather than stay frozen in the language it was first seen in.
QString derived_tooltip(QString text) {
  text.remove(QStringLiteral("..."));
  for (int i = 0; i < text.size(); ++i)
    if (text.at(i) == u'&') text.remove(i, 1);
  return text.trimmed();
}

QString without_markup(const QString& text) {
  return Qt::mightBeRichText(text) ? QTextDocumentFragment::fromHtml(text).toPlainText().trimmed()
                                   : text.trimmed();
}

// A label's text as a name: no markup, no accelerator, no trailing colon.
QString plain_widget_text(const QString& text) {
  QString plain = plain_action_text(without_markup(text));
  while (plain.endsWith(u':') || plain.endsWith(u'\uff1a')) plain.chop(1);
  return plain.trimmed();
}

QString with_shortcuts(const QString& base, const QString& keys) {
  //: An action's tooltip followed by its keyboard shortcuts, e.g. "Accept (A)".
  return QCoreApplication::translate("kp::ui::ActionTooltips", "%1 (%2)").arg(base, keys);
}

void refresh_tooltip(QAction* action) {
  const QString current = action->toolTip();
  const QVariant ours = action->property(kTooltipSet);
  QString base;
  bool from_text = false;
  if (ours.isValid() && ours.toString() == current) {
    from_text = action->property(kTooltipFromText).toBool();
    base = from_text ? QString() : action->property(kTooltipBase).toString();
  } else {
    from_text = current.isEmpty() || current == derived_tooltip(action->text()) ||
                current == derived_tooltip(action->iconText());
    base = current;
  }
  if (from_text) base = plain_action_text(action->text());
  if (base.isEmpty()) return;  // separators and unnamed actions have nothing to show

  const QString keys = shortcut_text(action->shortcuts());
  QString wanted = base;
  // An owner who already wrote the keys in brackets ("Play (Space)") needs no second copy.
  const bool has_keys =
      base.contains(u'(' + keys + u')') || base.contains(u'\uff08' + keys + u'\uff09');
  if (!keys.isEmpty() && !has_keys) wanted = with_shortcuts(base, keys);
  if (keys.isEmpty() && !ours.isValid()) return;
  action->setProperty(kTooltipBase, base);
  action->setProperty(kTooltipFromText, from_text);
  action->setProperty(kTooltipSet, wanted);
  action->setToolTip(wanted);  // emits changed(); the next pass finds its own value and stops
}

// The label a sighted user reads next to a control: its buddy, or its row label in a form.
QString label_for(QWidget* control) {
  for (QWidget* scope = control->parentWidget(); scope; scope = scope->parentWidget()) {
    for (QLabel* label : scope->findChildren<QLabel*>())
      if (label->buddy() == control) return plain_widget_text(label->text());
    if (auto* form = qobject_cast<QFormLayout*>(scope->layout()))
      if (auto* label = qobject_cast<QLabel*>(form->labelForField(control)))
        return plain_widget_text(label->text());
    if (scope->isWindow()) break;
  }
  return {};
}

bool needs_name(QWidget* widget) {
  if (widget->objectName().startsWith(QLatin1String("qt_"))) return false;  // Qt's own parts
  if (qobject_cast<QScrollBar*>(widget)) return false;
  if (qobject_cast<QAbstractSpinBox*>(widget->parentWidget()) ||
      qobject_cast<QComboBox*>(widget->parentWidget()))
    return false;  // the editor inside a spin box or combo box is named through its owner
  return qobject_cast<QAbstractButton*>(widget) || qobject_cast<QAbstractSlider*>(widget) ||
         qobject_cast<QAbstractSpinBox*>(widget) || qobject_cast<QComboBox*>(widget) ||
         qobject_cast<QLineEdit*>(widget);
}

// Sets a name or description only where it is empty or was ours, so an owner's choice stands.
void set_if_ours(QWidget* widget, const char* key, const QString& current, const QString& value,
                 void (QWidget::*setter)(const QString&)) {
  const QVariant ours = widget->property(key);
  if (!current.isEmpty() && !(ours.isValid() && ours.toString() == current)) return;
  if (value.isEmpty() || value == current) return;
  widget->setProperty(key, value);
  (widget->*setter)(value);
}

void refresh_accessibility(QWidget* widget) {
  if (!needs_name(widget)) return;
  const QString tooltip = without_markup(widget->toolTip());
  QString name = label_for(widget);
  if (name.isEmpty()) {
    if (auto* button = qobject_cast<QToolButton*>(widget); button && button->defaultAction())
      name = plain_action_text(button->defaultAction()->text());
  }
  // A name Qt already finds (a button's own text) is left to Qt; otherwise the tooltip names it.
  const QVariant ours = widget->property(kNameSet);
  const bool name_is_ours = ours.isValid() && ours.toString() == widget->accessibleName();
  if (name.isEmpty() && (widget->accessibleName().isEmpty() || name_is_ours)) {
    QAccessibleInterface* iface = QAccessible::queryAccessibleInterface(widget);
    const bool qt_has_name =
        !name_is_ours && iface && !iface->text(QAccessible::Name).trimmed().isEmpty();
    if (!qt_has_name) name = tooltip;
  }
  set_if_ours(widget, kNameSet, widget->accessibleName(), name, &QWidget::setAccessibleName);
  if (tooltip != widget->accessibleName())
    set_if_ours(widget, kDescriptionSet, widget->accessibleDescription(), tooltip,
                &QWidget::setAccessibleDescription);
}

void refresh_all(QWidget* root, QObject* keeper);

// Lives as a child of the root: redoes the work after a language change (once the widgets have
// retranslated themselves, hence the deferral) and whenever an action changes.
class ShortcutTooltipsKeeper : public QObject {
public:
  explicit ShortcutTooltipsKeeper(QWidget* root) : QObject(root), root_(root) {
    setObjectName(QString::fromLatin1(kKeeperName));
    root->installEventFilter(this);
  }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == root_ && event->type() == QEvent::LanguageChange)
      QTimer::singleShot(0, this, [this] {
        if (root_) refresh_all(root_, this);
      });
    return false;
  }

private:
  QPointer<QWidget> root_;
};

void refresh_all(QWidget* root, QObject* keeper) {
  for (QAction* action : reachable_actions(root)) {
    if (!action->property(kWatched).toBool()) {
      action->setProperty(kWatched, true);
      QObject::connect(action, &QAction::changed, keeper, [action] {
        refresh_tooltip(action);
        for (QObject* user : action->associatedObjects())
          if (auto* widget = qobject_cast<QWidget*>(user)) refresh_accessibility(widget);
      });
    }
    refresh_tooltip(action);
  }
  refresh_accessibility(root);
  for (QWidget* widget : root->findChildren<QWidget*>()) refresh_accessibility(widget);
}

}  // namespace

QString plain_action_text(const QString& text) {
  // Japanese menus put the accelerator in brackets after the word: "開く(&O)..." -> "開く".
  static const QRegularExpression bracketed_accelerator(
      QStringLiteral("\\s*[(\uff08]&[^&][)\uff09]"));
  QString source = text;
  source.remove(bracketed_accelerator);
  QString plain;
  plain.reserve(source.size());
  for (qsizetype i = 0; i < source.size(); ++i) {
    if (source.at(i) != u'&') {
      plain += source.at(i);
    } else if (i + 1 < source.size() && source.at(i + 1) == u'&') {
      plain += u'&';  // "&&" is a literal ampersand
      ++i;
    }
  }
  plain = plain.trimmed();
  if (plain.endsWith(QStringLiteral("..."))) plain.chop(3);
  if (plain.endsWith(u'\u2026')) plain.chop(1);
  return plain.trimmed();
}

QString shortcut_text(const QList<QKeySequence>& shortcuts) {
  QStringList parts;
  for (const QKeySequence& keys : shortcuts)
    if (!keys.isEmpty()) parts << keys.toString(QKeySequence::NativeText);
  return parts.join(QStringLiteral(", "));
}

QString action_description(const QAction& action) {
  if (!action.statusTip().isEmpty()) return action.statusTip();
  const QVariant ours = action.property(kTooltipSet);
  const bool tooltip_is_ours = ours.isValid() && ours.toString() == action.toolTip();
  if (tooltip_is_ours && action.property(kTooltipFromText).toBool()) return {};
  const QString tooltip =
      tooltip_is_ours ? action.property(kTooltipBase).toString() : action.toolTip();
  if (tooltip == derived_tooltip(action.text()) || tooltip == plain_action_text(action.text()))
    return {};
  return without_markup(tooltip);
}

QList<QAction*> reachable_actions(QWidget* root) {
  QList<QAction*> found;
  QSet<QAction*> seen;
  QList<QWidget*> pending{root};
  pending += root->findChildren<QWidget*>();
  QSet<QWidget*> visited;
  while (!pending.isEmpty()) {
    QWidget* widget = pending.takeFirst();
    if (!widget || visited.contains(widget)) continue;
    visited.insert(widget);
    for (QAction* action : widget->actions()) {
      if (seen.contains(action)) continue;
      seen.insert(action);
      found << action;
      if (auto* menu = action->menu<QMenu*>()) pending << menu;  // menus that are nobody's child
    }
  }
  return found;
}

int add_shortcuts_to_tooltips(QWidget* root) {
  if (!root) return 0;
  QObject* keeper =
      root->findChild<QObject*>(QString::fromLatin1(kKeeperName), Qt::FindDirectChildrenOnly);
  if (!keeper) keeper = new ShortcutTooltipsKeeper(root);
  refresh_all(root, keeper);
  return static_cast<int>(reachable_actions(root).size());
}

}  // namespace kp::ui
