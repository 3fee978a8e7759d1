// The runner lets go of the decoded music once analysed and never reads it again for a threshold
// or offset change (checked by taking the file away: those still finish, with the same
// spectrogram); an audio parameter change does read it again (with the file away it fails,
// naming it; with the file back it re-analyses the music).
#include <QFile>
#include <QSignalSpy>
#include <QtTest>

#include "runner/analysis_runner.h"
#include "synthetic_performance.h"

using namespace kp::ui;
using Snapshot = std::shared_ptr<const AnalysisSnapshot>;

class RunnerMemoryTest : public QObject {
  Q_OBJECT

  static Snapshot next(QSignalSpy& finished) {
    if (!finished.wait(120000)) return nullptr;
    return finished.takeFirst().at(0).value<Snapshot>();
  }

private slots:
  void musicIsReadOnlyWhenItsStageRuns() {
    SyntheticPerformance perf(12.0, 110.0, 9);
    AnalysisRunner runner;
    QSignalSpy finished(&runner, &AnalysisRunner::finished);
    QSignalSpy failed(&runner, &AnalysisRunner::failed);
    AnalysisJob job;
    job.audio_path = perf.music;
    job.motion_path = perf.motion;
    runner.request(job);
    const Snapshot first = next(finished);
    QVERIFY(first && first->spectrogram && first->result);
    QVERIFY(first->duration_s > 11.9);

    const QString away = perf.music + QStringLiteral(".away");
    QVERIFY(QFile::rename(perf.music, away));
    job.parameters.set("hands.stop_ratio", job.parameters.get("hands.stop_ratio") + 0.05);
    runner.request(job);
    const Snapshot threshold = next(finished);
    QVERIFY2(threshold, failed.isEmpty() ? "" : qPrintable(failed.at(0).at(0).toString()));
    QCOMPARE(threshold->spectrogram.get(), first->spectrogram.get());
    QCOMPARE(threshold->duration_s, first->duration_s);

    job.offset_s = 0.25;
    runner.request(job);
    const Snapshot offset = next(finished);
    QVERIFY(offset);
    QCOMPARE(offset->spectrogram.get(), first->spectrogram.get());
    // The music's own beats, moved by the offset (none recomputed from a re-read file).
    int matched = 0;
    for (double t : first->result->beats.times_s) {
      if (t < 1.0 || t > 10.0) continue;
      for (double u : offset->result->beats.times_s) matched += std::abs(u - (t - 0.25)) < 1e-9;
    }
    QVERIFY2(matched > 10, qPrintable(QString::number(matched)));

    job.parameters.set("beats.min_bpm", job.parameters.get("beats.min_bpm") + 10);
    runner.request(job);
    QVERIFY(failed.wait(60000));
    QVERIFY(failed.at(0).at(0).toString().contains(perf.music));

    QVERIFY(QFile::rename(away, perf.music));
    runner.request(job);
    const Snapshot again = next(finished);
    QVERIFY(again && again->spectrogram);
    QVERIFY(again->spectrogram.get() != first->spectrogram.get());  // the music analysed anew
    QCOMPARE(again->spectrogram->frames(), first->spectrogram->frames());
  }
};

QTEST_MAIN(RunnerMemoryTest)
#include "test_runner_memory.moc"
