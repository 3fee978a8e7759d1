// Shortcuts appear in tooltips and stay right through later changes of keys, texts and language;
// controls get accessible names from their labels, actions or tooltips; owners' choices stand.
#include <QAccessible>
#include <QAction>
#include <QApplication>
#include <QFormLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtTest>

#include "action_tooltips.h"
#include "language.h"

using kp::ui::add_shortcuts_to_tooltips;
using kp::ui::plain_action_text;

namespace {

QString native(const char* keys) {
  return QKeySequence(QString::fromLatin1(keys)).toString(QKeySequence::NativeText);
}

QString accessible_name(QWidget* widget) {
  return QAccessible::queryAccessibleInterface(widget)->text(QAccessible::Name);
}

// A widget that retranslates its action the way the studio's views do.
class TranslatedView : public QWidget {
public:
  TranslatedView() {
    action = new QAction(this);
    action->setShortcut(QKeySequence(QStringLiteral("F1")));
    addAction(action);
    retranslate();
  }
  QAction* action;

protected:
  void changeEvent(QEvent* event) override {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
  }

private:
  void retranslate() {
    action->setText(QCoreApplication::translate("kp::ui::KeyReferenceDialog", "Keys and Mouse"));
  }
};

}  // namespace

class ActionTooltipsTest : public QObject {
  Q_OBJECT
private slots:
  void plainText() {
    QCOMPARE(plain_action_text("&Open..."), QStringLiteral("Open"));
    QCOMPARE(plain_action_text("R&&D"), QStringLiteral("R&D"));
    QCOMPARE(plain_action_text("Save\u2026"), QStringLiteral("Save"));
    QCOMPARE(plain_action_text("開く(&O)..."), QStringLiteral("開く"));
    QCOMPARE(plain_action_text("採用（&A）"), QStringLiteral("採用"));
    QCOMPARE(kp::ui::shortcut_text({QKeySequence(QStringLiteral("Ctrl+Z")), QKeySequence()}),
             native("Ctrl+Z"));
  }

  void shortcutIsAppendedOnce() {
    QWidget window;
    auto* accept = new QAction(QStringLiteral("&Accept"), &window);
    accept->setShortcut(QKeySequence(Qt::Key_A));
    window.addAction(accept);
    auto* plain = new QAction(QStringLiteral("Export"), &window);  // no keys: left as it is
    window.addAction(plain);
    QCOMPARE(add_shortcuts_to_tooltips(&window), 2);
    QCOMPARE(accept->toolTip(), QStringLiteral("Accept (A)"));
    QCOMPARE(plain->toolTip(), QStringLiteral("Export"));
    add_shortcuts_to_tooltips(&window);
    QCOMPARE(accept->toolTip(), QStringLiteral("Accept (A)"));
  }

  void laterChangesAreFollowed() {
    QWidget window;
    auto* undo = new QAction(QStringLiteral("Undo"), &window);
    undo->setShortcut(QKeySequence(QStringLiteral("Ctrl+Z")));
    window.addAction(undo);
    add_shortcuts_to_tooltips(&window);
    QCOMPARE(undo->toolTip(), "Undo (" + native("Ctrl+Z") + ")");

    undo->setShortcuts(
        {QKeySequence(QStringLiteral("Ctrl+Z")), QKeySequence(QStringLiteral("Alt+Backspace"))});
    QCOMPARE(undo->toolTip(), "Undo (" + native("Ctrl+Z") + ", " + native("Alt+Backspace") + ")");
    undo->setText(QStringLiteral("元に戻す"));  // a tooltip that came from the text follows it
    QCOMPARE(undo->toolTip(),
             "元に戻す (" + native("Ctrl+Z") + ", " + native("Alt+Backspace") + ")");
    undo->setToolTip(QStringLiteral("Undo the last edit"));  // an owner's tooltip gets the keys too
    QCOMPARE(undo->toolTip(),
             "Undo the last edit (" + native("Ctrl+Z") + ", " + native("Alt+Backspace") + ")");
    undo->setShortcuts(QList<QKeySequence>{});
    QCOMPARE(undo->toolTip(), QStringLiteral("Undo the last edit"));
  }

  void ownTooltipWithKeysIsLeftAlone() {
    QWidget window;
    auto* play = new QAction(QStringLiteral("Play"), &window);
    play->setShortcut(QKeySequence(Qt::Key_Space));
    play->setToolTip("Play or pause (" + native("Space") + ")");
    window.addAction(play);
    add_shortcuts_to_tooltips(&window);
    QCOMPARE(play->toolTip(), "Play or pause (" + native("Space") + ")");
  }

