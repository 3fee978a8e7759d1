// A master's review, walked the way a master works, on one generated performance: open; accept,
// reject, move, add, delete; save; close; reopen; change two thresholds and undo one; the program
// killed in the middle of an edit; restarted with the session's path on the command line. After
// every step the decisions must be exactly those the master made: nothing lost, nothing
// resurrected (the deleted key pose above all), no undo step or dirty state the master did not
// cause, no recovery file left by a clean exit.
//
// The kill is real: the test binary runs itself as a child process (KP_JOURNEY_CHILD), which
// edits, waits for its autosave, and is then sent SIGKILL.
#include <csignal>

#include <QDir>
#include <QDoubleSpinBox>
#include <QProcess>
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
#include "tuning/parameter_panel.h"
#include "workspace/session_recovery.h"

using namespace kp;
using namespace kp::ui;

namespace {

constexpr int kAnalysisTimeoutMs = 180000;

// What the master decided: every key pose that is not merely detected, and the tombstones.
struct Decisions {
  std::vector<KeyPose> reviewed;
  std::vector<int> deleted;
  bool operator==(const Decisions&) const = default;
};

Decisions decisions_of(const AnnotationDocument& d) {
  Decisions out;
  for (const KeyPose& k : d.key_poses())
    if (k.reviewed() || !k.note.empty()) out.reviewed.push_back(k);
  for (const DeletedKeyPose& t : d.deleted_key_poses()) out.deleted.push_back(t.id);
  std::sort(out.deleted.begin(), out.deleted.end());
  return out;
}

std::vector<double> detected_times(const AnnotationDocument& d) {
  std::vector<double> times;
  for (const KeyPose& k : d.key_poses())
    if (!k.reviewed() && k.note.empty()) times.push_back(k.time_s);
  return times;
}

QString describe(const Decisions& d) {
  QStringList parts;
  for (const KeyPose& k : d.reviewed)
    parts << QStringLiteral("%1:%2@%3")
                 .arg(k.id)
                 .arg(QString::fromUtf8(key_pose_status_key(k.status).data()))
                 .arg(k.time_s, 0, 'f', 3);
  for (int id : d.deleted) parts << QStringLiteral("%1:deleted").arg(id);
  return parts.join(' ');
}

// The first key pose still only detected, from index `from` on (0 when none).
int detected_at(const AnnotationDocument& d, std::size_t from) {
  for (std::size_t i = from; i < d.key_poses().size(); ++i)
    if (d.key_poses()[i].status == KeyPoseStatus::Detected) return d.key_poses()[i].id;
  return 0;
}

bool near_any_key_pose(const AnnotationDocument& d, double t, double window) {
  for (const KeyPose& k : d.key_poses())
    if (std::abs(k.time_s - t) <= window) return true;
  return false;
}

QDoubleSpinBox* spin_of(ParameterPanel& panel, const std::string& key) {
  const ParameterSpec* spec = find_parameter_spec(key);
  const QString name = QCoreApplication::translate("kp::ParameterSpec", spec->label.c_str());
  for (QDoubleSpinBox* spin : panel.findChildren<QDoubleSpinBox*>())
    if (spin->accessibleName() == name) return spin;
  return nullptr;
}

int recovery_files(const QString& dir) {
  return int(QDir(dir).entryList({QStringLiteral("*.keypose-recovery")}, QDir::Files).size());
}

void use_test_settings() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
}

// The child process: opens the session, makes two decisions, waits until they are autosaved,
// says which they were on stdout, and waits to be killed.
int run_child() {
  use_test_settings();
  MainWindow window;
  window.setProperty("noDialogs", true);
  window.recovery()->autosave()->setRecoveryDirectory(qEnvironmentVariable("KP_JOURNEY_RECOVERY"));
  window.recovery()->autosave()->setIntervals(60000, 50);
  window.show();
  QSignalSpy finished(&window, &MainWindow::analysisFinished);
  window.openFromCommandLine(qEnvironmentVariable("KP_JOURNEY_SESSION"), {}, {});
  if (!finished.wait(kAnalysisTimeoutMs)) return 3;
  KeyPoseModel* review = window.review();
  const int accept = detected_at(review->document(), 0);
  const int remove = detected_at(review->document(), review->rowOfId(accept) + 1);
  if (!accept || !remove) return 4;
  QSignalSpy autosaved(window.recovery()->autosave(), &SessionAutosave::saved);
  review->acceptKeyPose(accept);
  review->deleteKeyPose(remove);
  if (!autosaved.wait(10000)) return 5;
  std::printf("AUTOSAVED %d %d\n", accept, remove);
  std::fflush(stdout);
  return QCoreApplication::exec();  // until SIGKILL
}

}  // namespace

class ReviewJourneyTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  SyntheticPerformance* perf_ = nullptr;
  QString session_, recovery_;

  // A window as a master gets it: dialogs on, autosaving into the test's folder.
  std::unique_ptr<MainWindow> window() {
    auto w = std::make_unique<MainWindow>();
    w->recovery()->autosave()->setRecoveryDirectory(recovery_);
    w->recovery()->autosave()->setIntervals(60000, 50);
    w->show();
    return w;
  }

  bool openSession(MainWindow& w) {
    QSignalSpy finished(&w, &MainWindow::analysisFinished);
    w.openFromCommandLine(session_, {}, {});
    return finished.wait(kAnalysisTimeoutMs);
  }

private slots:
  void initTestCase() {
    use_test_settings();
    perf_ = new SyntheticPerformance(24.0, 96.0, 11);
    session_ = dir_.filePath(QStringLiteral("review.json"));
    recovery_ = dir_.filePath(QStringLiteral("recovery"));
    // The session the journey starts from: the performance analysed and saved once.
    MainWindow first;
    QVERIFY2(open_analysed(first, *perf_, recovery_), "the analysis never finished");
    first.session()->save(session_);
    QVERIFY(first.review()->keyPoseCount() >= 8);
  }
  void cleanupTestCase() { delete perf_; }

  void journey() {
    Decisions expected;
    double deleted_time = 0.0;
    std::vector<double> detected_before;
    qInfo("| step | decisions expected | decisions found | undo steps | dirty |");
    const auto report = [&](const char* step, MainWindow& w) {
      const Decisions found = decisions_of(w.review()->document());
      qInfo("| %s | %s | %s | %d | %s |", step, qPrintable(describe(expected)),
            qPrintable(describe(found)), int(w.session()->undoStack()->count()),
            w.session()->isDirty() ? "yes" : "no");
      return found;
    };
    {
      auto w = window();
      QVERIFY2(openSession(*w), "the session's analysis never finished");
      // A clean open: nothing to undo, nothing unsaved, no recovery file.
      QCOMPARE(w->session()->undoStack()->count(), 0);
      QVERIFY(!w->session()->isDirty());
      QVERIFY(!w->isWindowModified());
      QTest::qWait(200);  // longer than the autosave's idle interval
      QCOMPARE(recovery_files(recovery_), 0);
      QCOMPARE(report("open", *w), expected);

      KeyPoseModel* review = w->review();
      const AnnotationDocument& d = review->document();
      const int accepted = d.key_poses()[0].id, rejected = d.key_poses()[1].id,
                moved = d.key_poses()[2].id, deleted = d.key_poses()[4].id;
      const double moved_to = d.key_pose(moved)->time_s + 0.05;
      deleted_time = d.key_pose(deleted)->time_s;
      const double added_at =
          0.5 * (d.key_poses()[5].time_s + d.key_poses()[6].time_s);  // between two detections
      QVERIFY(review->acceptKeyPose(accepted));
      QVERIFY(review->rejectKeyPose(rejected));
      QVERIFY(review->moveKeyPose(moved, moved_to));
      const int added = review->addKeyPose(added_at);
      QVERIFY(review->deleteKeyPose(deleted));
      QCOMPARE(w->session()->undoStack()->count(), 5);
      QVERIFY(w->session()->isDirty());
      QVERIFY(w->isWindowModified());
      expected = decisions_of(d);
      QCOMPARE(int(expected.reviewed.size()), 4);
      QCOMPARE(expected.deleted, std::vector<int>{deleted});
      QCOMPARE(d.key_pose(added)->status, KeyPoseStatus::Added);
      QCOMPARE(report("accept, reject, move, add, delete", *w), expected);
      detected_before = detected_times(d);

      // Save (Ctrl+S), then close: no prompt, no recovery file left.
      QAction* save = action_with(w.get(), QKeySequence::Save);
      QVERIFY(save);
      save->trigger();
      QVERIFY(!w->session()->isDirty());
      QVERIFY(!w->isWindowModified());
      QCOMPARE(report("save", *w), expected);
      DialogAnswerer unexpected(QStringLiteral("unsavedChanges"), QMessageBox::Cancel);
      QVERIFY(w->close());
      QVERIFY(!unexpected.shown());
      QCOMPARE(recovery_files(recovery_), 0);
    }
    {
      // Reopen: the same decisions (the deleted key pose still deleted), clean, no undo step.
      auto w = window();
      QVERIFY2(openSession(*w), "the reopened session's analysis never finished");
      QCOMPARE(report("reopen", *w), expected);
      QCOMPARE(detected_times(w->review()->document()), detected_before);
      QVERIFY(!near_any_key_pose(w->review()->document(), deleted_time, 0.02));
      QCOMPARE(w->session()->undoStack()->count(), 0);
      QVERIFY(!w->session()->isDirty());
      QTest::qWait(200);
      QCOMPARE(recovery_files(recovery_), 0);

      // Two thresholds changed in the panel: each one undo step, each re-run keeps every
      // decision.
      ParameterPanel* panel = w->parameterPanel();
      const Parameters original = w->session()->parameters();
      QSignalSpy finished(w.get(), &MainWindow::analysisFinished);
      QDoubleSpinBox* hands = spin_of(*panel, "hands.stop_ratio");
      QDoubleSpinBox* window_spin = spin_of(*panel, "rule.beat_window");
      QVERIFY(hands && window_spin);
      hands->setValue(hands->value() * 1.1);
      QVERIFY2(finished.wait(kAnalysisTimeoutMs), "the first re-run never finished");
      QCOMPARE(w->session()->undoStack()->count(), 1);
      QCOMPARE(report("threshold 1 (hands.stop_ratio)", *w), expected);
      window_spin->setValue(window_spin->value() * 0.9);
      QVERIFY2(finished.wait(kAnalysisTimeoutMs), "the second re-run never finished");
      QCOMPARE(w->session()->undoStack()->count(), 2);
      QCOMPARE(report("threshold 2 (rule.beat_window)", *w), expected);
      QVERIFY(w->session()->parameters() != original);

      // Ctrl+Z twice: the thresholds and the detection they gave are back, decisions untouched.
      QAction* undo = action_with(w.get(), QKeySequence::Undo);
      QVERIFY(undo);
      undo->trigger();
      QVERIFY2(finished.wait(kAnalysisTimeoutMs), "the re-run after undo never finished");
      undo->trigger();
      QVERIFY2(finished.wait(kAnalysisTimeoutMs), "the second re-run after undo never finished");
      QVERIFY(w->session()->parameters() == original);
      QVERIFY(panel->parameters() == original);
      QCOMPARE(report("undo, undo", *w), expected);
      QCOMPARE(detected_times(w->review()->document()), detected_before);
      QVERIFY(!w->session()->isDirty());  // back where it was saved
      QVERIFY(w->close());
    }
    {
      // Killed in the middle of an edit (after its autosave, before any save).
      QProcess child;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert(QStringLiteral("KP_JOURNEY_CHILD"), QStringLiteral("1"));
      env.insert(QStringLiteral("KP_JOURNEY_SESSION"), session_);
      env.insert(QStringLiteral("KP_JOURNEY_RECOVERY"), recovery_);
      child.setProcessEnvironment(env);
      child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
      child.start(QCoreApplication::applicationFilePath(), {});
      QVERIFY(child.waitForStarted());
      QByteArray said;
      QElapsedTimer waited;
      waited.start();
      while (!said.contains('\n') && waited.elapsed() < kAnalysisTimeoutMs &&
             child.state() == QProcess::Running) {
        child.waitForReadyRead(500);
        said += child.readAllStandardOutput();
      }
      QVERIFY2(said.startsWith("AUTOSAVED"), said.constData());
      const QList<QByteArray> ids = said.trimmed().split(' ');
      const int child_accepted = ids.value(1).toInt(), child_deleted = ids.value(2).toInt();
      ::kill(pid_t(child.processId()), SIGKILL);
      QVERIFY(child.waitForFinished(10000));
      QCOMPARE(recovery_files(recovery_), 1);

      // Restarted with the session's path: recovery is offered first, and every decision is
      // back, the master's earlier ones and the two made before the kill.
      auto w = window();
      DialogAnswerer recover(QStringLiteral("recoverSession"), QMessageBox::NoButton,
                             QStringLiteral("&Recover"));
      QVERIFY2(openSession(*w), "the recovered session's analysis never finished");
      QVERIFY(recover.shown());
      const AnnotationDocument& d = w->review()->document();
      QVERIFY(d.key_pose(child_accepted));
      QCOMPARE(d.key_pose(child_accepted)->status, KeyPoseStatus::Accepted);
      QVERIFY(!d.key_pose(child_deleted));
      Decisions after_crash = expected;
      after_crash.reviewed.clear();
      for (const KeyPose& k : d.key_poses())
        if (k.id != child_accepted && (k.reviewed() || !k.note.empty()))
          after_crash.reviewed.push_back(k);
      after_crash.deleted = decisions_of(d).deleted;
      std::vector<int> expected_deleted = expected.deleted;
      expected_deleted.push_back(child_deleted);
      std::sort(expected_deleted.begin(), expected_deleted.end());
      QCOMPARE(after_crash.deleted, expected_deleted);
      QCOMPARE(after_crash.reviewed, expected.reviewed);
      QVERIFY(!near_any_key_pose(d, deleted_time, 0.02));  // the first deletion, still deleted
      expected = decisions_of(d);
      QCOMPARE(report("SIGKILL, restart with the session's path, recover", *w), expected);
      QVERIFY(w->session()->isDirty());  // recovered edits are not in the file yet
      // Saved now, the recovery file goes.
      action_with(w.get(), QKeySequence::Save)->trigger();
      QCOMPARE(recovery_files(recovery_), 0);
      QVERIFY(w->close());
    }
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (qEnvironmentVariableIsSet("KP_JOURNEY_CHILD")) return run_child();
  ReviewJourneyTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_review_journey.moc"
