// bench_ui: the workspace window on a 10-minute performance (targets: bench/README.md).
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/bench_ui [DIR]
// DIR holds music.wav + motion.c3d (made with `keypose synth --seed 11 --duration 600` when
// missing; default /tmp/kp_bench_ui_600). Reports:
//  - open to full first paint: window created, files opened, analysis finished, timeline painted
//    (target <= 2 s);
//  - the longest stall of the UI thread while the analysis runs and the window then shows it
//    (a 2 ms timer's largest gap; target <= 50 ms);
//  - redraw rates for zoom, pan and playback with the piece loaded (target >= 30 fps);
//  - the process's peak resident memory (target <= 500 MB).
// Beside each wall-clock figure, the process's CPU time (all threads): on a machine shared with
// other work, CPU time is what an idle machine's wall time would be.
#include <qcustomplot.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTimer>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>

#include "main_window.h"
#include "skeleton/skeleton_view.h"
#include "time_cursor.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"

using namespace kp::ui;

namespace {
long status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::stol(line.substr(std::string(field).size()));
  return -1;
}

// CPU time of the whole process, all threads, in seconds.
double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + t.tv_nsec / 1e9;
}

struct Rate {
  double fps = 0.0;  // wall clock
  double cpu_ms_per_frame = 0.0;
};

