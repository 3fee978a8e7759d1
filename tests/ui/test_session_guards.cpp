// What stands between a master and a lost decision, in the workspace window on a generated
// performance: closing with unsaved changes asks (and Cancel keeps the window and the edits);
// keys go where the focus is (Return in a threshold spin box changes the value, adds no key
// pose; Ctrl+Z in the note field undoes its text, in the offset box the offset; Escape gives the
// keys back to the timeline);
// and the undo history walks back and forth across review edits and threshold changes, every
// state exactly as it was. Clocks set beyond what a session file takes are kept within it.
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "analysed_window.h"
#include "dialog_answerer.h"
#include "main_window.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "synthetic_performance.h"
#include "time_cursor.h"
#include "timeline/timeline_widget.h"
#include "tuning/parameter_panel.h"
#include "workspace/key_pose_panel.h"
#include "workspace/session_recovery.h"

using namespace kp;
using namespace kp::ui;

namespace {

constexpr int kAnalysisTimeoutMs = 180000;

QDoubleSpinBox* spin_of(ParameterPanel& panel, const std::string& key) {
  const ParameterSpec* spec = find_parameter_spec(key);
  const QString name = QCoreApplication::translate("kp::ParameterSpec", spec->label.c_str());
  for (QDoubleSpinBox* spin : panel.findChildren<QDoubleSpinBox*>())
    if (spin->accessibleName() == name) return spin;
  return nullptr;
}

// One state of the undo walk: the review and the thresholds.
struct State {
  AnnotationDocument document;
  Parameters parameters;
};

// The decisions of a document, its detections with their ids, and its beats.
bool same_review(const AnnotationDocument& a, const AnnotationDocument& b) {
  auto reviewed = [](const AnnotationDocument& d) {
    std::vector<KeyPose> out;
    for (const KeyPose& k : d.key_poses())
      if (k.reviewed()) out.push_back(k);
    return out;
  };
  // The detected key poses with their ids: a threshold changed and changed back (undone) gives
  // the ids it had, which an archivist's exports carry.
  auto detected = [](const AnnotationDocument& d) {
    std::vector<std::pair<int, double>> out;
    for (const KeyPose& k : d.key_poses())
      if (!k.reviewed()) out.emplace_back(k.id, k.time_s);
    return out;
  };
  // Beats: the times, and every edited one whole (a detected beat that a re-run drops and the
  // next brings back may come back with another id).
  auto beats = [](const AnnotationDocument& d) {
    std::vector<Beat> out;
    for (Beat b : d.beats()) {
      if (!b.edited) b.id = 0;
      out.push_back(b);
    }
    return out;
  };
  const bool same = reviewed(a) == reviewed(b) && detected(a) == detected(b) &&
                    a.deleted_key_poses() == b.deleted_key_poses() && beats(a) == beats(b);
  if (!same)
    qWarning("reviewed %d/%d, detected %d/%d, tombstones %d/%d, beats %d/%d",
             int(reviewed(a).size()), int(reviewed(b).size()), int(detected(a).size()),
             int(detected(b).size()), int(a.deleted_key_poses().size()),
             int(b.deleted_key_poses().size()), int(a.beats().size()), int(b.beats().size()));
  return same;
}

}  // namespace

class SessionGuardsTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  SyntheticPerformance* perf_ = nullptr;
  MainWindow* window_ = nullptr;

