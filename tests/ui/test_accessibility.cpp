// The studio's main window as a user of a screen reader, of the keyboard alone, or of large text
// meets it: every control has a name, every shortcut is in its tooltip and means one thing,
// every toolbar action can be reached without the mouse, and text follows the font scale.
// (Statuses and left/right told by more than colour are checked by the views' own tests.)
#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAccessible>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFontDatabase>
#include <QHash>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QScrollBar>
#include <QToolBar>
#include <QWidgetAction>
#include <QtTest>

#include "action_tooltips.h"
#include "main_window.h"
#include "preferences_dialog.h"

namespace {

// Where a widget is, for messages: "QSlider 'threshold' in ParameterPanel 'parameters'".
QString describe(const QWidget* widget) {
  QString out =
      QString::fromLatin1(widget->metaObject()->className()) + " '" + widget->objectName() + "'";
  if (const QWidget* parent = widget->parentWidget())
    out += QStringLiteral(" in ") + parent->metaObject()->className() + " '" +
           parent->objectName() + "'";
  return out;
}

bool is_qt_internal(const QWidget* widget) {
  return widget->objectName().startsWith(QLatin1String("qt_")) ||
         qobject_cast<const QScrollBar*>(widget) ||
         qobject_cast<const QAbstractSpinBox*>(widget->parentWidget()) ||
         qobject_cast<const QComboBox*>(widget->parentWidget());
}

bool is_control(const QWidget* widget) {
  return qobject_cast<const QAbstractButton*>(widget) ||
         qobject_cast<const QAbstractSlider*>(widget) ||
         qobject_cast<const QAbstractSpinBox*>(widget) || qobject_cast<const QComboBox*>(widget) ||
         qobject_cast<const QLineEdit*>(widget);
}

QList<QWidget*> controls_of(QWidget* root) {
  QList<QWidget*> out;
  for (QWidget* widget : root->findChildren<QWidget*>())
    if (is_control(widget) && !is_qt_internal(widget)) out << widget;
  return out;
}

}  // namespace

class AccessibilityTest : public QObject {
  Q_OBJECT
private slots:
  void init() {
    window_ = std::make_unique<kp::ui::MainWindow>();
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void everyControlHasAName() {
    QStringList unnamed;
    const QList<QWidget*> controls = controls_of(window_.get());
    QVERIFY(!controls.isEmpty());
    for (QWidget* widget : controls) {
      QAccessibleInterface* iface = QAccessible::queryAccessibleInterface(widget);
      if (!iface || iface->text(QAccessible::Name).trimmed().isEmpty()) unnamed << describe(widget);
    }
    QVERIFY2(unnamed.isEmpty(), qPrintable("controls without an accessible name:\n  " +
                                           unnamed.join(QStringLiteral("\n  "))));
  }

  void everyToolbarActionIsNamedAndReachableByKeyboard() {
    QStringList faults;
    for (QToolBar* toolbar : window_->findChildren<QToolBar*>()) {
      for (QAction* action : toolbar->actions()) {
        // A widget placed in the toolbar (QToolBar::addWidget) is checked as the controls it holds.
        if (action->isSeparator() || !action->isVisible() || qobject_cast<QWidgetAction*>(action))
          continue;
        QWidget* button = toolbar->widgetForAction(action);
        if (button && button->isVisible()) {
          QAccessibleInterface* iface = QAccessible::queryAccessibleInterface(button);
          if (!iface || iface->text(QAccessible::Name).trimmed().isEmpty())
            faults << describe(button) + " has no accessible name";
        }
        bool in_menu = false;
        for (QObject* user : action->associatedObjects())
          in_menu = in_menu || qobject_cast<QMenu*>(user);
        // Toolbar buttons take no keyboard focus: a key or a menu entry is the keyboard's way.
        if (!in_menu && action->shortcuts().isEmpty() && !action->menu<QMenu*>())
          faults << "'" + action->text() + "' in toolbar '" + toolbar->windowTitle() +
                        "' has neither a shortcut nor a menu entry";
      }
    }
    QVERIFY2(faults.isEmpty(), qPrintable(faults.join(QStringLiteral("\n  "))));
  }

  void everyShortcutIsInItsTooltip() {
    QStringList faults;
    for (QAction* action : kp::ui::reachable_actions(window_.get())) {
      const QString keys = kp::ui::shortcut_text(action->shortcuts());
      if (keys.isEmpty() || action->isSeparator()) continue;
      if (!action->toolTip().contains(keys))
        faults << "'" + action->text() + "' tooltip '" + action->toolTip() + "' lacks " + keys;
    }
    QVERIFY2(faults.isEmpty(),
             qPrintable("(does MainWindow call kp::ui::add_shortcuts_to_tooltips(this)?)\n  " +
                        faults.join(QStringLiteral("\n  "))));
  }

  // Two window-wide actions on one key: Qt runs neither ("Ambiguous shortcut overload").
  void noKeyMeansTwoThings() {
    QHash<QString, QString> owner;
    QStringList clashes;
    for (QAction* action : kp::ui::reachable_actions(window_.get())) {
      if (!action->isVisible() || !action->isEnabled()) continue;
      const Qt::ShortcutContext context = action->shortcutContext();
      if (context != Qt::WindowShortcut && context != Qt::ApplicationShortcut) continue;
      for (const QKeySequence& keys : action->shortcuts()) {
        const QString key = keys.toString(QKeySequence::PortableText);
        if (owner.contains(key) && owner[key] != action->text())
          clashes << key + ": '" + owner[key] + "' and '" + action->text() + "'";
        owner.insert(key, action->text());
      }
    }
    QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join(QStringLiteral("\n  "))));
  }

  // Large text for tired eyes: at 150 % every label and button is drawn 1.5 times as large.
  // A widget with a fixed font size of its own would stay small.
  void textFollowsTheFontScale() {
    const QFont before = QApplication::font();
    QHash<QWidget*, double> sizes;
    QList<QWidget*> texts = window_->findChildren<QWidget*>();
    texts.removeIf([](QWidget* w) {
      return !(qobject_cast<QLabel*>(w) || qobject_cast<QAbstractButton*>(w)) || is_qt_internal(w);
    });
    for (QWidget* widget : texts) sizes.insert(widget, QFontInfo(widget->font()).pointSizeF());
    kp::ui::apply_interface_font(150, QStringLiteral("en"));
    QCoreApplication::processEvents();  // widgets learn of the new font from a posted event
    QStringList fixed;
    for (QWidget* widget : texts) {
      const double after = QFontInfo(widget->font()).pointSizeF();
      if (after < sizes[widget] * 1.3)
        fixed << describe(widget) +
                     QStringLiteral(": %1 pt -> %2 pt").arg(sizes[widget]).arg(after);
    }
    QApplication::setFont(before);
    QCoreApplication::processEvents();
    QVERIFY2(fixed.isEmpty(),
             qPrintable("text that does not scale:\n  " + fixed.join(QStringLiteral("\n  "))));
    QVERIFY(!texts.isEmpty());
  }

private:
  std::unique_ptr<kp::ui::MainWindow> window_;
};

QTEST_MAIN(AccessibilityTest)
#include "test_accessibility.moc"
