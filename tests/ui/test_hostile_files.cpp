// Hostile files through the application's open paths, as a user (File > Open, a drop, the
// command line, File > Import reference) gives them: each one shows an error in the banner that
// names the file, nothing terminates, and the window still analyses a good performance after
// them all. An exception escaping a slot shows in the banner too (GuardedApplication).
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <stdexcept>

#include "analysed_window.h"
#include "guarded_application.h"
#include "main_window.h"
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
};

int main(int argc, char** argv) {
  GuardedApplication app(argc, argv);
  HostileFilesTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_hostile_files.moc"