private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
    perf_ = new SyntheticPerformance(20.0, 100.0, 5);
    window_ = new MainWindow;
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QVERIFY2(open_analysed(*window_, *perf_, dir_.filePath(QStringLiteral("recovery"))),
             "the analysis never finished");
    window_->setProperty("noDialogs", false);  // the prompts are what these tests are about
    window_->session()->save(dir_.filePath(QStringLiteral("guards.json")));
    QVERIFY(window_->review()->keyPoseCount() >= 6);
  }
  void cleanupTestCase() {
    window_->setProperty("noDialogs", true);
    delete window_;
    delete perf_;
  }

  void titleShowsTheSessionAndItsUnsavedMarker() {
    QVERIFY(window_->windowTitle().startsWith(QStringLiteral("guards.json[*]")));
    QVERIFY(!window_->isWindowModified());
    window_->review()->acceptKeyPose(window_->review()->idAtRow(0));
    QVERIFY(window_->isWindowModified());
    window_->session()->undoStack()->undo();
    QVERIFY(!window_->isWindowModified());  // back to the saved state
  }

  void closingWithUnsavedChangesAsksAndCancelKeepsEverything() {
    KeyPoseModel* review = window_->review();
    const int id = review->idAtRow(1);
    review->rejectKeyPose(id);
    {
      DialogAnswerer cancel(QStringLiteral("unsavedChanges"), QMessageBox::Cancel);
      QCloseEvent close;
      QApplication::sendEvent(window_, &close);
      QVERIFY(cancel.shown());
      QVERIFY(!close.isAccepted());
    }
    QVERIFY(window_->isVisible());
    QCOMPARE(review->document().key_pose(id)->status, KeyPoseStatus::Rejected);
    QVERIFY(window_->session()->isDirty());
    {
      // Quit (Ctrl+Q) asks the same; Save saves, then the window may close.
      DialogAnswerer save(QStringLiteral("unsavedChanges"), QMessageBox::Save);
      QCloseEvent close;
      QApplication::sendEvent(window_, &close);
      QVERIFY(save.shown());
      QVERIFY(close.isAccepted());
    }
    QVERIFY(!window_->session()->isDirty());
    const Session saved = read_session(window_->session()->path().toStdString());
    QCOMPARE(saved.annotations.key_pose(id)->status, KeyPoseStatus::Rejected);
    window_->show();
  }

  void returnInAThresholdSpinBoxChangesTheValueAndAddsNoKeyPose() {
    ParameterPanel* panel = window_->parameterPanel();
    window_->findChild<QDockWidget*>(QStringLiteral("thresholds"))->show();
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_));
    QDoubleSpinBox* spin = spin_of(*panel, "hands.stop_ratio");
    QVERIFY(spin);
    spin->setFocus(Qt::TabFocusReason);
    QTRY_VERIFY(spin->hasFocus());
    const int key_poses = window_->review()->keyPoseCount();
    const int reviewed = window_->review()->reviewedCount();
    const int steps = window_->session()->undoStack()->count();
    const double before = spin->value();
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    spin->selectAll();
    const QString typed = QString::number(before + 0.02, 'f', spin->decimals());
    QTest::keyClicks(spin, typed);
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(spin->value(), typed.toDouble());
    QCOMPARE(window_->session()->parameters().get("hands.stop_ratio"), typed.toDouble());
    QCOMPARE(window_->session()->undoStack()->count(), steps + 1);
    // A, R and Delete are the box's too: they change no key pose.
    QTest::keyClick(spin, Qt::Key_A);
    QTest::keyClick(spin, Qt::Key_Delete);
    QVERIFY2(finished.wait(kAnalysisTimeoutMs), "the re-run never finished");
    QCOMPARE(window_->review()->keyPoseCount(), key_poses);
    QCOMPARE(window_->review()->reviewedCount(), reviewed);
    // Escape gives the keys back to the timeline, where Return adds a key pose.
    QTest::keyClick(spin, Qt::Key_Escape);
    QTRY_VERIFY(window_->timeline()->hasFocus());
    window_->session()->undoStack()->undo();  // the threshold back
    QVERIFY2(finished.wait(kAnalysisTimeoutMs), "the re-run after undo never finished");
  }

  void ctrlZInTheNoteFieldUndoesItsTextNotTheReview() {
    KeyPoseModel* review = window_->review();
    const KeyPose first = review->document().key_poses()[0];
    window_->cursor()->setTime(first.time_s);
    auto* note = window_->keyPosePanel()->findChild<QLineEdit*>();
    QVERIFY(note);
    QTRY_VERIFY(note->isEnabled());
    review->acceptKeyPose(first.id);  // something the window's Ctrl+Z would undo
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_));
    const int steps = window_->session()->undoStack()->count();
    note->setFocus(Qt::TabFocusReason);
    QTRY_VERIFY(note->hasFocus());
    note->clear();
    QTest::keyClicks(note, QStringLiteral("arms"));
    QTest::keyClick(note, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(note->text() != QStringLiteral("arms"));  // the field's own undo
    QCOMPARE(window_->session()->undoStack()->count(), steps);
    QCOMPARE(review->document().key_pose(first.id)->status, KeyPoseStatus::Accepted);
    QTest::keyClick(note, Qt::Key_Escape);
    QTRY_VERIFY(window_->timeline()->hasFocus());
    window_->session()->undoStack()->undo();
  }

  // The offset typed and Return: Ctrl+Z there takes the offset back (the box's value is the
  // session's), and Ctrl+Y puts it again; typing not committed is the box's own to undo.
  void ctrlZInTheOffsetBoxUndoesTheOffset() {
    ReviewSession* session = window_->session();
    QDoubleSpinBox* offset = nullptr;
    for (QDoubleSpinBox* spin : window_->findChildren<QDoubleSpinBox*>())
      if (spin->accessibleName() == QStringLiteral("Music offset in milliseconds")) offset = spin;
    QVERIFY(offset);
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_));
    const double before = session->offset();
    offset->setFocus(Qt::TabFocusReason);
    QTRY_VERIFY(offset->hasFocus());
    offset->selectAll();
    QTest::keyClicks(offset, QStringLiteral("40"));
    QTest::keyClick(offset, Qt::Key_Return);
    QTRY_COMPARE(session->offset(), before + 0.040);
    QTest::keyClick(offset, Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE(session->offset(), before);
    QTest::keyClick(offset, Qt::Key_Y, Qt::ControlModifier);
    QTRY_COMPARE(session->offset(), before + 0.040);
    // Typing not committed yet (no Return): Ctrl+Z takes the typing back, not a session step.
    const int steps = session->undoStack()->index();
    offset->selectAll();
    QTest::keyClicks(offset, QStringLiteral("5"));
    QTest::keyClick(offset, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(session->undoStack()->index(), steps);
    QCOMPARE(session->offset(), before + 0.040);
    session->undoStack()->undo();
    QTest::keyClick(offset, Qt::Key_Escape);
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    QVERIFY(finished.wait(kAnalysisTimeoutMs));
  }

  void undoWalksBackAndForthAcrossEditsAndThresholdChanges() {
    ReviewSession* session = window_->session();
    KeyPoseModel* review = window_->review();
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    std::vector<State> states{{review->document(), session->parameters()}};
    const int base = session->undoStack()->index();
    const auto record = [&] { states.push_back({review->document(), session->parameters()}); };
    const auto rerun_done = [&] { return finished.wait(kAnalysisTimeoutMs); };

    int detected = 0;
    for (const KeyPose& k : review->document().key_poses())
      if (!detected && k.status == KeyPoseStatus::Detected) detected = k.id;
    QVERIFY(review->acceptKeyPose(detected));
    record();
    Parameters p = session->parameters();
    p.set("com.stop_ratio", p.get("com.stop_ratio") * 1.15);
    session->setParameters(p, session->preset());
    QVERIFY2(rerun_done(), "re-run 1");
    record();
    review->deleteKeyPose(review->document().key_poses().back().id);
    record();
    const int added = review->addKeyPose(review->document().key_poses()[2].time_s + 0.2);
    QVERIFY(added > 0);
    record();
    p.set("rule.beat_window", p.get("rule.beat_window") * 0.85);
    session->setParameters(p, session->preset());
    QVERIFY2(rerun_done(), "re-run 2");
    record();
    QCOMPARE(session->undoStack()->index() - base, int(states.size()) - 1);  // one step each

    const auto threshold_step = [&](std::size_t from, std::size_t to) {
      return !(states[from].parameters == states[to].parameters);
    };
    // Back, checking every state; a threshold step re-runs the analysis first.
    for (std::size_t i = states.size() - 1; i > 0; --i) {
      session->undoStack()->undo();
      if (threshold_step(i, i - 1)) QVERIFY2(rerun_done(), "re-run after undo");
      QVERIFY2(session->parameters() == states[i - 1].parameters, qPrintable(QString::number(i)));
      QVERIFY2(same_review(review->document(), states[i - 1].document),
               qPrintable(QStringLiteral("undo to state %1").arg(i - 1)));
    }
    // And forth again.
    for (std::size_t i = 1; i < states.size(); ++i) {
      session->undoStack()->redo();
      if (threshold_step(i - 1, i)) QVERIFY2(rerun_done(), "re-run after redo");
      QVERIFY(session->parameters() == states[i].parameters);
      QVERIFY2(same_review(review->document(), states[i].document),
               qPrintable(QStringLiteral("redo to state %1").arg(i)));
    }
  }

  // A researcher tries asking all three limbs to stop, and takes it back: every key pose comes back
  // with the id it had (the ids an archivist's exports carry), those the trial dropped too.
  void aThresholdTriedAndUndoneGivesBackTheKeyPoseIds() {
    ReviewSession* session = window_->session();
    KeyPoseModel* review = window_->review();
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    const auto poses = [&] {
      std::vector<std::pair<int, double>> out;
      for (const KeyPose& k : review->document().key_poses()) out.emplace_back(k.id, k.time_s);
      return out;
    };
    const auto before = poses();
    Parameters p = session->parameters();
    p.set("rule.min_limbs", 3.0);
    session->setParameters(p, session->preset());
    QVERIFY2(finished.wait(kAnalysisTimeoutMs), "re-run");
    std::size_t dropped = 0;
    for (const auto& [id, t] : before)
      if (!review->document().key_pose(id)) ++dropped;
    QVERIFY2(dropped > 0, "the trial threshold drops no key pose: the test shows nothing");
    session->undoStack()->undo();
    QVERIFY2(finished.wait(kAnalysisTimeoutMs), "re-run after undo");
    QCOMPARE(poses(), before);
  }

  // Clocks beyond what a session file takes (an estimate applied again and again on poor data)
  // are kept within it, so the session saved with them opens again.
  void clocksBeyondWhatASessionTakesAreKeptWithinIt() {
    ReviewSession* session = window_->session();
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    session->setClocks({5000.0, -4000.0});
    QCOMPARE(session->clocks(), (TimeMapping{kMaxOffsetS, -kMaxDriftPpm}));
    const QString path = dir_.filePath(QStringLiteral("far_clocks.json"));
    session->save(path);
    const Session saved = read_session(path.toStdString());
    QCOMPARE(saved.offset_s, kMaxOffsetS);
    QCOMPARE(saved.drift_ppm, -kMaxDriftPpm);
    session->setOffset(-1e9);
    QCOMPARE(session->clocks().offset_s, -kMaxOffsetS);
    QVERIFY(finished.count() > 0 || finished.wait(kAnalysisTimeoutMs));
  }
};

QTEST_MAIN(SessionGuardsTest)
#include "test_session_guards.moc"
