// The tuning panel's preset chooser tells the truth about the thresholds in use: a
// preset's name while they equal it, "<preset> (modified)" after an edit, "Custom" for thresholds
// that are no preset (a session's own); choosing a preset again restores it; user presets are on
// disk and offered by a panel made later (a restart); preset names, units, group titles and
// labels all pass through tr() and follow a language change; and the thresholds in use are saved
// in the session and restored, panel included, when it is opened.
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

#include "analysed_window.h"
#include "main_window.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "tuning/parameter_panel.h"
#include "workspace/session_recovery.h"

using kp::Parameters;
using kp::ui::ParameterPanel;

namespace {

const char* const kKey = "hands.stop_ratio";

// The spin box of one threshold, found as a user finds it: by its accessible name (the label).
QDoubleSpinBox* spin_of(ParameterPanel& panel, const std::string& key) {
  const kp::ParameterSpec* spec = kp::find_parameter_spec(key);
  const QString name = QCoreApplication::translate("kp::ParameterSpec", spec->label.c_str());
  for (QDoubleSpinBox* spin : panel.findChildren<QDoubleSpinBox*>())
    if (spin->accessibleName() == name) return spin;
  return nullptr;
}

// Chooses an entry as a user does with the keyboard (which emits activated, as a click does).
void choose(QComboBox* box, const QString& text) {
  box->setFocus();
  QTest::keyClick(box, Qt::Key_Home);
  for (int i = 0; i < box->count() && box->currentText() != text; ++i)
    QTest::keyClick(box, Qt::Key_Down);
}

// Every text of the panel's context wrapped in brackets: shows which strings went through tr().
class BracketTranslator : public QTranslator {
public:
  bool isEmpty() const override { return false; }
  QString translate(const char* context, const char* source, const char*, int) const override {
    if (QByteArray(context) != "kp::ui::ParameterPanel") return {};
    return QStringLiteral("[%1]").arg(QString::fromUtf8(source));
  }
};

}  // namespace

class TuningPresetsTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString settingsFile() const { return dir_.filePath(QStringLiteral("presets.ini")); }

