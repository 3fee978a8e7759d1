// The workspace window on a real (synthetic) performance: files from the command line are opened
// and analysed in the background, the status bar shows the tempo the music was made with,
// clicking the timeline seeks, the documented keys are actions that do what they say, a bad file
// gives a message and not a crash, and playback without a sound device still moves the cursor.
#include <qcustomplot.h>
#include <QAction>
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QStatusBar>
#include <QtTest>

#include "analysed_window.h"
#include "main_window.h"
#include "playback/playback_clock.h"
#include "playback/transport.h"
#include "review/key_pose_model.h"
#include "synthetic_performance.h"
#include "time_cursor.h"
#include "timeline/key_pose_lane.h"
#include "timeline/timeline_widget.h"
#include "workspace/message_banner.h"
#include "workspace/status_summary.h"

using namespace kp::ui;

class WorkspaceWindowTest : public QObject {
  Q_OBJECT
  SyntheticPerformance* perf_ = nullptr;
  MainWindow* window_ = nullptr;

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
    perf_ = new SyntheticPerformance(20.0, 100.0);
    window_ = new MainWindow;
    window_->setProperty("noDialogs", true);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    window_->openFromCommandLine({}, perf_->music, perf_->motion);
    QVERIFY2(finished.wait(120000), "the analysis never finished");
  }
  void cleanupTestCase() {
    delete window_;
    delete perf_;
  }

  void opensBothFilesAndShowsTheTempo() {
    auto snapshot = window_->snapshot();
    QVERIFY(snapshot && snapshot->audio && snapshot->motion && snapshot->speeds);
    QCOMPARE(snapshot->motion->frame_rate, 120.0);
    // The music was made at 100 BPM; the status bar says so (to a tenth of a BPM, ±1 BPM).
    const double bpm = snapshot->result->beats.bpm;
    QVERIFY2(std::abs(bpm - 100.0) < 1.0, qPrintable(QString::number(bpm)));
    const QString tempo = window_->statusSummary()->tempoText();
    QVERIFY2(tempo.contains(QString::number(bpm, 'f', 1)), qPrintable(tempo));
    QVERIFY(tempo.contains(QStringLiteral("BPM")));
    QVERIFY(window_->statusSummary()->beatText().contains(
        QString::number(snapshot->result->beats.times_s.size())));
    QVERIFY(window_->review()->keyPoseCount() > 0);
  }

  void clickOnTheTimelineSeeks() {
    TimelineWidget* timeline = window_->timeline();
    timeline->replotNow();
    QCPAxisRect* lane = timeline->keyPoseLane()->rect();
    for (double target : {4.0, 12.5}) {
      const int x = timeline->xAt(target);
      const QPoint at(x, lane->top() - 40);  // in the lane above, clear of key poses
      QTest::mouseClick(timeline->plot(), Qt::LeftButton, {}, at);
      const double pixel = timeline->timeAt(x + 1) - timeline->timeAt(x);
      QVERIFY2(std::abs(window_->cursor()->time() - target) <= pixel,
               qPrintable(QString::number(window_->cursor()->time())));
    }
  }

  void documentedKeysAreActions() {
    const QList<QKeySequence> keys = {Qt::Key_Space,
                                      Qt::Key_Left,
                                      Qt::Key_Right,
                                      Qt::ALT | Qt::Key_Left,
                                      Qt::ALT | Qt::Key_Right,
                                      Qt::CTRL | Qt::Key_Left,
                                      Qt::CTRL | Qt::Key_Right,
                                      Qt::Key_PageUp,
                                      Qt::Key_PageDown,
                                      Qt::Key_A,
                                      Qt::Key_R,
                                      Qt::Key_Return,
                                      Qt::Key_Delete};
    for (const QKeySequence& k : keys) QVERIFY2(action_with(window_, k), qPrintable(k.toString()));
  }

  void keysMoveTheCursorAndReview() {
    TimeCursor* cursor = window_->cursor();
    auto snapshot = window_->snapshot();
    cursor->setTime(5.0);
    action_with(window_, Qt::Key_Right)->trigger();
    QCOMPARE(cursor->time(), 5.0 + 1.0 / 120.0);
    action_with(window_, Qt::ALT | Qt::Key_Left)->trigger();
    QVERIFY(std::abs(cursor->time() - (5.0 - 9.0 / 120.0)) < 1e-9);

    // PgDn: the first beat after the cursor.
    const auto& beats = snapshot->result->beats.times_s;
    action_with(window_, Qt::Key_PageDown)->trigger();
    const double after = *std::upper_bound(beats.begin(), beats.end(), 5.0 - 9.0 / 120.0 + 1e-4);
    QCOMPARE(cursor->time(), after);

    // Ctrl+Right lands on a key pose; A accepts it (and moves on); Delete removes one.
    KeyPoseModel* review = window_->review();
    cursor->setTime(0.0);
    action_with(window_, Qt::CTRL | Qt::Key_Right)->trigger();
    const double first = review->document().key_poses().front().time_s;
    QCOMPARE(cursor->time(), first);
    const int reviewed = review->reviewedCount();
    action_with(window_, Qt::Key_A)->trigger();
    QCOMPARE(review->reviewedCount(), reviewed + 1);
    QCOMPARE(review->document().key_poses().front().status, kp::KeyPoseStatus::Accepted);
    const int count = review->keyPoseCount();
    cursor->setTime(first);
    action_with(window_, Qt::Key_Delete)->trigger();
    QCOMPARE(review->keyPoseCount(), count - 1);
    action_with(window_, Qt::Key_Return)->trigger();  // adds one back at the cursor
    QCOMPARE(review->keyPoseCount(), count);
    QCOMPARE(review->document().key_poses().front().status, kp::KeyPoseStatus::Added);
  }

  void playbackWithoutSoundDeviceAdvances() {
    TimeCursor* cursor = window_->cursor();
    for (double rate : {1.0, 0.5}) {
      window_->transport()->setRate(rate);
      cursor->setTime(2.0);
      QElapsedTimer wall;
      wall.start();
      action_with(window_, Qt::Key_Space)->trigger();
      QVERIFY(window_->transport()->playing());
      QTRY_VERIFY_WITH_TIMEOUT(cursor->time() > 2.1, 10000);
      QTest::qWait(300);
      action_with(window_, Qt::Key_Space)->trigger();
      const double elapsed = wall.nsecsElapsed() / 1e9;
      QVERIFY(!window_->transport()->playing());
      // The cursor follows a clock, not a count of UI frames: it never runs ahead of the wall
      // clock times the rate, however slowly the machine draws.
      const double advanced = cursor->time() - 2.0;
      QVERIFY2(advanced > 0.1 * rate && advanced <= elapsed * rate + 0.02,
               qPrintable(QString("rate %1: %2 s in %3 s").arg(rate).arg(advanced).arg(elapsed)));
      const double t = cursor->time();
      QTest::qWait(100);
      QCOMPARE(cursor->time(), t);  // paused: it stays
    }
    window_->transport()->setRate(1.0);
  }

  void unreadableFileShowsAMessage() {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("broken.wav"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("this is not a RIFF file at all");
    f.close();
    QSignalSpy failed(window_, &MainWindow::analysisFailed);
    window_->openFile(bad);
    QVERIFY(failed.wait(30000));
    const QString text = window_->banner()->text();
    QVERIFY2(text.contains(QStringLiteral("broken.wav")), qPrintable(text));
    QCOMPARE(window_->banner()->kind(), MessageBanner::Kind::Error);
    QVERIFY(window_->isVisible());
  }
};

QTEST_MAIN(WorkspaceWindowTest)
#include "test_workspace_window.moc"
