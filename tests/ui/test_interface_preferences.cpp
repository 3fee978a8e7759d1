// The language and text size chosen in File > Preferences are remembered between runs (issue 10):
// the dialog writes them to the settings, a later run (a new InterfacePreferences on the same
// settings) starts in them, and --lang on the command line still wins. Settings live in a
// temporary folder, never in the user's own.
#include <QComboBox>
#include <QFile>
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
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("app")));
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.filePath(QStringLiteral("app")));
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
