// Drawn frames per second of the 3D skeleton view while the cursor moves as in playback: the
// target is >= 60 on Mesa llvmpipe with 40 markers (bench/README.md). Plain main rather than Google
// Benchmark: what counts is frames the widget really showed (rendered, then painted) per second
// of wall time, the window's own drawing included, not a loop around one function.
//
//   xvfb-run -a -s '-screen 0 1600x1000x24' build/bin/bench_skeleton [seconds] [width height]
//
// Two scenes: the 40-marker C3D dance (c3d.org sample 13, Dance1.c3d; its markers are unnamed,
// so markers only), and a synthetic dancer of 39 Plug-in Gait markers at 120 fps with everything
// the view draws: stick figure, L/R labels, hand and foot trails, centre of mass and shadow.
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <memory>

#include "motion/body_model.h"
#include "motion/motion_file.h"
#include "motion/motion_processing.h"
#include "skeleton/skeleton_view.h"
#include "synth/performance_synth.h"
#include "time_cursor.h"

namespace {

struct BenchScene {
  std::shared_ptr<kp::MotionClip> clip;
  kp::BodyModel body;
  std::vector<Eigen::Vector3f> com;
  std::string what;
};

BenchScene dance_c3d() {
  BenchScene s;
  s.clip = std::make_shared<kp::MotionClip>(
      kp::load_motion(KP_SHARED_DATA_DIR "/c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d"));
  s.what = "Dance1.c3d, markers only";
  return s;
}

BenchScene synthetic_dancer() {
  kp::synth::SynthSettings settings;
  settings.duration_s = 20.0;
  settings.fps = 120.0;
  BenchScene s;
  s.clip = std::make_shared<kp::MotionClip>(kp::synth::synthesize_performance(settings).markers);
  s.body = kp::BodyModel::detect(*s.clip);
  s.com = kp::process_motion(*s.clip, s.body).com;
  s.what = "synthetic Plug-in Gait, 120 fps, figure + trails + CoM";
  return s;
}

// Plays the clip for `seconds` (after half a second of warm-up: shaders, first buffers) the way
// the workspace does: the cursor follows a clock, moved on every event loop turn, and the view
// draws whenever it can. Wall-clock frames per second depend on how busy the machine is, so the
// process CPU time per frame (all threads, llvmpipe's included) is reported as well.
struct PlayResult {
  double fps = 0.0;
  double cpu_ms_per_frame = 0.0;
};

PlayResult play(QApplication& app, const BenchScene& scene, double seconds, int width, int height) {
  kp::ui::SkeletonView view;
  if (!view.openGLProblem().isEmpty()) {
    std::fprintf(stderr, "no usable OpenGL: %s\n", qPrintable(view.openGLProblem()));
    return {};
  }
  kp::ui::TimeCursor cursor;
  cursor.setDuration(scene.clip->duration_s());
  view.setClip(scene.clip, scene.body);
  if (!scene.com.empty()) view.setCentreOfMass(scene.com);
  view.setTimeCursor(&cursor);
  view.resize(width, height);
  view.show();

  QElapsedTimer clock;
  long long first_frames = 0;
  std::clock_t first_cpu = 0;
  QTimer tick;
  tick.setInterval(0);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const double t = double(clock.nsecsElapsed()) * 1e-9;
    cursor.setTime(std::fmod(t, std::max(0.1, scene.clip->duration_s())));
    if (t >= seconds) app.quit();
  });
  QTimer::singleShot(500, [&] {
    first_frames = view.framesDrawn();
    first_cpu = std::clock();
    clock.start();
    tick.start();
  });
  app.exec();
  const double elapsed = double(clock.nsecsElapsed()) * 1e-9;
  const double cpu = double(std::clock() - first_cpu) / CLOCKS_PER_SEC;
  const double frames = double(std::max(1LL, view.framesDrawn() - first_frames));
  return {frames / elapsed, 1e3 * cpu / frames};
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  const int width = argc > 3 ? std::atoi(argv[2]) : 960,
            height = argc > 3 ? std::atoi(argv[3]) : 640;
  int failures = 0;
  for (auto make : {&dance_c3d, &synthetic_dancer}) {
    try {
      const BenchScene scene = make();
      const PlayResult r = play(app, scene, seconds, width, height);
      std::printf("%-55s %2d points, %dx%d: %6.1f drawn frames/s, %5.2f ms CPU per frame\n",
                  scene.what.c_str(), scene.clip->point_count(), width, height, r.fps,
                  r.cpu_ms_per_frame);
      failures += r.fps <= 0.0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "scene skipped: %s\n", e.what());
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
