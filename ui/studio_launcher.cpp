#include "studio_launcher.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>

#include <cstdio>

#include "language.h"
#include "main_window.h"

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
  const QCommandLineOption motion({"m", "motion"}, QStringLiteral("Motion capture file to open."), "FILE");
  const QCommandLineOption lang("lang", QStringLiteral("Interface language: ja or en."), "LANG");
  const QCommandLineOption screenshot("screenshot", QStringLiteral("Save a PNG of the window once analysed, then exit."), "PNG");
  parser.addOptions({audio, motion, lang, screenshot});
  parser.addPositionalArgument("session", QStringLiteral("Session file to open."), "[SESSION.json]");
  parser.process(app);

  Language language;
  const QString code = parser.isSet(lang) ? parser.value(lang) : Language::system_default();
  if (code != "ja" && code != "en") {
    std::fprintf(stderr, "keypose-studio: --lang must be ja or en\n");
    return 2;
  }
  language.set(code);

  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/keypose-studio.svg")));
  MainWindow window;
  window.show();

  if (parser.isSet(screenshot)) {
    const QString path = parser.value(screenshot);
    QTimer::singleShot(300, &window, [&window, &app, path] {
      const bool ok = window.grab().save(path, "PNG");
      if (!ok) std::fprintf(stderr, "keypose-studio: cannot write %s\n", qPrintable(path));
      app.exit(ok ? 0 : 1);
    });
  }
  return app.exec();
}

}  // namespace kp::ui
