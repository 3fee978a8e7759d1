// Fixing the rhythm as a master does, on a generated performance at 100 BPM: the status bar says
// where the beats came from; "Twice as fast" lays the beats out at 200 BPM (one undo step that
// Ctrl+Z takes back to the music's tempo, saved in the session); T tapped along with the playing
// music at 0.75 s gives 80 BPM; and "The detected tempo" goes back to the music's. A marked beat
// keeps its place in the music when the offset moves; a bar marked at the cursor is drawn, saved
// and opened again.
#include <algorithm>
#include <cmath>
#include <vector>

#include <QAction>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include "analysed_window.h"
#include "analysis/tap_tempo.h"
#include "main_window.h"
#include "playback/playback_clock.h"
#include "playback/transport.h"
#include "review_session.h"
#include "synthetic_performance.h"
#include "time_cursor.h"
#include "timeline/beat_lines.h"
#include "timeline/timeline_widget.h"
#include "workspace/session_recovery.h"
#include "workspace/status_summary.h"

using namespace kp;
using namespace kp::ui;

namespace {
constexpr int kTimeoutMs = 180000;

QAction* fix_action(MainWindow& window, int index) {
  auto* button = window.statusSummary()->findChild<QToolButton*>();
  for (QToolButton* b : window.statusSummary()->findChildren<QToolButton*>())
    if (b->menu()) button = b;
  return button && button->menu() ? button->menu()->actions().value(index) : nullptr;
}

double shown_bpm(MainWindow& window) {
  return window.snapshot()->result->beats.bpm;
}
}  // namespace

class TestTempoFix : public QObject {
  Q_OBJECT
private slots:
  void factorTapAndBack() {
    const SyntheticPerformance performance(30.0, 100.0, 5);
    QTemporaryDir recovery;
    MainWindow window;
    window.show();
    QVERIFY(open_analysed(window, performance, recovery.path(), kTimeoutMs));
    QVERIFY(std::abs(shown_bpm(window) - 100.0) < 1.0);
    QVERIFY2(window.statusSummary()->tempoText().contains(QStringLiteral("from the music")),
             qPrintable(window.statusSummary()->tempoText()));
    QUndoStack* undo = window.session()->undoStack();
    const int steps = undo->count();

    QSignalSpy finished(&window, &MainWindow::analysisFinished);
    QAction* twice = fix_action(window, 0);
    QVERIFY(twice);
    twice->trigger();
    QVERIFY(finished.wait(kTimeoutMs));
    QVERIFY2(std::abs(shown_bpm(window) - 200.0) < 2.0,
             qPrintable(QString::number(shown_bpm(window))));
    QVERIFY(window.statusSummary()->tempoText().contains(QStringLiteral("typed in")));
    QCOMPARE(undo->count(), steps + 1);
    QVERIFY(window.session()->job().tempo_bpm.has_value());
    undo->undo();
    QVERIFY(finished.wait(kTimeoutMs));
    QVERIFY(std::abs(shown_bpm(window) - 100.0) < 1.0);
    QVERIFY(!window.session()->job().tempo_bpm);

    // T along with the music (a silent clock here: no sound device), every 0.75 s of its time.
    window.cursor()->setTime(2.0);
    window.transport()->play();
    QVERIFY(window.transport()->playing());
    auto* tap = window.findChild<QAction*>(QStringLiteral("tapTempo"));
    QVERIFY(tap);
    double next = 3.0;
    std::vector<double> taps;  // where the clock was at each tap (a loaded machine taps late)
    for (int i = 0; i < 6; ++i, next += 0.75) {
      QTRY_VERIFY_WITH_TIMEOUT(window.cursor()->time() >= next, 5000);
      taps.push_back(
          window.transport()->clocks().motion_time(window.transport()->clock()->position()));
      tap->trigger();
    }
    window.transport()->pause();
    QVERIFY(finished.wait(kTimeoutMs));  // after the pause that ends the taps
    // The tempo of the taps as made (about 80 BPM: they land on the clock's 20 ms ticks, later
    // when the machine is busy), as tap tempo reads them.
    const std::optional<TapTempo> tapped = tempo_from_taps(taps);
    QVERIFY(tapped && tapped->taps_used >= 4);
    QVERIFY2(
        std::abs(shown_bpm(window) - tapped->bpm) < 0.01 && std::abs(tapped->bpm - 80.0) < 6.0,
        qPrintable(QStringLiteral("%1 shown, %2 tapped").arg(shown_bpm(window)).arg(tapped->bpm)));
    QVERIFY(window.statusSummary()->tempoText().contains(QStringLiteral("tapped")));

    QAction* detected = fix_action(window, 5);
    QVERIFY(detected);
    detected->trigger();
    QVERIFY(finished.wait(kTimeoutMs));
    QVERIFY(std::abs(shown_bpm(window) - 100.0) < 1.0);
    QVERIFY(window.statusSummary()->tempoText().contains(QStringLiteral("from the music")));
  }

