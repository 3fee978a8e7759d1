// Autosave and recovery. The crash test runs this same binary in a child mode that keeps editing
// and autosaving; the parent kills it with SIGKILL in the middle of editing, recovers, and checks
// that nothing older than the last autosave the child reported is lost.
#include <cstdio>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QRandomGenerator>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "review/autosave.h"
#include "review/key_pose_model.h"

using namespace kp;
using namespace kp::ui;

namespace {

// The child's edits are a known sequence: key pose i is added at 0.25 * i and every third one is
// rejected, so the parent can tell exactly which edits a recovery holds.
double editTime(int i) {
  return 0.25 * i;
}

Session sessionOf(const KeyPoseModel& model) {
  Session s;
  s.music_path = "/data/music/会津磐梯山.wav";
  s.annotations = model.document();
  return s;
}

int runEditingChild(const QString& dir) {
  KeyPoseModel model;
  int snapshotCount = 0;
  SessionAutosave autosave([&] {
    snapshotCount = model.keyPoseCount();
    return sessionOf(model);
  });
  autosave.setRecoveryDirectory(dir + "/recovery");
  autosave.setSessionPath(dir + "/会津磐梯山.json");
  autosave.setIntervals(30000, 15);  // a short "burst is over" pause, so saves happen often
  autosave.watch(model.undoStack());
  QObject::connect(&autosave, &SessionAutosave::saved, [&] {
    std::printf("saved %d\n", snapshotCount);
    std::fflush(stdout);
  });
  for (int i = 1;; ++i) {  // edits until killed
    const int id = model.addKeyPose(editTime(i));
    if (i % 3 == 0) model.rejectKeyPose(id);
    QTest::qWait(int(QRandomGenerator::global()->bounded(1, 25)));
  }
}

}  // namespace

class TestAutosave : public QObject {
  Q_OBJECT
private slots:
  void savesAfterABurstOfEditsAndDiscardsOnCleanSave();
  void periodicSaveAndFailureReport();
  void recoveryIgnoresFilesOlderThanTheirSession();
  void killedWhileEditingLosesNothingOlderThanTheLastAutosave();
};

void TestAutosave::savesAfterABurstOfEditsAndDiscardsOnCleanSave() {
  QTemporaryDir dir;
  KeyPoseModel model;
  SessionAutosave autosave([&] { return sessionOf(model); });
  autosave.setRecoveryDirectory(dir.path());
  autosave.setIntervals(60000, 100);
  autosave.watch(model.undoStack());
  QSignalSpy saved(&autosave, &SessionAutosave::saved);
  for (int i = 0; i < 5; ++i) {  // a burst: each edit restarts the pause
    model.addKeyPose(i);
    QTest::qWait(30);
  }
  QCOMPARE(saved.count(), 0);
  QVERIFY(saved.wait(1000));
  QCOMPARE(saved.count(), 1);  // one save for the whole burst
  const QString path = saved.first().first().toString();
  QCOMPARE(path, autosave.recoveryPath());
  QVERIFY(QFileInfo(path).fileName().startsWith("untitled-"));
  const Session recovered = loadRecovery(path);
  QCOMPARE(recovered.annotations.key_poses().size(), std::size_t(5));
  QCOMPARE(recovered.recovery_of.value_or("x"), std::string());
  QCOMPARE(QString::fromStdString(recovered.music_path), QString("/data/music/会津磐梯山.wav"));
  // Nothing new: no save.
  QVERIFY(autosave.saveNow());
  QCOMPARE(saved.count(), 1);
  // Saving the session under a name moves the recovery file; a clean save removes it.
  model.addKeyPose(9);
  autosave.setSessionPath(dir.path() + "/踊り.json");
  QVERIFY(!QFileInfo::exists(path));
  QVERIFY(saved.wait(1000));
  QVERIFY(QFileInfo(autosave.recoveryPath()).fileName().startsWith("踊り-"));
  QVERIFY(QFileInfo::exists(autosave.recoveryPath()));
  autosave.discard();
  QVERIFY(!QFileInfo::exists(autosave.recoveryPath()));
  QVERIFY(findRecoveryFiles(dir.path()).isEmpty());
}

