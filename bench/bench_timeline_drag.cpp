// Dragging on the timeline of a 10-minute performance, in the workspace window (bench/README.md):
//  1. threshold line: one pointer move -> ThresholdDrag moves the lines -> full replot;
//  2. threshold line: one pointer move -> the panel's throttle -> the rules re-run -> the new
//     snapshot shown (MainWindow::analysisFinished);
//  3. beat line: one pointer move -> the beat moves in the review model, both lanes follow ->
//     full replot.
// Median and max of wall time, and the process CPU time per step beside them (the machine may be
// shared). Usage (needs a display):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/bench_timeline_drag [FOLDER]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <vector>

#include <qcustomplot.h>
#include <QApplication>
#include <QEventLoop>
#include <QMouseEvent>
#include <QTimer>

#include "main_window.h"
#include "review/key_pose_model.h"
#include "ten_minute_performance.h"
#include "timeline/speed_lane.h"
#include "timeline/threshold_drag.h"
#include "timeline/timeline_viewport.h"
#include "timeline/timeline_widget.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Step {
  double wall_ms, cpu_ms;
};

void print(const char* what, std::vector<Step> steps) {
  std::vector<double> wall, cpu;
  for (const Step& s : steps) {
    wall.push_back(s.wall_ms);
    cpu.push_back(s.cpu_ms);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  std::printf("  %-52s wall median %7.2f ms, max %7.2f ms; CPU median %7.2f ms (n=%zu)\n", what,
              wall[wall.size() / 2], wall.back(), cpu[cpu.size() / 2], wall.size());
}

void send(QWidget* w, QEvent::Type type, QPoint at, Qt::MouseButton button,
          Qt::MouseButtons buttons) {
  QMouseEvent e(type, QPointF(at), w->mapToGlobal(QPointF(at)), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

// Waits until the window shows a finished analysis; false after timeout_ms.
bool wait_for_analysis(kp::ui::MainWindow& window, int timeout_ms) {
  QEventLoop loop;
  bool done = false;
  const auto c = QObject::connect(&window, &kp::ui::MainWindow::analysisFinished, &loop, [&] {
    done = true;
    loop.quit();
  });
  QTimer::singleShot(timeout_ms, &loop, &QEventLoop::quit);
  loop.exec();
  QObject::disconnect(c);
  return done;
}

template <class F>
Step timed(F&& f) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  f();
  return {std::chrono::duration<double, std::milli>(Clock::now() - t0).count(),
          1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC};
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "kp_bench_drag";
  const auto files = write_ten_minute_performance(dir);

  kp::ui::MainWindow window;
  window.setProperty("noDialogs", true);
  window.resize(1600, 1000);
  window.show();
  window.openFromCommandLine({}, QString::fromStdString(files.music),
                             QString::fromStdString(files.c3d));
  if (!wait_for_analysis(window, 600000)) {
    std::fprintf(stderr, "the analysis did not finish\n");
    return 1;
  }
  kp::ui::TimelineWidget* timeline = window.timeline();
  QCustomPlot* plot = timeline->plot();
  window.viewport()->setRange(300.0, 330.0);  // a 30-second view in the middle
  timeline->replotNow();
  std::printf("10-minute performance, %zu beats; 30 s view, plot %dx%d px\n",
              window.review()->document().beats().size(), plot->width(), plot->height());

  // 1 and 2: the left hand's stop line, dragged up and down a few pixels at a time.
  kp::ui::SpeedLane* lane = timeline->speedLanes()[int(kp::Part::LeftHand)];
  QCPAxis* axis = lane->rect()->axis(QCPAxis::atLeft);
  const int x = lane->rect()->rect().center().x();
  const int y = int(std::lround(axis->coordToPixel(lane->stopLine()->point1->coords().y())));
  std::vector<Step> move_steps, rerun_steps;
  send(plot, QEvent::MouseButtonPress, {x, y}, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 60; ++i) {
    const int dy = -((i % 12) < 6 ? i % 12 : 12 - i % 12) - 3;  // up and back, never below y-3
    move_steps.push_back(timed([&] {
      send(plot, QEvent::MouseMove, {x, y + dy}, Qt::NoButton, Qt::LeftButton);
      timeline->replotNow();
    }));
  }
  // The moves above sent their first and newest values: let those re-runs finish unmeasured.
  {
    QEventLoop settle;
    QTimer::singleShot(1000, &settle, &QEventLoop::quit);
    settle.exec();
  }
  // Each step below changes the value (one ratio step or more), then waits for its result.
  for (int i = 0; i < 12; ++i) {
    const int dy = (i % 2 == 0) ? -6 : -3;
    rerun_steps.push_back(timed([&] {
      send(plot, QEvent::MouseMove, {x, y + dy}, Qt::NoButton, Qt::LeftButton);
      if (!wait_for_analysis(window, 10000)) std::fprintf(stderr, "no re-run after a move\n");
    }));
  }
  send(plot, QEvent::MouseButtonRelease, {x, y - 3}, Qt::LeftButton, Qt::NoButton);
  print("threshold: pointer move -> lines moved, replot", move_steps);
  print("threshold: pointer move -> rules re-run, shown", rerun_steps);

  // 3: a beat in the onset lane, dragged back and forth.
  const auto& beats = window.review()->document().beats();
  const auto beat =
      std::find_if(beats.begin(), beats.end(), [](const kp::Beat& b) { return b.time_s > 315.0; });
  const int bx = timeline->xAt(beat->time_s);
  const int by = timeline->beatLaneRects()[1]->rect().center().y();
  std::vector<Step> beat_steps;
  send(plot, QEvent::MouseButtonPress, {bx, by}, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 60; ++i) {
    const int dx = (i % 20) < 10 ? i % 20 : 20 - i % 20;
    beat_steps.push_back(timed([&] {
      send(plot, QEvent::MouseMove, {bx + dx, by}, Qt::NoButton, Qt::LeftButton);
      timeline->replotNow();
    }));
  }
  send(plot, QEvent::MouseButtonRelease, {bx, by}, Qt::LeftButton, Qt::NoButton);
  print("beat: pointer move -> beat moved, lanes follow, replot", beat_steps);
  return 0;
}
