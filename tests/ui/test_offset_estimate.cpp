// Analysis > Estimate offset, as a master uses it on a recording whose music started 1.2 s after
// the capture: the clocks stay as they are until the estimate is shown; "Apply best" lines the
// two up (checked against the generator's own clocks at the start and the end), as one undo
// step that Ctrl+Z takes back; Cancel changes nothing. Without music the command says why.
#include <QAction>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "analysed_window.h"
#include "dialog_answerer.h"
#include "main_window.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "synthetic_performance.h"
#include "timeline/onset_lane.h"
#include "timeline/timeline_widget.h"
#include "workspace/message_banner.h"

using namespace kp;
using namespace kp::ui;

namespace {

constexpr int kAnalysisTimeoutMs = 180000;

synth::SynthSettings late_music() {
  synth::SynthSettings s = SyntheticPerformance::settings(60.0, 108.0, 11);
  s.offset_s = 1.2;              // audio time = 1.2 + motion time
  s.accent_key_poses = true;     // the music marks the beats the dancer stops on
  s.dance.phrase_max_beats = 6;  // irregular stops: no one-beat ambiguity
  s.sample_rate = 22050;
  return s;
}

QAction* estimate_action(MainWindow& window) {
  return window.findChild<QAction*>(QStringLiteral("estimateOffset"));
}

// Runs the estimate and answers its box with the button `text` ("" = Cancel); false when the
// box never showed.
bool run_estimate(MainWindow& window, const QString& text, std::function<void()> while_shown = {}) {
  DialogAnswerer answer(QStringLiteral("offsetEstimate"),
                        text.isEmpty() ? QMessageBox::Cancel : QMessageBox::NoButton, text);
  answer.onShown(std::move(while_shown));
  estimate_action(window)->trigger();
  QElapsedTimer waited;
  waited.start();
  while (!answer.shown() && waited.elapsed() < kAnalysisTimeoutMs) QTest::qWait(50);
  return answer.shown();
}

}  // namespace

class TestOffsetEstimate : public QObject {
  Q_OBJECT
private slots:
  void appliedAsOneUndoStep() {
    const SyntheticPerformance performance(late_music());
    QTemporaryDir recovery;
    MainWindow window;
    window.show();
    QVERIFY(open_analysed(window, performance, recovery.path(), kAnalysisTimeoutMs));
    window.setProperty("noDialogs", false);
    ReviewSession& session = *window.session();
    QCOMPARE(session.clocks().offset_s, 0.0);
    const int steps = session.undoStack()->count();

    // While the box asks, the Onsets lane shows each key pose where the best estimate would put
    // it on the music: 1.2 s later on today's clocks (the music started late). Cancel: nothing
    // changes, and the preview goes.
    OnsetLane* onsets = window.timeline()->onsetLane();
    const std::vector<double> key_poses = window.review()->document().active_key_pose_times();
    std::vector<double> previewed;
    QVERIFY(run_estimate(window, {}, [&] { previewed = onsets->previewBest(); }));
    QCOMPARE(previewed.size(), key_poses.size());
    QVERIFY(!key_poses.empty());
    for (std::size_t i = 0; i < key_poses.size(); ++i)
      QVERIFY2(std::abs(previewed[i] - (key_poses[i] + 1.2)) < 0.015,
               qPrintable(QStringLiteral("%1 -> %2").arg(key_poses[i]).arg(previewed[i])));
    QVERIFY(onsets->previewBest().empty());
    QCOMPARE(session.clocks().offset_s, 0.0);
    QCOMPARE(session.undoStack()->count(), steps);

    QVERIFY(run_estimate(window, QStringLiteral("Apply &best")));
    const TimeMapping applied = session.clocks();
    const double end = performance.truth.markers.duration_s();
    QVERIFY2(std::abs(applied.audio_time(0.0) - performance.truth.audio_time(0.0)) < 0.015,
             qPrintable(QString::number(applied.offset_s)));
    QVERIFY2(std::abs(applied.audio_time(end) - performance.truth.audio_time(end)) < 0.015,
             qPrintable(QString::number(applied.drift_ppm)));
    QVERIFY(session.isDirty());
    QUndoStack* undo = session.undoStack();
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(undo->undoText(), QStringLiteral("Apply estimated offset"));
    undo->undo();
    QCOMPARE(session.clocks(), TimeMapping{});
    undo->redo();
    QCOMPARE(session.clocks(), applied);
  }

  void needsMusicAndMotion() {
    const SyntheticPerformance performance(10.0);
    MainWindow window;
    window.setProperty("noDialogs", true);
    window.openFromCommandLine({}, {}, performance.motion);
    estimate_action(window)->trigger();
    QVERIFY(!window.banner()->isHidden());
    QVERIFY(window.banner()->text().contains(QStringLiteral("music")));
  }
};

QTEST_MAIN(TestOffsetEstimate)
#include "test_offset_estimate.moc"