  void actionsInMenusAndToolbarsAreReached() {
    QWidget window;
    auto* layout = new QVBoxLayout(&window);
    auto* toolbar = new QToolBar(&window);
    layout->addWidget(toolbar);
    QAction* reject = toolbar->addAction(QStringLiteral("Reject"));
    reject->setShortcut(QKeySequence(Qt::Key_R));
    auto* menu = new QMenu(QStringLiteral("Review"));  // nobody's child: reached via its action
    QAction* next = menu->addAction(QStringLiteral("Next"));
    next->setShortcut(QKeySequence(Qt::Key_N));
    toolbar->addAction(menu->menuAction());
    add_shortcuts_to_tooltips(&window);
    QCOMPARE(reject->toolTip(), QStringLiteral("Reject (R)"));
    QCOMPARE(next->toolTip(), QStringLiteral("Next (N)"));
    QCOMPARE(toolbar->widgetForAction(reject)->toolTip(), QStringLiteral("Reject (R)"));
    delete menu;
  }

  void languageChangeIsFollowed() {
    kp::ui::Language language;
    QVERIFY(language.set(QStringLiteral("en")));
    TranslatedView view;
    add_shortcuts_to_tooltips(&view);
    QCOMPARE(view.action->toolTip(), QStringLiteral("Keys and Mouse (F1)"));
    QVERIFY(language.set(QStringLiteral("ja")));
    QTRY_COMPARE(view.action->toolTip(), QStringLiteral("キーとマウス (F1)"));
    QVERIFY(language.set(QStringLiteral("en")));
    QTRY_COMPARE(view.action->toolTip(), QStringLiteral("Keys and Mouse (F1)"));
  }

  void controlsGetNames() {
    QWidget window;
    auto* form = new QFormLayout(&window);
    auto* threshold = new QSlider(Qt::Horizontal);
    auto* threshold_label = new QLabel(QStringLiteral("&Threshold:"));
    threshold_label->setBuddy(threshold);
    form->addRow(threshold_label, threshold);
    auto* offset = new QDoubleSpinBox;  // no label at all: only its tooltip says what it is
    offset->setToolTip(QStringLiteral("Music offset in seconds"));
    form->addRow(offset);
    auto* fit = new QToolButton;  // icon only
    fit->setToolTip(QStringLiteral("Zoom to fit"));
    form->addRow(fit);
    auto* play = new QPushButton(QStringLiteral("Play"));  // Qt names it from its text
    play->setToolTip(QStringLiteral("Play the music from the cursor"));
    form->addRow(play);
    auto* mine = new QSpinBox;
    mine->setAccessibleName(QStringLiteral("Mine"));
    mine->setToolTip(QStringLiteral("Not a name"));
    form->addRow(QStringLiteral("Label:"), mine);

    QVERIFY(accessible_name(offset).isEmpty());  // the faults being fixed
    QVERIFY(accessible_name(fit).isEmpty());
    add_shortcuts_to_tooltips(&window);
    QCOMPARE(accessible_name(threshold), QStringLiteral("Threshold"));
    QCOMPARE(accessible_name(offset), QStringLiteral("Music offset in seconds"));
    QCOMPARE(accessible_name(fit), QStringLiteral("Zoom to fit"));
    QCOMPARE(fit->accessibleDescription(), QString());  // the name already says it
    QCOMPARE(play->accessibleName(), QString());
    QCOMPARE(accessible_name(play), QStringLiteral("Play"));
    QCOMPARE(play->accessibleDescription(), QStringLiteral("Play the music from the cursor"));
    QCOMPARE(mine->accessibleName(), QStringLiteral("Mine"));
    QCOMPARE(mine->accessibleDescription(), QStringLiteral("Not a name"));

    threshold_label->setText(QStringLiteral("&Seuil :"));  // as after a language change
    offset->setToolTip(QStringLiteral("Décalage de la musique"));
    add_shortcuts_to_tooltips(&window);
    QCOMPARE(accessible_name(threshold), QStringLiteral("Seuil"));
    QCOMPARE(accessible_name(offset), QStringLiteral("Décalage de la musique"));
  }
};

QTEST_MAIN(ActionTooltipsTest)
#include "test_action_tooltips.moc"
