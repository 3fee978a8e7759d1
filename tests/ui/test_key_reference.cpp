// The key reference lists exactly the actions a window has, under the menus they live in, with
// their current keys; the dialog shows them, filters them and follows changes.
#include <QAction>
#include <QApplication>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>
#include <QTreeWidget>
#include <QtTest>

#include "action_tooltips.h"
#include "key_reference_dialog.h"
#include "main_window.h"

using kp::ui::KeyReferenceGroup;

namespace {

// A window shaped like the studio's: menus with a submenu, a toolbar, and shortcut-only actions
// on the window and on a named view.
struct SampleWindow {
  QMainWindow window;
  QAction* open = nullptr;
  QAction* accept = nullptr;
  QAction* reject = nullptr;

  SampleWindow() {
    QMenu* file = window.menuBar()->addMenu(QStringLiteral("&File"));
    open = file->addAction(QStringLiteral("&Open..."));
    open->setShortcut(QKeySequence(QStringLiteral("Ctrl+O")));
    open->setStatusTip(QStringLiteral("Open music and motion"));
    file->addAction(QStringLiteral("Export PDF"));  // no shortcut: not a key to learn
    file->addSeparator();
    QMenu* recent = file->addMenu(QStringLiteral("&Recent"));
    recent->addAction(QStringLiteral("Clear recent"))
        ->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+R")));
    QAction* hidden = file->addAction(QStringLiteral("Hidden"));
    hidden->setShortcut(QKeySequence(QStringLiteral("Ctrl+H")));
    hidden->setVisible(false);  // an invisible action's shortcut does nothing

    QMenu* edit = window.menuBar()->addMenu(QStringLiteral("&Edit"));
    QAction* redo = edit->addAction(QStringLiteral("&Redo"));
    redo->setShortcuts(
        {QKeySequence(QStringLiteral("Ctrl+Y")), QKeySequence(QStringLiteral("Ctrl+Shift+Z"))});
    accept = edit->addAction(QStringLiteral("&Accept"));
    accept->setShortcut(QKeySequence(Qt::Key_A));
    accept->setToolTip(QStringLiteral("Accept the selected key pose"));

    QToolBar* toolbar = window.addToolBar(QStringLiteral("Review"));
    toolbar->addAction(accept);  // in a menu too: listed once, under Edit
    reject = toolbar->addAction(QStringLiteral("Reject"));
    reject->setShortcut(QKeySequence(Qt::Key_R));

    auto* next_frame = new QAction(QStringLiteral("Next frame"), &window);
    next_frame->setShortcut(QKeySequence(Qt::Key_Right));
    window.addAction(next_frame);

    auto* timeline = new QWidget(&window);
    timeline->setAccessibleName(QStringLiteral("Timeline"));
    window.setCentralWidget(timeline);
    auto* fit = new QAction(QStringLiteral("Zoom to fit"), timeline);
    fit->setShortcut(QKeySequence(QStringLiteral("Ctrl+0")));
    timeline->addAction(fit);
  }
};

QStringList titles(const QList<KeyReferenceGroup>& groups) {
  QStringList out;
  for (const auto& group : groups) out << group.title;
  return out;
}

const kp::ui::KeyReferenceEntry* find_entry(const QList<KeyReferenceGroup>& groups,
                                            const QString& action) {
  for (const auto& group : groups)
    for (const auto& entry : group.entries)
      if (entry.action == action) return &entry;
  return nullptr;
}

int count_entries(const QList<KeyReferenceGroup>& groups, const QString& action) {
  int n = 0;
  for (const auto& group : groups)
    for (const auto& entry : group.entries) n += entry.action == action;
  return n;
}

QStringList visible_rows(const QTreeWidget& tree) {
  QStringList rows;
  for (int g = 0; g < tree.topLevelItemCount(); ++g)
    for (int r = 0; r < tree.topLevelItem(g)->childCount(); ++r) {
      const QTreeWidgetItem* row = tree.topLevelItem(g)->child(r);
      if (!row->isHidden() && !tree.topLevelItem(g)->isHidden()) rows << row->text(0);
    }
  return rows;
}

}  // namespace