  // A beat marked with music is a beat of the music: when the offset then moves by half a beat
  // (the music slid against the dancer), the beats stay on the music's beats instead of turning
  // to its off-beats, and Ctrl+Z puts the mark back with the offset.
  void aMarkedBeatKeepsItsPlaceInTheMusicWhenTheOffsetMoves() {
    const SyntheticPerformance performance(30.0, 100.0, 5);
    QTemporaryDir recovery;
    MainWindow window;
    window.show();
    QVERIFY(open_analysed(window, performance, recovery.path(), kTimeoutMs));
    ReviewSession* session = window.session();
    const std::vector<double> detected = window.snapshot()->result->beats.times_s;
    QVERIFY(detected.size() > 20);
    const double marked = detected[detected.size() / 2];

    QSignalSpy finished(&window, &MainWindow::analysisFinished);
    session->setTempoPrior(100.0, marked);
    QVERIFY(finished.wait(kTimeoutMs));
    session->setDownbeat(marked);
    QVERIFY(finished.wait(kTimeoutMs));
    const auto music_times = [&] {
      std::vector<double> out;
      for (const double t : window.snapshot()->result->beats.times_s)
        out.push_back(session->clocks().audio_time(t));
      return out;
    };
    const std::vector<double> before = music_times();
    const double offset = session->offset();

    session->setOffset(offset + 0.3);  // half of the 0.6 s beat
    QVERIFY(finished.wait(kTimeoutMs));
    QVERIFY(window.statusSummary()->tempoText().contains(QStringLiteral("typed in")));
    QCOMPARE(session->job().first_beat_s.value_or(-1.0), marked - 0.3);
    QCOMPARE(session->job().downbeat_s.value_or(-1.0), marked - 0.3);
    const std::vector<double> after = music_times();
    int matched = 0;
    for (const double t : after) {
      double nearest = 1e9;
      for (const double u : before) nearest = std::min(nearest, std::abs(t - u));
      matched += nearest < 0.03;
    }
    QVERIFY2(
        matched >= int(after.size()) - 2,
        qPrintable(QStringLiteral("%1 of %2 beats on the music's").arg(matched).arg(after.size())));

    session->undoStack()->undo();
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(session->offset(), offset);
    QCOMPARE(session->job().first_beat_s.value_or(-1.0), marked);
    QCOMPARE(session->job().downbeat_s.value_or(-1.0), marked);
  }

