// keypose-studio's command line: --help and --version print and exit 0 without a display (the
// real binary, run with no DISPLAY), bad arguments exit 2 with one line, and positional files
// open by their kind: a .c3d as the motion (not as a session), a .wav as the music.
#include <QProcess>
#include <QProcessEnvironment>
#include <QSignalSpy>
#include <QtTest>

#include "main_window.h"
#include "review_session.h"
#include "studio_launcher.h"
#include "synthetic_performance.h"
#include "workspace/message_banner.h"

using namespace kp::ui;

class StudioLauncherTest : public QObject {
  Q_OBJECT

  // Runs the real keypose-studio with no display at all.
  static QProcess* runWithoutDisplay(const QStringList& arguments) {
    auto* p = new QProcess;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));
    p->setProcessEnvironment(env);
    p->start(QStringLiteral(KP_BIN_DIR "/keypose-studio"), arguments);
    p->waitForFinished(30000);
    return p;
  }

private slots:
  void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests")); }

  void helpAndVersionNeedNoDisplay() {
    for (const QString& flag : {QStringLiteral("--help"), QStringLiteral("-h")}) {
      std::unique_ptr<QProcess> p(runWithoutDisplay({flag}));
      QCOMPARE(p->exitStatus(), QProcess::NormalExit);
      QCOMPARE(p->exitCode(), 0);
      const QString out = QString::fromLocal8Bit(p->readAllStandardOutput());
      QVERIFY2(out.contains(QStringLiteral("keypose-studio")), qPrintable(out));
      for (const char* option : {"--audio", "--motion", "--lang", "--screenshot", "--version"})
        QVERIFY2(out.contains(QLatin1String(option)), option);
      QVERIFY(p->readAllStandardError().isEmpty());
    }
    std::unique_ptr<QProcess> p(runWithoutDisplay({QStringLiteral("--version")}));
    QCOMPARE(p->exitCode(), 0);
    const QString version = QString::fromLocal8Bit(p->readAllStandardOutput());
    QVERIFY2(version.startsWith(QStringLiteral("keypose-studio ")) && version.endsWith('\n'),
             qPrintable(version));
  }

  void badArgumentsExitTwoWithOneLine() {
    for (const QStringList& args : {QStringList{QStringLiteral("--frobnicate")},
                                    QStringList{QStringLiteral("--lang"), QStringLiteral("fr")},
                                    QStringList{QStringLiteral("--audio")}}) {
      std::unique_ptr<QProcess> p(runWithoutDisplay(args));
      QCOMPARE(p->exitCode(), 2);
      const QString err = QString::fromLocal8Bit(p->readAllStandardError());
      QCOMPARE(err.count('\n'), 1);
      QVERIFY2(err.startsWith(QStringLiteral("keypose-studio: ")), qPrintable(err));
    }
  }

  void positionalFilesOpenByTheirKind() {
    SyntheticPerformance perf(8.0, 100.0);
    StudioArguments parsed;
    QVERIFY(!parse_studio_arguments({QStringLiteral("keypose-studio"), perf.music, perf.motion},
                                    parsed));
    QCOMPARE(parsed.files, (QStringList{perf.music, perf.motion}));
    MainWindow window;
    window.setProperty("noDialogs", true);
    QSignalSpy finished(&window, &MainWindow::analysisFinished);
    open_studio_files(window, parsed);
    // The .c3d is the motion, not a session ("not valid JSON"); the .wav is the music.
    QCOMPARE(window.session()->motionPath(), perf.motion);
    QCOMPARE(window.session()->musicPath(), perf.music);
    QVERIFY(window.session()->path().isEmpty());
    QVERIFY2(finished.wait(120000), "the analysis never finished");
    QVERIFY(window.snapshot() && window.snapshot()->motion && window.snapshot()->audio);
  }

  void aMotionFileAloneOpensAsMotion() {
    SyntheticPerformance perf(6.0, 100.0, 5);
    StudioArguments parsed;
    QVERIFY(!parse_studio_arguments({QStringLiteral("keypose-studio"), perf.motion}, parsed));
    MainWindow window;
    window.setProperty("noDialogs", true);
    open_studio_files(window, parsed);
    QCOMPARE(window.session()->motionPath(), perf.motion);
    QVERIFY(window.session()->musicPath().isEmpty());
    QVERIFY(window.session()->path().isEmpty());
  }
};

QTEST_MAIN(StudioLauncherTest)
#include "test_studio_launcher.moc"
