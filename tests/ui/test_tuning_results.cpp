// The tuning panel's results box and user presets: moving a threshold (through its spin box, as a
// user would) and re-running gives key pose counts and scores equal to kp::analyze run directly
// with the same parameters, for both methods; a saved user preset round-trips through QSettings.
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "analysis/pipeline.h"
#include "audio/audio_file.h"
#include "motion/motion_file.h"
#include "runner/analysis_runner.h"
#include "synthetic_performance.h"
#include "tuning/parameter_panel.h"
#include "tuning/tuning_results_view.h"

using namespace kp::ui;

class TuningResultsTest : public QObject {
  Q_OBJECT
  SyntheticPerformance* perf_ = nullptr;
  kp::AnalysisInputs inputs_;
  std::vector<double> reference_;
  QTemporaryDir settings_dir_;

  QString settingsFile() const { return settings_dir_.filePath(QStringLiteral("tuning.ini")); }

  std::shared_ptr<const AnalysisSnapshot> runWith(AnalysisRunner& runner, const kp::Parameters& p) {
    QSignalSpy finished(&runner, &AnalysisRunner::finished);
    AnalysisJob job;
    job.audio_path = perf_->music;
    job.motion_path = perf_->motion;
    job.parameters = p;
    runner.request(job);
    if (!finished.wait(120000)) return nullptr;
    return finished.takeFirst().at(0).value<std::shared_ptr<const AnalysisSnapshot>>();
  }

  static QDoubleSpinBox* spinNamed(ParameterPanel& panel, const QString& name) {
    for (auto* spin : panel.findChildren<QDoubleSpinBox*>())
      if (spin->accessibleName() == name) return spin;
    return nullptr;
  }

private slots:
  void initTestCase() {
    perf_ = new SyntheticPerformance(30.0, 100.0, 7);
    inputs_.audio = std::make_shared<kp::AudioBuffer>(kp::load_audio(perf_->music.toStdString()));
    inputs_.motion = std::make_shared<kp::MotionClip>(kp::load_motion(perf_->motion.toStdString()));
    inputs_.offset_s = 0.0;
    for (const auto& k : perf_->truth.dance.key_poses)
      reference_.push_back(perf_->truth.motion_time(k.time_s));
    QVERIFY(!reference_.empty());
  }
  void cleanupTestCase() { delete perf_; }

  void countsFollowTheThresholdAsAnalyzeDoes() {
    ParameterPanel panel(nullptr, settingsFile());
    panel.setReference(reference_);
    AnalysisRunner runner;
    QSignalSpy edited(&panel, &ParameterPanel::parametersEdited);
    QDoubleSpinBox* limbs = spinNamed(panel, QStringLiteral("Limbs needed"));
    QVERIFY(limbs);

    std::array<std::array<int, 2>, 2> counts{};
    const std::array<double, 2> settings = {limbs->minimum(), limbs->maximum()};
    for (int i = 0; i < 2; ++i) {
      limbs->setValue(settings[i]);
      QTRY_VERIFY(!edited.isEmpty());  // the throttled edit: at once, or when the interval ends
      edited.clear();
      const kp::Parameters p = panel.parameters();
      QCOMPARE(p.get("rule.min_limbs"), settings[i]);
      auto snapshot = runWith(runner, p);
      QVERIFY(snapshot && snapshot->result);
      panel.showResult(*snapshot->result);

      const kp::AnalysisResult direct = kp::analyze(inputs_, p);
      const TuningResultsView& view = *panel.results();
      QVERIFY(view.hasResult());
      const double tol = kp::default_keypose_tolerance(direct.beats.period_s);
      for (int m = 0; m < 2; ++m) {
        std::vector<double> times;
        for (const auto& k : direct.keyposes_by_method[m]) times.push_back(k.time_s);
        const kp::KeyPoseScore want = kp::score_keyposes(times, reference_, tol);
        const auto& got = view.figures(m);
        QCOMPARE(got.keyposes, int(times.size()));
        QVERIFY(got.score.has_value());
        QCOMPARE(got.score->hits, want.hits);
        QCOMPARE(got.score->false_detections, want.false_detections);
        QCOMPARE(got.score->f1, want.f1);
        counts[i][m] = got.keyposes;
      }
    }
    // Requiring every limb instead of one must find fewer key poses for at least one method, and
    // never more for either.
    QVERIFY(counts[1][0] <= counts[0][0] && counts[1][1] <= counts[0][1]);
    QVERIFY(counts[1][0] < counts[0][0] || counts[1][1] < counts[0][1]);
    QVERIFY(counts[0][0] > 0);
  }

  void userPresetRoundTrips() {
    kp::Parameters custom = kp::Parameters::preset("fast");
    custom.set("rule.min_limbs", 3);
    {
      ParameterPanel panel(nullptr, settingsFile());
      panel.setParameters(custom);
      panel.saveUserPreset(QStringLiteral("my/salsa"));
    }
    ParameterPanel panel(nullptr, settingsFile());  // a new panel reads the same settings
    QVERIFY(panel.userPresets().names().contains(QStringLiteral("my/salsa")));
    QCOMPARE(panel.parameters() == custom, false);
    QSignalSpy edited(&panel, &ParameterPanel::parametersEdited);
    QVERIFY(panel.applyUserPreset(QStringLiteral("my/salsa")));
    QCOMPARE(edited.size(), 1);
    QVERIFY(panel.parameters() == custom);
    QCOMPARE(spinNamed(panel, QStringLiteral("Limbs needed"))->value(), 3.0);
    panel.deleteUserPreset(QStringLiteral("my/salsa"));
    QVERIFY(!panel.applyUserPreset(QStringLiteral("my/salsa")));
    QVERIFY(UserPresets(settingsFile()).names().isEmpty());
  }
};

QTEST_MAIN(TuningResultsTest)
#include "test_tuning_results.moc"