private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
  }

  void chooserSaysWhenThresholdsAreModified() {
    ParameterPanel panel(nullptr, settingsFile());
    QSignalSpy edited(&panel, &ParameterPanel::parametersEdited);
    QComboBox* chooser = panel.presetChooser();
    QCOMPARE(chooser->currentText(), QStringLiteral("Default"));
    const int entries = chooser->count();

    QDoubleSpinBox* spin = spin_of(panel, kKey);
    QVERIFY(spin);
    const double original = spin->value();
    spin->setValue(original + 0.05);  // as typed in
    QCOMPARE(chooser->currentText(), QStringLiteral("Default (modified)"));
    QVERIFY(panel.parameters() != Parameters());
    panel.resize(420, 900);
    panel.grab().save(
        QDir::temp().filePath(QStringLiteral("tuning_presets_modified.png")));  // to look at
    QCOMPARE(edited.size(), 1);                                                 // sent at once

    // Choosing the preset again restores it and the "(modified)" entry goes.
    choose(chooser, QStringLiteral("Default"));
    QCOMPARE(chooser->currentText(), QStringLiteral("Default"));
    QVERIFY(panel.parameters() == Parameters());
    QCOMPARE(chooser->count(), entries);
    QCOMPARE(spin->value(), original);
    QCOMPARE(edited.last().first().value<Parameters>(), Parameters());

    // Another preset: modified, then edited back to its value, is that preset again.
    choose(chooser, QStringLiteral("Fast dance"));
    QVERIFY(panel.parameters() == Parameters::preset("fast"));
    const double fast = spin->value();
    spin->setValue(fast + 0.1);
    QCOMPARE(chooser->currentText(), QStringLiteral("Fast dance (modified)"));
    spin->setValue(fast);
    QCOMPARE(chooser->currentText(), QStringLiteral("Fast dance"));
    QCOMPARE(chooser->count(), entries);

    // Thresholds from elsewhere (a session): "Custom" unless they equal a preset.
    Parameters custom;
    custom.set(kKey, 0.3);
    panel.setParameters(custom);
    QCOMPARE(chooser->currentText(), QStringLiteral("Custom"));
    panel.setParameters(Parameters::preset("slow"));
    QCOMPARE(chooser->currentText(), QStringLiteral("Slow dance"));
    panel.setParameters(Parameters::preset("paper"));
    QCOMPARE(chooser->currentText(), QStringLiteral("Paper's rules"));
  }

  void editsAreSentAtOnceThenAtMostOncePerInterval() {
    ParameterPanel panel(nullptr, settingsFile());
    QSignalSpy edited(&panel, &ParameterPanel::parametersEdited);
    QDoubleSpinBox* spin = spin_of(panel, kKey);
    QVERIFY(spin);
    const double start = spin->value();
    spin->setValue(start + spin->singleStep());
    QCOMPARE(edited.size(), 1);  // a single change goes at once, without waiting
    for (int i = 2; i <= 20; ++i) spin->setValue(start + i * spin->singleStep());  // a drag's burst
    QCOMPARE(edited.size(), 1);  // nothing queued up
    const double newest = spin->value();
    QVERIFY(newest != start + spin->singleStep());
    QTRY_COMPARE(edited.size(), 2);  // one more send when the interval ends, with the newest value
    QCOMPARE(edited.last().first().value<Parameters>().get(kKey), newest);
    QTest::qWait(3 * ParameterPanel::kThrottleMs);
    QCOMPARE(edited.size(), 2);  // and nothing after the burst
  }

  void userPresetsSurviveARestart() {
    Parameters salsa = Parameters::preset("fast");
    salsa.set(kKey, 0.27);
    {
      ParameterPanel panel(nullptr, settingsFile());
      panel.setParameters(salsa);
      QCOMPARE(panel.presetChooser()->currentText(), QStringLiteral("Custom"));
      panel.saveUserPreset(QStringLiteral("salsa"));
      QCOMPARE(panel.presetChooser()->currentText(), QStringLiteral("salsa (yours)"));
      spin_of(panel, kKey)->setValue(0.22);
      QCOMPARE(panel.presetChooser()->currentText(), QStringLiteral("salsa (modified)"));
    }
    QFile file(settingsFile());  // on disk, not only in this process's settings cache
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.readAll().contains("user_presets"));  // the names are inside a serialised map

    ParameterPanel later(nullptr, settingsFile());
    QComboBox* chooser = later.presetChooser();
    QCOMPARE(chooser->currentText(), QStringLiteral("Default"));
    choose(chooser, QStringLiteral("salsa (yours)"));
    QVERIFY(later.parameters() == salsa);
    QCOMPARE(spin_of(later, kKey)->value(), 0.27);
    later.setParameters(salsa);  // a session with the same thresholds names the preset
    QCOMPARE(chooser->currentText(), QStringLiteral("salsa (yours)"));
    later.deleteUserPreset(QStringLiteral("salsa"));
    QCOMPARE(chooser->currentText(), QStringLiteral("Custom"));
  }

  void textsFollowTheLanguage() {
    ParameterPanel panel(nullptr, settingsFile());
    QDoubleSpinBox* bpm = spin_of(panel, "beats.min_bpm");
    QVERIFY(bpm);
    QCOMPARE(bpm->suffix(), QStringLiteral(" BPM"));
    QCOMPARE(spin_of(panel, "hands.stop_floor")->suffix(), QStringLiteral(" m/s"));
    QCOMPARE(spin_of(panel, "rule.beat_window")->suffix(), QStringLiteral(" × beat period"));
    BracketTranslator brackets;
    QVERIFY(QCoreApplication::installTranslator(&brackets));
    QCoreApplication::processEvents();  // LanguageChange is posted
    QCOMPARE(panel.presetChooser()->currentText(), QStringLiteral("[Default]"));
    QStringList entries;
    for (int i = 0; i < panel.presetChooser()->count(); ++i)
      entries << panel.presetChooser()->itemText(i);
    QVERIFY2(entries.contains(QStringLiteral("[Slow dance]")), qPrintable(entries.join(", ")));
    QCOMPARE(bpm->suffix(), QStringLiteral(" [BPM]"));
    QCOMPARE(spin_of(panel, "hands.stop_floor")->suffix(), QStringLiteral(" [m/s]"));
    QCOMPARE(spin_of(panel, "feet.min_distance")->suffix(), QStringLiteral(" [m]"));
    bool titled = false;
    for (QGroupBox* box : panel.findChildren<QGroupBox*>())
      titled |= box->title() == QStringLiteral("[Beats]");
    QVERIFY(titled);
    bpm->setValue(bpm->value() + 5);
    QCOMPARE(panel.presetChooser()->currentText(),
             QStringLiteral("[%1 (modified)]").arg("[Default]"));
    QCoreApplication::removeTranslator(&brackets);
    QCoreApplication::processEvents();
    QCOMPARE(panel.presetChooser()->currentText(), QStringLiteral("Default (modified)"));
    QCOMPARE(bpm->suffix(), QStringLiteral(" BPM"));
  }

  void thresholdsInUseAreSavedInTheSessionAndRestored() {
    SyntheticPerformance perf(12.0, 110.0);
    const QString session = dir_.filePath(QStringLiteral("tuned.json"));
    Parameters tuned;
    {
      kp::ui::MainWindow window;
      QVERIFY2(open_analysed(window, perf, dir_.filePath(QStringLiteral("recovery1"))),
               "the analysis never finished");
      QSignalSpy finished(&window, &kp::ui::MainWindow::analysisFinished);
      ParameterPanel* panel = window.parameterPanel();
      spin_of(*panel, kKey)->setValue(0.25);
      QCOMPARE(panel->presetChooser()->currentText(), QStringLiteral("Default (modified)"));
      tuned = panel->parameters();
      QCOMPARE(tuned.get(kKey), 0.25);
      QVERIFY2(finished.wait(120000),
               "the re-run never finished");  // the edit re-runs the analysis
      QVERIFY(window.session()->parameters() == tuned);
      window.session()->save(session);
    }
    kp::ui::MainWindow reopened;
    reopened.setProperty("noDialogs", true);
    reopened.recovery()->autosave()->setRecoveryDirectory(
        dir_.filePath(QStringLiteral("recovery2")));
    QSignalSpy finished(&reopened, &kp::ui::MainWindow::analysisFinished);
    reopened.openFile(session);
    QVERIFY(reopened.session()->parameters() == tuned);
    QVERIFY(reopened.parameterPanel()->parameters() == tuned);
    QCOMPARE(spin_of(*reopened.parameterPanel(), kKey)->value(), 0.25);
    // The session remembers the preset the thresholds were edited away from.
    QCOMPARE(reopened.parameterPanel()->presetChooser()->currentText(),
             QStringLiteral("Default (modified)"));
    QVERIFY(reopened.session()->job().parameters == tuned);  // and the analysis runs with them
    QVERIFY2(finished.wait(120000), "the analysis of the session never finished");
  }
};

QTEST_MAIN(TuningPresetsTest)
#include "test_tuning_presets.moc"
