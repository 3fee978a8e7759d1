// Hostile files through the application's open paths, as a user (File > Open, a drop, the
// command line, File > Import reference) gives them: each one shows an error in the banner that
// names the file, nothing terminates, and the window still analyses a good performance after
// them all. An exception escaping a slot shows in the banner too (GuardedApplication).
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <stdexcept>

#include "analysed_window.h"
#include "guarded_application.h"
#include "main_window.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "runner/analysis_runner.h"
#include "synthetic_performance.h"
#include "workspace/message_banner.h"

using namespace kp::ui;

class HostileFilesTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  MainWindow* window_ = nullptr;

  QString write(const QString& name, const QByteArray& bytes) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    f.write(bytes);
    return path;
  }
  // The banner shows an error naming `name` (within the time an analysis of a tiny file takes).
  bool bannerNames(const QString& name, int timeout_ms = 20000) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeout_ms) {
      MessageBanner* b = window_->banner();
      if (b->isVisible() && b->kind() == MessageBanner::Kind::Error && b->text().contains(name))
        return true;
      QTest::qWait(20);
    }
    qWarning("banner: %s", qPrintable(window_->banner()->text()));
    return false;
  }
  void clearBanner() { window_->banner()->hide(); }

private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
    window_ = new MainWindow;
    window_->setProperty("noDialogs", true);
    window_->recovery()->autosave()->setRecoveryDirectory(dir_.filePath("recovery"));
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
  }
  void cleanupTestCase() { delete window_; }

  // First: the window reads the motion before the music, so a broken motion opened before would
  // be the error shown.
  void musicThatCannotBeRead() {
    clearBanner();
    window_->openFromCommandLine({}, write("noise.wav", QByteArray(5000, '\x7f')), {});
    QVERIFY(bannerNames("noise.wav"));
  }

  void motionFilesThatCannotBeRead() {
    // The reported crash: a CSV of one space; then rows of infinities, a cut C3D header, zeros.
    const QByteArray c3d = [] {
      QFile f(QStringLiteral(KP_SHARED_DATA_DIR "/c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
      return f.open(QIODevice::ReadOnly) ? f.read(300) : QByteArray();
    }();
    const QList<QPair<QString, QByteArray>> files = {
        {"space.csv", " "},
        {"inf.csv", "A_x,A_y,A_z\ninf,inf,inf\ninf,inf,inf\n"},
        {"cut.c3d", c3d},
        {"zeros.bvh", QByteArray(4096, '\0')},
        {"empty.amc", ""}};
    for (const auto& [name, bytes] : files) {
      clearBanner();
      window_->openFile(write(name, bytes));
      QVERIFY2(bannerNames(name), qPrintable(name));
    }
  }

  void sessionsThatCannotBeRead() {
    const QList<QPair<QString, QByteArray>> files = {
        {"e400.json", R"({"schema": "keypose.session/1", "inputs": {"offset_s": 1e400}})"},
        {"deep.json", QByteArray(100000, '[')},
        {"utf16.json", QByteArray("\xFF\xFE{\0}\0", 6)},
        {"newer.json", R"({"schema": "keypose.session/9"})"}};
    for (const auto& [name, bytes] : files) {
      clearBanner();
      window_->openFile(write(name, bytes));
      QVERIFY2(bannerNames(name), qPrintable(name));
    }
    QDir(dir_.path()).mkpath("folder.json");
    clearBanner();
    window_->openFromCommandLine(dir_.filePath("folder.json"), {}, {});
    QVERIFY(bannerNames("is a folder"));
  }

  void referencesThatCannotBeImported() {
    const QByteArray head =
        "<ANNOTATION_DOCUMENT><TIME_ORDER><TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"1000\"/>"
        "</TIME_ORDER><TIER TIER_ID=\"t\"><ANNOTATION><ALIGNABLE_ANNOTATION TIME_SLOT_REF1=\"ts1\">"
        "<ANNOTATION_VALUE>";
    const QByteArray tail =
        "</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION></TIER></ANNOTATION_DOCUMENT>";
    const QList<QPair<QString, QByteArray>> files = {{"surrogate.eaf", head + "&#xD800;" + tail},
                                                     {"latin1.eaf", head + "caf\xE9" + tail},
                                                     {"e400.json", "{\"keyposes\": [1e400]}"},
                                                     {"dir.csv", ""}};
    QDir(dir_.path()).mkpath("dir.csv");
    for (const auto& [name, bytes] : files) {
      clearBanner();
      const QString path = name == "dir.csv" ? dir_.filePath(name) : write("ref_" + name, bytes);
      QVERIFY(!window_->importReference(path));
      QVERIFY2(bannerNames(name), qPrintable(name));
    }
  }

  void anExceptionEscapingASlotShowsInTheBanner() {
    auto* app = qobject_cast<GuardedApplication*>(qApp);
    QVERIFY(app);
    QSignalSpy caught(app, &GuardedApplication::exceptionCaught);
    clearBanner();
    QTimer::singleShot(0, window_, [] { throw std::runtime_error("thrown from a slot"); });
    QVERIFY(caught.wait(5000));
    QVERIFY(bannerNames("thrown from a slot"));
  }

  void theWindowStillAnalysesAGoodPerformance() {
    SyntheticPerformance good(8.0, 100.0);
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    window_->openFromCommandLine({}, good.music, good.motion);
    QVERIFY(finished.wait(180000));
    QVERIFY(window_->snapshot() && window_->snapshot()->result);
  }

  // A capture cut short (a copy that stopped half-way) opens, with a notice of what is missing,
  // as the command line warns.
  void aCutCaptureOpensWithANoticeOfWhatIsMissing() {
    SyntheticPerformance good(8.0, 100.0);
    QFile whole(good.motion);
    QVERIFY(whole.open(QIODevice::ReadOnly));
    const QByteArray bytes = whole.readAll();
    const QString cut = write("half.c3d", bytes.left(bytes.size() / 2));
    clearBanner();
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    window_->openFromCommandLine({}, {}, cut);
    QVERIFY(finished.wait(60000));
    MessageBanner* b = window_->banner();
    QVERIFY(b->isVisible());
    QCOMPARE(b->kind(), MessageBanner::Kind::Notice);
    QVERIFY2(b->text().contains("half.c3d") && b->text().contains("frames it declares"),
             qPrintable(b->text()));
  }

  // A master with a saved, reviewed session opens a broken file over it (File > Open, a drop):
  // the error names the file, and the session keeps its files, its review, its cleanness and its
  // undo history; Open Recent does not offer the broken file. Then the session is analysed again
  // from its own files, the decision still there.
  void aFileThatCannotBeReadLeavesAReviewedSessionAsItWas() {
    SyntheticPerformance good(8.0, 100.0);
    QSignalSpy finished(window_, &MainWindow::analysisFinished);
    window_->openFromCommandLine({}, good.music, good.motion);
    QVERIFY(finished.wait(180000));
    ReviewSession* session = window_->session();
    KeyPoseModel* review = window_->review();
    QVERIFY(!review->document().key_poses().empty());
    const int rejected = review->document().key_poses()[0].id;
    QVERIFY(review->rejectKeyPose(rejected));
    session->save(dir_.filePath("reviewed.json"));
    const QString motion = session->motionPath(), music = session->musicPath();
    const QString undo_text = session->undoStack()->undoText();
    const int steps = session->undoStack()->count();
    for (const QString& bad :
         {write("over.c3d", QByteArray(100, 'x')), write("over.wav", "not a RIFF file")}) {
      clearBanner();
      QSignalSpy failed(window_, &MainWindow::analysisFailed);
      window_->openFile(bad);
      QVERIFY(failed.wait(30000));
      QVERIFY(bannerNames(QFileInfo(bad).fileName()));
      QCOMPARE(session->motionPath(), motion);
      QCOMPARE(session->musicPath(), music);
      QVERIFY(!session->isDirty());
      QCOMPARE(session->undoStack()->undoText(), undo_text);
      QCOMPARE(session->undoStack()->count(), steps);
      QVERIFY(!session->undoStack()->canRedo());
      const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
      QVERIFY2(!recent.contains(QFileInfo(bad).absoluteFilePath()), qPrintable(recent.join(' ')));
      QTRY_VERIFY_WITH_TIMEOUT(
          !window_->runner()->busy() && window_->snapshot() && window_->snapshot()->motion, 60000);
      QCOMPARE(review->document().key_pose(rejected)->status, kp::KeyPoseStatus::Rejected);
    }
  }
};

int main(int argc, char** argv) {
  GuardedApplication app(argc, argv);
  HostileFilesTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_hostile_files.moc"