class KeyReferenceTest : public QObject {
  Q_OBJECT
private slots:
  void groupsFollowMenusThenToolbarsAndViews() {
    SampleWindow sample;
    const auto groups = kp::ui::key_reference(&sample.window);
    QCOMPARE(titles(groups),
             (QStringList{"File", "File > Recent", "Edit", "Other keys", "Review", "Timeline"}));
    QCOMPARE(groups[0].entries.size(), 1);  // Open only: no keyless, hidden or separator rows
    QCOMPARE(groups[0].entries[0].action, QStringLiteral("Open"));
    QCOMPARE(groups[0].entries[0].keys,
             QKeySequence(QStringLiteral("Ctrl+O")).toString(QKeySequence::NativeText));
    QCOMPARE(groups[0].entries[0].description, QStringLiteral("Open music and motion"));
    QCOMPARE(groups[1].entries[0].action, QStringLiteral("Clear recent"));
    QCOMPARE(count_entries(groups, "Accept"), 1);
    QCOMPARE(groups[2].entries[1].action, QStringLiteral("Accept"));
    QCOMPARE(find_entry(groups, "Reject")->keys, QStringLiteral("R"));
    QCOMPARE(find_entry(groups, "Next frame")->keys,
             QKeySequence(Qt::Key_Right).toString(QKeySequence::NativeText));
    QCOMPARE(find_entry(groups, "Zoom to fit")->keys,
             QKeySequence(QStringLiteral("Ctrl+0")).toString(QKeySequence::NativeText));
    QVERIFY(!find_entry(groups, "Hidden"));
    QVERIFY(!find_entry(groups, "Export PDF"));
  }

  void everyShortcutIsListed() {
    const auto redo = [] {
      SampleWindow sample;
      return *find_entry(kp::ui::key_reference(&sample.window), "Redo");
    }();
    const QString ctrl_y =
        QKeySequence(QStringLiteral("Ctrl+Y")).toString(QKeySequence::NativeText);
    const QString ctrl_shift_z =
        QKeySequence(QStringLiteral("Ctrl+Shift+Z")).toString(QKeySequence::NativeText);
    QCOMPARE(redo.keys, ctrl_y + ", " + ctrl_shift_z);
  }

  // The description is what the tooltip says, not the keys the tooltip pass appended to it.
  void descriptionsDoNotRepeatTheKeys() {
    SampleWindow sample;
    kp::ui::add_shortcuts_to_tooltips(&sample.window);
    QCOMPARE(sample.accept->toolTip(), QStringLiteral("Accept the selected key pose (A)"));
    QCOMPARE(sample.reject->toolTip(), QStringLiteral("Reject (R)"));
    const auto groups = kp::ui::key_reference(&sample.window);
    QCOMPARE(find_entry(groups, "Accept")->description,
             QStringLiteral("Accept the selected key pose"));
    QCOMPARE(find_entry(groups, "Reject")->description, QString());
  }

  void dialogShowsFiltersAndFollowsChanges() {
    SampleWindow sample;
    kp::ui::KeyReferenceDialog dialog(&sample.window);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    const QStringList all = visible_rows(*dialog.tree());
    for (const char* action : {"Open", "Clear recent", "Redo", "Accept", "Reject", "Next frame",
                               "Zoom to fit", "Move a key pose freely", "Turn round the dancer"})
      QVERIFY2(all.contains(action), action);

    dialog.set_filter(QStringLiteral("ctrl+o"));
    QCOMPARE(visible_rows(*dialog.tree()), QStringList{"Open"});
    dialog.set_filter(QStringLiteral("shift"));  // matches keys and gestures alike
    const QStringList shifted = visible_rows(*dialog.tree());
    QVERIFY(shifted.contains("Redo") && shifted.contains("Move a key pose freely"));
    QVERIFY(!shifted.contains("Open"));
    dialog.set_filter(QString());

    sample.open->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+O")));
    dialog.hide();
    dialog.show();
    dialog.set_filter(
        QKeySequence(QStringLiteral("Ctrl+Shift+O")).toString(QKeySequence::NativeText));
    QCOMPARE(visible_rows(*dialog.tree()), QStringList{"Open"});
  }

  void sourceWindowMayCloseFirst() {
    auto* sample = new SampleWindow;
    kp::ui::KeyReferenceDialog dialog(&sample->window);
    delete sample;
    dialog.rebuild();  // only the mouse gestures remain
    QCOMPARE(dialog.tree()->topLevelItemCount(), kp::ui::mouse_reference().size());
  }

  // Everything the studio's window can do by key is in its reference.
  void studioWindowShortcutsAreAllListed() {
    kp::ui::MainWindow window;
    const auto groups = kp::ui::key_reference(&window);
    for (QAction* action : kp::ui::reachable_actions(&window)) {
      if (action->shortcuts().isEmpty() || !action->isVisible() || action->isSeparator()) continue;
      const QString name = kp::ui::plain_action_text(action->text());
      QVERIFY2(find_entry(groups, name), qPrintable(name + " is missing from the key reference"));
    }
  }
};

QTEST_MAIN(KeyReferenceTest)
#include "test_key_reference.moc"
