#include "studio_launcher.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>

#include <cstdio>

#include "interface_preferences.h"
#include "language.h"
#include "main_window.h"
#include "preferences_dialog.h"
#include "review_session.h"

namespace kp::ui {
namespace {

constexpr const char* kProgram = "keypose-studio";

void print(std::FILE* stream, const QString& text) {
  std::fputs(text.toLocal8Bit().constData(), stream);
}

}  // namespace

std::optional<int> parse_studio_arguments(const QStringList& arguments, StudioArguments& parsed) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Keypose Studio: find and review the key poses of a dance from its music and motion "
      "capture.\nFiles are opened by their kind: music (WAV, FLAC, ...), motion capture (C3D, "
      "BVH, ASF/AMC) or a session (.json)."));
  const QCommandLineOption help({"h", "help"}, QStringLiteral("Print this help and exit."));
  const QCommandLineOption version("version", QStringLiteral("Print the version and exit."));
  const QCommandLineOption audio({"a", "audio"}, QStringLiteral("Music file to open."), "FILE");
  const QCommandLineOption motion({"m", "motion"}, QStringLiteral("Motion capture file to open."),
                                  "FILE");
  const QCommandLineOption lang("lang", QStringLiteral("Interface language: ja or en."), "LANG");
  const QCommandLineOption screenshot(
      "screenshot", QStringLiteral("Save a PNG of the window once analysed, then exit."), "PNG");
  parser.addOptions({help, version, audio, motion, lang, screenshot});
  parser.addPositionalArgument("files",
                               QStringLiteral("Music, motion capture or session files to open."),
                               "[SESSION.json | FILE...]");
  if (!parser.parse(arguments)) {
    print(stderr, QStringLiteral("%1: %2 (try %1 --help)\n").arg(kProgram, parser.errorText()));
    return 2;
  }
  if (parser.isSet(help)) {
    // QCommandLineParser names the program from the QCoreApplication, which does not exist yet.
    QString text = parser.helpText();
    text.replace(QStringLiteral("<executable_name>"), QString::fromLatin1(kProgram));
    print(stdout, text);
    return 0;
  }
  if (parser.isSet(version)) {
    print(stdout, QStringLiteral("%1 %2\n").arg(kProgram, QStringLiteral(KP_VERSION_STRING)));
    return 0;
  }
  if (parser.isSet(lang) && parser.value(lang) != "ja" && parser.value(lang) != "en") {
    print(stderr, QStringLiteral("%1: --lang must be ja or en\n").arg(kProgram));
    return 2;
  }
  parsed.files = parser.positionalArguments();
  parsed.audio = parser.value(audio);
  parsed.motion = parser.value(motion);
  parsed.lang = parser.value(lang);
  parsed.screenshot = parser.value(screenshot);
  return std::nullopt;
}

void open_studio_files(MainWindow& window, const StudioArguments& arguments) {
  window.openFromCommandLine({}, arguments.audio, arguments.motion);
  for (const QString& file : arguments.files) window.openFile(file);
}

int run_studio(QApplication& app, const StudioArguments& arguments) {
  QApplication::setApplicationName(QStringLiteral("Keypose Studio"));
  QApplication::setOrganizationName(QStringLiteral("Keypose"));
  QApplication::setApplicationVersion(QStringLiteral(KP_VERSION_STRING));

  // What File > Preferences chose last time, unless --lang says otherwise for this run.
  InterfacePreferences preferences;
  Language language;
  const QString code = preferences.startLanguage(arguments.lang);
  if (code != "ja" && code != "en") {
    std::fprintf(stderr, "keypose-studio: --lang must be ja or en\n");
    return 2;
  }
  language.set(code);
  // Japanese glyphs for kanji from the start
  apply_interface_font(preferences.startTextPercent(), language.current());

  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/keypose-studio.svg")));
  MainWindow window;
  const bool taking_screenshot = !arguments.screenshot.isEmpty();
  // A screenshot run must never wait for a person: no dialogs.
  window.setProperty("noDialogs", taking_screenshot);
  QObject::connect(&window, &MainWindow::preferencesRequested, &window,
                   [&language, &window, &preferences] {
                     PreferencesDialog dialog(language, &window, &preferences);
                     dialog.exec();
                   });
  window.show();

  // With --screenshot: once the first analysis has finished (or failed: the picture then shows
  // the message) and the event loop has painted it; at once when there is nothing to analyse.
  const QString shot_path = arguments.screenshot;
  auto take = [&window, &app, shot_path] {
    QTimer::singleShot(100, &window, [&window, &app, shot_path] {
      const bool ok = window.grab().save(shot_path, "PNG");
      if (!ok) std::fprintf(stderr, "keypose-studio: cannot write %s\n", qPrintable(shot_path));
      app.exit(ok ? 0 : 1);
    });
  };
  if (taking_screenshot) {
    QObject::connect(&window, &MainWindow::analysisFinished, &app, take, Qt::SingleShotConnection);
    QObject::connect(&window, &MainWindow::analysisFailed, &app, take, Qt::SingleShotConnection);
  }
  const QStringList positional = arguments.files;
  // A crash's autosave is offered when nothing else was asked for (noDialogs skips it).
  if (positional.isEmpty() && arguments.audio.isEmpty() && arguments.motion.isEmpty())
    window.offerRecovery();
  open_studio_files(window, arguments);
  if (taking_screenshot && window.session()->empty()) take();
  return app.exec();
}

}  // namespace kp::ui
