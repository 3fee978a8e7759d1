// The dance's structure in the workspace window, on a generated performance of repeated phrases
// (a tuning seed): the Structure lane draws one bar per primitive with its class label, the
// Primitives dock (View > Primitives) lists one row per class with its count and spread and each
// occurrence under it, and clicking an occurrence moves the shared cursor to its start (a class:
// to its typical example), as a master uses them.
#include <QAction>
#include <QDockWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include "main_window.h"
#include "structure/primitives_panel.h"
#include "structure/structure_resolver.h"
#include "synth/structure_set.h"
#include "time_cursor.h"
#include "timeline/structure_lane.h"
#include "timeline/timeline_widget.h"
#include "workspace/session_recovery.h"

using namespace kp::ui;

class PrimitivesDockTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  kp::synth::Performance truth_;
  MainWindow* window_ = nullptr;

private slots:
  void initTestCase() {
    const kp::synth::SynthSettings s =
        kp::synth::phrase_set(1, 507, kp::synth::PhraseSetKind::Steady, 30.0).front();
    truth_ = kp::synth::synthesize_performance(s);
    const auto files = kp::synth::write_performance(truth_, dir_.path().toStdString(),
                                                    kp::synth::MotionFormat::C3d);
    window_ = new MainWindow;
    window_->setProperty("noDialogs", true);
    window_->recovery()->autosave()->setRecoveryDirectory(dir_.filePath(QStringLiteral("rec")));
    window_->resize(1500, 950);
    window_->show();
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    window_->openFromCommandLine({}, QString::fromStdString(files.music),
                                 QString::fromStdString(files.c3d));
    QVERIFY(finished.wait(180000));
  }
  void cleanupTestCase() { delete window_; }

  void structureLaneShowsEveryPrimitiveWithItsLabel() {
    // Shown: the classes of the primitives between the master's key poses (none edited yet, so
    // the detection's own).
    window_->structure()->resolveNow();
    const kp::DanceStructure& st = *window_->structure()->structure();
    QCOMPARE(st.text, window_->snapshot()->result->structure.text);
    QVERIFY(st.occurrences.size() + 2 >= truth_.primitives.size());
    QVERIFY(st.classes.size() >= 3);
    StructureLane* lane = window_->timeline()->structureLane();
    QCOMPARE(lane->barCount(), int(st.occurrences.size()));
    // The label drawn on each bar is the structure string's word for it.
    const QStringList words = QString::fromStdString(st.text).split(QLatin1Char(' '));
    for (int i = 0; i < lane->barCount(); ++i) QCOMPARE(lane->labelAt(i), words[i]);
    const kp::PrimitiveOccurrence& o = st.occurrences[2];
    QCOMPARE(lane->occurrenceAt(0.5 * (o.start_s + o.end_s)), 2);
    QCOMPARE(lane->occurrenceAt(-1.0), -1);
  }

  void dockListsTheClassesAndAClickMovesTheCursor() {
    auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("primitives"));
    QVERIFY(dock);
    QVERIFY(!dock->isVisible());  // out of the way until asked for
    dock->toggleViewAction()->trigger();
    QVERIFY(QTest::qWaitForWindowExposed(dock));
    QTreeWidget* tree = window_->primitivesPanel()->tree();
    const kp::DanceStructure& st = *window_->structure()->structure();
    QCOMPARE(tree->topLevelItemCount(), int(st.classes.size()));
    for (int c = 0; c < tree->topLevelItemCount(); ++c) {
      QTreeWidgetItem* row = tree->topLevelItem(c);
      QCOMPARE(row->text(0), QString::fromStdString(st.classes[std::size_t(c)].label));
      QCOMPARE(row->text(1).toInt(), int(st.classes[std::size_t(c)].occurrences.size()));
      QCOMPARE(row->childCount(), int(st.classes[std::size_t(c)].occurrences.size()));
      QVERIFY(!row->icon(0).isNull());
    }
    // A repeated class: open it and click its second occurrence.
    int repeated = -1;
    for (int c = 0; c < tree->topLevelItemCount() && repeated < 0; ++c)
      if (tree->topLevelItem(c)->childCount() > 1) repeated = c;
    QVERIFY(repeated >= 0);
    QTreeWidgetItem* row = tree->topLevelItem(repeated);
    tree->expandItem(row);
    tree->scrollToItem(row->child(1));
    QTest::qWait(50);
    const QRect r = tree->visualItemRect(row->child(1));
    QVERIFY(r.isValid());
    window_->cursor()->setTime(0.0);
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, r.center());
    const int occurrence = st.classes[std::size_t(repeated)].occurrences[1];
    QCOMPARE(window_->cursor()->time(), st.occurrences[std::size_t(occurrence)].start_s);
    // The class row goes to the typical example: from the occurrence, Left goes up to its class
    // and Return opens it, as with the keyboard alone.
    QCOMPARE(tree->currentItem(), row->child(1));
    QTest::keyClick(tree, Qt::Key_Left);
    QCOMPARE(tree->currentItem(), row);
    QTest::keyClick(tree, Qt::Key_Return);
    const int typical = st.classes[std::size_t(repeated)].typical;
    QCOMPARE(window_->cursor()->time(), st.occurrences[std::size_t(typical)].start_s);
  }
};

QTEST_MAIN(PrimitivesDockTest)
#include "test_primitives_dock.moc"