// Frames per second of `step` followed by a synchronous repaint of the timeline.
template <class Step>
Rate redraw_rate(QApplication& app, TimelineWidget* timeline, int frames, Step step) {
  QElapsedTimer clock;
  clock.start();
  const double cpu0 = cpu_s();
  for (int i = 0; i < frames; ++i) {
    step(i);
    app.processEvents();          // queued replots run here
    timeline->plot()->repaint();  // and reach the screen before the next frame
  }
  return {frames / (clock.nsecsElapsed() / 1e9), (cpu_s() - cpu0) * 1e3 / frames};
}
}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("KeyposeBench"));
  const QString dir =
      argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("/tmp/kp_bench_ui_600");
  const QString music = dir + "/music.wav", motion = dir + "/motion.c3d";
  if (!QFile::exists(music) || !QFile::exists(motion)) {
    // In another process, so that the synthesizer's memory is not counted as the window's.
    std::printf("writing a 600 s performance to %s ...\n", qPrintable(dir));
    const QString keypose = QCoreApplication::applicationDirPath() + "/keypose";
    const int rc =
        QProcess::execute(keypose, {"synth", "--out", dir, "--seed", "11", "--duration", "600"});
    if (rc != 0) {
      std::fprintf(stderr, "%s synth failed (%d)\n", qPrintable(keypose), rc);
      return 1;
    }
  }
  const long rss_before_kb = status_kb("VmRSS:");

  QElapsedTimer open_clock;
  open_clock.start();
  const double open_cpu0 = cpu_s();
  MainWindow window;
  window.setProperty("noDialogs", true);
  window.resize(1600, 1000);
  window.show();

  // The UI thread's responsiveness while the analysis runs: a 2 ms timer's largest gap.
  QElapsedTimer since_tick;
  since_tick.start();
  qint64 worst_gap_ns = 0, worst_gap_end_ns = 0, analysed_ns = 0;
  bool analysing = true;
  QTimer probe;
  probe.setInterval(2);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    if (analysing && since_tick.nsecsElapsed() > worst_gap_ns) {
      worst_gap_ns = since_tick.nsecsElapsed();
      worst_gap_end_ns = open_clock.nsecsElapsed();
    }
    since_tick.restart();
  });
  probe.start();

  bool finished = false;
  QString failure;
  QObject::connect(&window, &MainWindow::analysisFinished, [&] {
    finished = true;
    analysed_ns = open_clock.nsecsElapsed();
  });
  QObject::connect(&window, &MainWindow::analysisFailed, [&](const QString& m) { failure = m; });
  // The first paint as the window does it by itself: its first timeline replot once the
  // snapshot has arrived.
  qint64 painted_ns = 0;
  double painted_cpu_s = 0.0;
  QObject::connect(window.timeline()->plot(), &QCustomPlot::afterReplot, [&] {
    if (!finished || painted_ns) return;
    painted_ns = open_clock.nsecsElapsed();
    painted_cpu_s = cpu_s() - open_cpu0;
  });
  window.openFromCommandLine({}, music, motion);
  while (!finished && failure.isEmpty()) app.processEvents(QEventLoop::WaitForMoreEvents);
  if (!failure.isEmpty()) {
    std::fprintf(stderr, "analysis failed: %s\n", qPrintable(failure));
    return 1;
  }
  // The stall probe keeps watching while the window shows the analysis (the replots, the 3D
  // frame and the paints that follow the snapshot), and a little longer.
  QElapsedTimer settle;
  settle.start();
  while ((!painted_ns || settle.elapsed() < 300) && settle.elapsed() < 10000)
    app.processEvents(QEventLoop::WaitForMoreEvents);
  analysing = false;
  probe.stop();
  if (!painted_ns) {
    std::fprintf(stderr, "the timeline never replotted after the analysis\n");
    return 1;
  }
  const double open_s = painted_ns / 1e9, open_cpu_s = painted_cpu_s;

  struct Rates {
    Rate zoom, pan, pan_all, play;
  };
  auto measure = [&](TimelineWidget* timeline, TimelineViewport* view, TimeCursor* cursor) {
    const double duration = view->duration();
    const int frames = 90;
    Rates r;
    view->zoomToFit();
    r.zoom = redraw_rate(app, timeline, frames, [&](int i) {
      // In and out again: from the whole piece down to ~5 s and back.
      view->zoom(i < frames / 2 ? 1.15 : 1 / 1.15, duration * 0.4);
    });
    view->setRange(0, 60);
    r.pan = redraw_rate(app, timeline, frames, [&](int) { view->pan(2.0); });
    view->zoomToFit();
    r.pan_all = redraw_rate(app, timeline, frames,
                            [&](int i) { view->setRange(i * 2.0, duration - 120 + i * 2.0); });
    view->setRange(100, 130);
    r.play = redraw_rate(app, timeline, frames * 2, [&](int i) {
      cursor->setTime(100.0 + i / 60.0);
      view->follow(cursor->time());
    });
    return r;
  };
  // The whole window, 3D view included (which draws with OpenGL into an image of its own, so
  // the window itself stays raster).
  auto* skeleton = window.findChild<SkeletonView*>();
  const long long frames_3d_before = skeleton ? skeleton->framesDrawn() : 0;
  const Rates in_window = measure(window.timeline(), window.viewport(), window.cursor());
  // Playback moves the 3D view too: how many frames it drew while the window was measured.
  const long long frames_3d = (skeleton ? skeleton->framesDrawn() : 0) - frames_3d_before;
  // The same timeline, same data, in a window of its own: what the rest of the window costs.
  TimeCursor solo_cursor;
  TimelineViewport solo_view;
  TimelineWidget solo(&solo_cursor, &solo_view);
  solo.resize(1600, 650);
  solo.show();
  solo.setSnapshot(window.snapshot());
  app.processEvents();
  const Rates alone = measure(&solo, &solo_view, &solo_cursor);
  const double duration = window.viewport()->duration();

  const long rss_kb = status_kb("VmRSS:"), peak_kb = status_kb("VmHWM:");
  std::printf("performance: %s (%.1f s)\n", qPrintable(dir), duration);
  std::printf("open to full first paint:    %.2f s   (CPU %.2f s; target <= 2 s)\n", open_s,
              open_cpu_s);
  std::printf(
      "longest UI stall, analysing: %.1f ms  (target <= 50 ms; it ended %.2f s after "
      "the start, the snapshot arrived at %.2f s)\n",
      worst_gap_ns / 1e6, worst_gap_end_ns / 1e9, analysed_ns / 1e9);
  std::printf("redraw, frames/s (CPU ms/frame); target >= 30   in the window    timeline alone\n");
  auto row = [](const char* what, Rate w, Rate a) {
    std::printf("  %-32s %6.0f (%5.1f)   %6.0f (%5.1f)\n", what, w.fps, w.cpu_ms_per_frame, a.fps,
                a.cpu_ms_per_frame);
  };
  row("zoom (whole piece <-> 5 s)", in_window.zoom, alone.zoom);
  row("pan, 60 s view", in_window.pan, alone.pan);
  row("pan, 8-minute view", in_window.pan_all, alone.pan_all);
  row("playback (cursor + page turns)", in_window.play, alone.play);
  std::printf("3D view frames drawn while the window was measured: %lld\n", frames_3d);
  if (auto snap = window.snapshot(); snap && snap->spectrogram)
    std::printf("spectrogram: %d frames x %d bins; display pyramid %.0f MB\n",
                snap->spectrogram->frames(), snap->spectrogram->bins(),
                snap->spectrogram->memory_bytes() / 1048576.0);
  std::printf("memory: resident %.0f MB, peak %.0f MB (before opening %.0f MB; target <= 500 MB)\n",
              rss_kb / 1024.0, peak_kb / 1024.0, rss_before_kb / 1024.0);
  const bool ok = open_s <= 2.0 && worst_gap_ns <= 50'000'000 && in_window.zoom.fps >= 30 &&
                  in_window.pan.fps >= 30 && in_window.pan_all.fps >= 30 &&
                  in_window.play.fps >= 30 && peak_kb <= 500 * 1024;
  std::printf("%s\n", ok ? "all targets met" : "TARGETS MISSED");
  return ok ? 0 : 3;
}