void TestAutosave::periodicSaveAndFailureReport() {
  QTemporaryDir dir;
  KeyPoseModel model;
  SessionAutosave autosave([&] { return sessionOf(model); });
  autosave.setRecoveryDirectory(dir.path());
  autosave.setIntervals(150, 60000);  // only the periodic timer can fire
  autosave.watch(model.undoStack());
  QSignalSpy saved(&autosave, &SessionAutosave::saved);
  model.addKeyPose(1.0);
  QVERIFY(saved.wait(2000));
  // A recovery folder that cannot be made: one failure signal, no crash.
  QFile blocker(dir.path() + "/file");
  QVERIFY(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  autosave.setRecoveryDirectory(dir.path() + "/file/sub");
  QSignalSpy failed(&autosave, &SessionAutosave::failed);
  model.addKeyPose(2.0);
  QVERIFY(!autosave.saveNow());
  QCOMPARE(failed.count(), 1);
  QVERIFY(autosave.hasUnsavedEdits());
}

void TestAutosave::recoveryIgnoresFilesOlderThanTheirSession() {
  QTemporaryDir dir;
  const QString session = dir.path() + "/s.json";
  KeyPoseModel model;
  SessionAutosave autosave([&] { return sessionOf(model); });
  autosave.setRecoveryDirectory(dir.path() + "/recovery");
  autosave.setSessionPath(session);
  autosave.watch(model.undoStack());
  write_session(session.toStdString(), sessionOf(model));
  QTest::qWait(20);
  model.addKeyPose(1.0);
  QVERIFY(autosave.saveNow());
  QList<RecoveryFile> found = findRecoveryFiles(dir.path() + "/recovery", session);
  QCOMPARE(found.size(), 1);
  QCOMPARE(found.first().sessionPath, QFileInfo(session).absoluteFilePath());
  QCOMPARE(findRecoveryFiles(dir.path() + "/recovery", dir.path() + "/other.json").size(), 0);
  // A junk file with the suffix is skipped, not offered.
  QFile junk(dir.path() + "/recovery/junk" + kRecoverySuffix);
  QVERIFY(junk.open(QIODevice::WriteOnly));
  junk.write("{not json");
  junk.close();
  QCOMPARE(findRecoveryFiles(dir.path() + "/recovery").size(), 1);
  // The session saved after the autosave: nothing to recover.
  QTest::qWait(20);
  write_session(session.toStdString(), sessionOf(model));
  QCOMPARE(findRecoveryFiles(dir.path() + "/recovery", session).size(), 0);
}

void TestAutosave::killedWhileEditingLosesNothingOlderThanTheLastAutosave() {
  for (int round = 0; round < 3; ++round) {
    QTemporaryDir dir;
    QProcess child;
    child.start(QCoreApplication::applicationFilePath(), {"--child-edit", dir.path()});
    QVERIFY(child.waitForStarted(10000));
    int lastSaved = 0, saves = 0;
    const int savesBeforeKill = 4 + round * 3;
    QByteArray pending;
    while (saves < savesBeforeKill) {
      QVERIFY2(child.waitForReadyRead(20000), "the child stopped reporting autosaves");
      pending += child.readAllStandardOutput();
      for (int nl; (nl = pending.indexOf('\n')) >= 0; pending.remove(0, nl + 1)) {
        const QByteArray line = pending.left(nl);
        if (line.startsWith("saved ")) {
          lastSaved = line.mid(6).toInt();
          ++saves;
        }
      }
    }
    QTest::qWait(int(QRandomGenerator::global()->bounded(0, 40)));  // mid-edit, mid-save maybe
    child.kill();  // SIGKILL: no clean-up of any kind
    QVERIFY(child.waitForFinished(10000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    // Reports already in the pipe count too: they were printed after their file was complete.
    pending += child.readAllStandardOutput();
    for (int nl; (nl = pending.indexOf('\n')) >= 0; pending.remove(0, nl + 1))
      if (pending.left(nl).startsWith("saved ")) lastSaved = pending.left(nl).mid(6).toInt();
    QVERIFY(lastSaved > 0);

    const QList<RecoveryFile> found =
        findRecoveryFiles(dir.path() + "/recovery", dir.path() + "/会津磐梯山.json");
    QCOMPARE(found.size(), 1);
    const Session recovered = loadRecovery(found.first().path);
    const std::vector<KeyPose>& keys = recovered.annotations.key_poses();
    qInfo("round %d: killed after %d autosaves; the last reported %d key poses, recovered %d",
          round, saves, lastSaved, int(keys.size()));
    QVERIFY2(
        int(keys.size()) >= lastSaved,
        qPrintable(QString("recovered %1, last autosave had %2").arg(keys.size()).arg(lastSaved)));
    for (int i = 1; i <= int(keys.size()); ++i) {
      const KeyPose& k = keys[i - 1];
      QCOMPARE(k.time_s, editTime(i));
      // The reject runs right after its add, with no event processing between them, so an
      // autosave holds both or neither.
      QCOMPARE(k.status, i % 3 == 0 ? KeyPoseStatus::Rejected : KeyPoseStatus::Added);
    }
  }
}

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc == 3 && QByteArray(argv[1]) == "--child-edit")
    return runEditingChild(QString::fromLocal8Bit(argv[2]));
  TestAutosave test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_autosave.moc"