  // Marks given without music are the dancer's: opening music and sliding it leaves them; given
  // with the music open they slide with it, and a change of drift keeps the tempo the music's.
  void marksGivenWithoutMusicStayWithTheDancer() {
    ReviewSession session;
    session.setTempoPrior(100.0, 2.0);
    session.setDownbeat(2.0);
    session.setMusic(QStringLiteral("/nowhere/music.wav"));
    session.setOffset(0.3);
    QCOMPARE(session.job().first_beat_s.value_or(-1.0), 2.0);
    QCOMPARE(session.job().downbeat_s.value_or(-1.0), 2.0);
    session.setTempoPrior(100.0, 2.0);
    session.setOffset(0.5);
    QCOMPARE(session.job().first_beat_s.value_or(-1.0), 1.8);
    QCOMPARE(session.job().downbeat_s.value_or(-1.0), 2.0);  // still the dancer's
    session.setClocks({0.5, 500.0});
    QCOMPARE(session.job().tempo_bpm.value_or(-1.0), 100.0 * (1.0 + 500e-6));
    // The beat is where the music had it: at 2.3 s of the music's clock.
    QCOMPARE(session.clocks().audio_time(*session.job().first_beat_s), 2.3);
  }

  // "A bar starts on the beat at the cursor": the bars run from the beat nearest the cursor, the
  // timeline marks them, one undo step, and the mark is still there when the saved session is
  // opened again.
  void aBarMarkedAtTheCursorIsDrawnSavedAndReopened() {
    const SyntheticPerformance performance(30.0, 100.0, 7);
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    QVERIFY(
        open_analysed(window, performance, dir.filePath(QStringLiteral("recovery")), kTimeoutMs));
    const std::vector<double> beats = window.snapshot()->result->beats.times_s;
    const std::vector<double> found_bars = window.snapshot()->result->beats.downbeats_s;
    QVERIFY(beats.size() > 20);
    const auto starts_bar = [](const std::vector<double>& bars, double t) {
      return std::find(bars.begin(), bars.end(), t) != bars.end();
    };
    std::size_t k = 13;  // a beat the analysis's own bars do not start on
    while (starts_bar(found_bars, beats[k])) ++k;
    const double downbeat = beats[k];
    window.cursor()->setTime(downbeat + 0.05);
    QUndoStack* undo = window.session()->undoStack();
    const int steps = undo->count();

    QSignalSpy finished(&window, &MainWindow::analysisFinished);
    QAction* bar = fix_action(window, 6);
    QVERIFY(bar);
    bar->trigger();
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(undo->count(), steps + 1);
    const BeatTrack& marked = window.snapshot()->result->beats;
    QCOMPARE(marked.times_s, beats);  // the beats stay where they were
    QVERIFY(marked.meter > 0);
    QVERIFY(starts_bar(marked.downbeats_s, downbeat));
    QVERIFY(!starts_bar(marked.downbeats_s, beats[k + 1]));
    for (BeatLines* lines : window.timeline()->beatLines())
      QVERIFY(starts_bar(lines->bars(), downbeat));

    const QString path = dir.filePath(QStringLiteral("bars.json"));
    window.session()->save(path);
    MainWindow reopened;
    // Its own recovery folder: no other test's autosave is offered to it.
    reopened.recovery()->autosave()->setRecoveryDirectory(dir.filePath(QStringLiteral("again")));
    reopened.show();
    QSignalSpy reopened_finished(&reopened, &MainWindow::analysisFinished);
    reopened.openFromCommandLine(path, {}, {});
    QVERIFY(reopened_finished.wait(kTimeoutMs));
    QCOMPARE(reopened.session()->job().downbeat_s.value_or(-1.0), downbeat);
    QVERIFY(starts_bar(reopened.snapshot()->result->beats.downbeats_s, downbeat));

    // "The detected bars" takes the mark away (a step of its own); undo brings it back.
    QAction* detected_bars = fix_action(window, 7);
    QVERIFY(detected_bars);
    detected_bars->trigger();
    QVERIFY(finished.wait(kTimeoutMs));
    QVERIFY(!window.session()->job().downbeat_s);
    QCOMPARE(window.snapshot()->result->beats.downbeats_s, found_bars);
    undo->undo();
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(window.session()->job().downbeat_s.value_or(-1.0), downbeat);
  }
};

QTEST_MAIN(TestTempoFix)
#include "test_tempo_fix.moc"
