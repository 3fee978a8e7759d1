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

int run_studio(QApplication& app) {
  QApplication::setApplicationName(QStringLiteral("Keypose Studio"));
  QApplication::setOrganizationName(QStringLiteral("Keypose"));
  QApplication::setApplicationVersion(QStringLiteral(KP_VERSION_STRING));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Find and review the key poses of a dance."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption audio({"a", "audio"}, QStringLiteral("Music file to open."), "FILE");
  const QCommandLineOption motion({"m", "motion"}, QStringLiteral("Motion capture file to open."),
                                  "FILE");
  const QCommandLineOption lang("lang", QStringLiteral("Interface language: ja or en."), "LANG");
  const QCommandLineOption screenshot(
      "screenshot", QStringLiteral("Save a PNG of the window once analysed, then exit."), "PNG");
  parser.addOptions({audio, motion, lang, screenshot});
  parser.addPositionalArgument("session", QStringLiteral("Session file to open."),
                               "[SESSION.json]");
  parser.process(app);

  // What File > Preferences chose last time, unless --lang says otherwise for this run.
  InterfacePreferences preferences;
  Language language;
  const QString code =
      preferences.startLanguage(parser.isSet(lang) ? parser.value(lang) : QString());
  if (code != "ja" && code != "en") {
    std::fprintf(stderr, "keypose-studio: --lang must be ja or en\n");
    return 2;
  }
  language.set(code);
  // Japanese glyphs for kanji from the start
  apply_interface_font(preferences.startTextPercent(), language.current());

  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/keypose-studio.svg")));
  MainWindow window;
  const bool taking_screenshot = parser.isSet(screenshot);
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
  const QString shot_path = parser.value(screenshot);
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
  const QStringList positional = parser.positionalArguments();
  // A crash's autosave is offered when nothing else was asked for (noDialogs skips it).
  if (positional.isEmpty() && !parser.isSet(audio) && !parser.isSet(motion)) window.offerRecovery();
  window.openFromCommandLine(positional.value(0), parser.value(audio), parser.value(motion));
  if (taking_screenshot && window.session()->empty()) take();
  return app.exec();
}

}  // namespace kp::ui
