// The analysis runner: a job finishes in the worker and arrives as a snapshot; a newer request
// supersedes an older one (only the newer is delivered); cancel stops a job; a threshold change
// re-runs only the rules (the spectrogram pyramid and speed curves are shared, not recomputed);
// a bad file fails with a message naming it.
#include <QSignalSpy>
#include <QtTest>

#include "runner/analysis_runner.h"
#include "synthetic_performance.h"

using namespace kp::ui;

class AnalysisRunnerTest : public QObject {
  Q_OBJECT
  SyntheticPerformance* perf_ = nullptr;

  AnalysisJob job() const {
    AnalysisJob j;
    j.audio_path = perf_->music;
    j.motion_path = perf_->motion;
    return j;
  }

private slots:
  void initTestCase() { perf_ = new SyntheticPerformance(15.0, 110.0, 5); }
  void cleanupTestCase() { delete perf_; }

  void deliversASnapshot() {
    AnalysisRunner runner;
    QSignalSpy finished(&runner, &AnalysisRunner::finished);
    const int generation = runner.request(job());
    QVERIFY(finished.wait(120000));
    auto snapshot = finished.takeFirst().at(0).value<std::shared_ptr<const AnalysisSnapshot>>();
    QVERIFY(snapshot && snapshot->result && snapshot->spectrogram && snapshot->speeds);
    QCOMPARE(snapshot->generation, generation);
    QVERIFY(std::abs(snapshot->result->beats.bpm - 110.0) < 1.0);
    QVERIFY(snapshot->duration_s >= 14.9);
    // The power values stay in the worker: the views draw the pyramid.
    QVERIFY(snapshot->audio->spectrogram.power.empty());
    QCOMPARE(snapshot->spectrogram->frames(), snapshot->audio->spectrogram.frames);
  }

  void newerRequestSupersedesOlder() {
    AnalysisRunner runner;
    QSignalSpy finished(&runner, &AnalysisRunner::finished);
    AnalysisJob a = job(), b = job();
    a.offset_s = 0.25;
    b.offset_s = -0.125;
    runner.request(a);
    const int newer = runner.request(b);
    QVERIFY(finished.wait(120000));
    QTest::qWait(200);  // nothing else may follow
    QCOMPARE(finished.size(), 1);
    auto snapshot = finished.at(0).at(0).value<std::shared_ptr<const AnalysisSnapshot>>();
    QCOMPARE(snapshot->generation, newer);
    QCOMPARE(snapshot->result->offset_s, -0.125);
  }

  void cancelStopsTheJob() {
    AnalysisRunner runner;
    QSignalSpy finished(&runner, &AnalysisRunner::finished);
    QSignalSpy cancelled(&runner, &AnalysisRunner::cancelled);
    runner.request(job());
    runner.cancel();
    // Said at once when the worker had not yet started the job, or once it has stopped it.
    QVERIFY(cancelled.size() == 1 || cancelled.wait(60000));
    QTest::qWait(200);
    QCOMPARE(finished.size(), 0);
  }

  void thresholdChangeReRunsOnlyTheRules() {
    AnalysisRunner runner;
    QSignalSpy finished(&runner, &AnalysisRunner::finished);
    AnalysisJob j = job();
    runner.request(j);
    QVERIFY(finished.wait(120000));
    auto first = finished.takeFirst().at(0).value<std::shared_ptr<const AnalysisSnapshot>>();
    const kp::ParameterSpec* rule = nullptr;
    for (const kp::ParameterSpec& s : kp::parameter_specs())
      if (s.stage == kp::Stage::Rules && s.max > s.min) {
        rule = &s;
        break;
      }
    QVERIFY(rule);
    const double v = j.parameters.get(rule->key);
    j.parameters.set(rule->key, v + (v + rule->step <= rule->max ? rule->step : -rule->step));
    runner.request(j);
    QVERIFY(finished.wait(60000));
    auto second = finished.takeFirst().at(0).value<std::shared_ptr<const AnalysisSnapshot>>();
    QCOMPARE(second->spectrogram.get(), first->spectrogram.get());
    QCOMPARE(second->speeds.get(), first->speeds.get());
    QCOMPARE(second->audio.get(), first->audio.get());
    QVERIFY(second->result.get() != first->result.get());
    // The snapshot says so by its stage generations: the audio and motion results are the same.
    QCOMPARE(second->audio_generation, first->audio_generation);
    QCOMPARE(second->motion_generation, first->motion_generation);
    QVERIFY(second->result_generation > first->result_generation);
    QCOMPARE(kp::Parameters::from_json(second->result->parameters).get(rule->key),
             j.parameters.get(rule->key));
  }

  void badFileFailsWithItsName() {
    AnalysisRunner runner;
    QSignalSpy failed(&runner, &AnalysisRunner::failed);
    AnalysisJob j;
    j.motion_path = QStringLiteral("/nonexistent/dance.c3d");
    runner.request(j);
    QVERIFY(failed.wait(30000));
    QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("dance.c3d")));
  }
};

QTEST_MAIN(AnalysisRunnerTest)
#include "test_analysis_runner.moc"
