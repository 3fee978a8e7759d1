// The language and text size chosen in File > Preferences are remembered between runs:
// the dialog writes them to the settings, a later run (a new InterfacePreferences on the same
// settings) starts in them, and --lang on the command line still wins; keypose-studio itself is
// run to show it. Settings live in a temporary folder, never in the user's own.
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "interface_preferences.h"
#include "language.h"
#include "preferences_dialog.h"

using kp::ui::InterfacePreferences;

class InterfacePreferencesTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString file(const QString& name) const { return dir_.filePath(name); }

private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // The application's own settings (what the launcher uses) go to the temporary folder too.
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       dir_.filePath(QStringLiteral("app")));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                       dir_.filePath(QStringLiteral("app")));
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("interface_preferences"));
  }
  void cleanup() { kp::ui::apply_interface_font(100, QStringLiteral("en")); }

  void nothingChosenFollowsTheSystem() {
    const InterfacePreferences fresh(file(QStringLiteral("fresh.ini")));
    QVERIFY(!fresh.language());
    QVERIFY(!fresh.textPercent());
    QCOMPARE(fresh.startLanguage({}), kp::ui::Language::system_default());
    QCOMPARE(fresh.startTextPercent(), 100);
    QCOMPARE(fresh.startLanguage(QStringLiteral("ja")), QStringLiteral("ja"));
  }

  void dialogChoicesAreRememberedForTheNextRun() {
    const QString settings = file(QStringLiteral("chosen.ini"));
    {
      kp::ui::Language language;
      QVERIFY(language.set(QStringLiteral("en")));
      InterfacePreferences remember(settings);
      kp::ui::PreferencesDialog dialog(language, nullptr, &remember);
      QComboBox* box = dialog.language_box();
      box->setCurrentIndex(box->findData(QStringLiteral("ja")));
      QCOMPARE(language.current(), QStringLiteral("ja"));
      dialog.font_scale_box()->setValue(140);
      QVERIFY(language.set(QStringLiteral("en")));  // this run ends in English: not remembered
    }
    QFile on_disk(settings);
    QVERIFY(on_disk.open(QIODevice::ReadOnly));
    const QByteArray text = on_disk.readAll();
    QVERIFY2(text.contains("ja") && text.contains("140"), text.constData());

    const InterfacePreferences next_run(settings);
    QCOMPARE(next_run.language().value_or(QString()), QStringLiteral("ja"));
    QCOMPARE(next_run.startLanguage({}), QStringLiteral("ja"));
    QCOMPARE(next_run.startTextPercent(), 140);
    // --lang wins for its run and changes nothing remembered.
    QCOMPARE(next_run.startLanguage(QStringLiteral("en")), QStringLiteral("en"));
    QCOMPARE(InterfacePreferences(settings).language().value_or(QString()), QStringLiteral("ja"));
  }

  void dialogWithoutPreferencesRemembersNothing() {
    kp::ui::Language language;
    kp::ui::PreferencesDialog dialog(language);
    dialog.font_scale_box()->setValue(170);
    QVERIFY(!InterfacePreferences().textPercent());  // the application's settings: untouched
  }

  void applicationSettingsAreUsedByDefault() {
    {
      InterfacePreferences app;
      app.setLanguage(QStringLiteral("ja"));
      app.setTextPercent(120);
    }
    QCOMPARE(InterfacePreferences().language().value_or(QString()), QStringLiteral("ja"));
    QCOMPARE(InterfacePreferences().startTextPercent(), 120);
    // ...and they are in the temporary folder, where QSettings was pointed.
    QVERIFY(QFile::exists(QSettings().fileName()));
    QVERIFY2(QSettings().fileName().startsWith(dir_.path()), qPrintable(QSettings().fileName()));
  }

  // keypose-studio with a remembered language starts in it; --lang overrides it for the run.
  // Told apart by the window's picture: the same window in the same language gives the same
  // pixels, another language other ones.
  void studioStartsInTheRememberedLanguage() {
    const QString studio = QStringLiteral(KP_BIN_DIR "/keypose-studio");
    QVERIFY2(QFile::exists(studio), "build keypose-studio first");
    const auto run = [&](const QString& home, const QString& remembered, const QStringList& args) {
      QDir(home).mkpath(QStringLiteral("config/Keypose"));
      if (!remembered.isEmpty()) {
        QSettings settings(home + QStringLiteral("/config/Keypose/Keypose Studio.conf"),
                           QSettings::IniFormat);
        settings.setValue(QStringLiteral("interface/language"), remembered);
      }
      QProcess process;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert(QStringLiteral("HOME"), home);
      env.insert(QStringLiteral("XDG_CONFIG_HOME"), home + QStringLiteral("/config"));
      env.insert(QStringLiteral("XDG_DATA_HOME"), home + QStringLiteral("/data"));
      env.insert(QStringLiteral("XDG_CACHE_HOME"), home + QStringLiteral("/cache"));
      env.insert(QStringLiteral("XDG_STATE_HOME"), home + QStringLiteral("/state"));
      env.insert(QStringLiteral("LANG"), QStringLiteral("C.UTF-8"));  // the system says English
      env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
      process.setProcessEnvironment(env);
      const QString shot = home + QStringLiteral("/shot.png");
      process.start(studio, args + QStringList{QStringLiteral("--screenshot"), shot});
      if (!process.waitForFinished(60000) || process.exitCode() != 0) {
        qWarning() << process.readAllStandardError();
        return QImage();
      }
      return QImage(shot);
    };
    const QImage remembered_ja = run(file(QStringLiteral("run1")), QStringLiteral("ja"), {});
    const QImage told_ja =
        run(file(QStringLiteral("run2")), {}, {QStringLiteral("--lang"), QStringLiteral("ja")});
    const QImage system_en = run(file(QStringLiteral("run3")), {}, {});
    const QImage overridden = run(file(QStringLiteral("run4")), QStringLiteral("ja"),
                                  {QStringLiteral("--lang"), QStringLiteral("en")});
    for (const QImage* image : {&remembered_ja, &told_ja, &system_en, &overridden})
      QVERIFY(!image->isNull());
    QVERIFY(told_ja != system_en);      // the two languages look different...
    QVERIFY(remembered_ja == told_ja);  // ...the remembered one is used...
    QVERIFY(overridden == system_en);   // ...unless --lang says otherwise
  }

  void valuesEditedByHandAreIgnored() {
    const QString settings = file(QStringLiteral("edited.ini"));
    {
      QSettings raw(settings, QSettings::IniFormat);
      raw.setValue(QStringLiteral("interface/language"), QStringLiteral("klingon"));
      raw.setValue(QStringLiteral("interface/text_percent"), 5000);
    }
    const InterfacePreferences edited(settings);
    QVERIFY(!edited.language());
    QCOMPARE(edited.startLanguage({}), kp::ui::Language::system_default());
    QCOMPARE(edited.startTextPercent(), 100);
  }
};

QTEST_MAIN(InterfacePreferencesTest)
#include "test_interface_preferences.moc"
