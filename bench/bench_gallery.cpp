// The key pose gallery with a 10-minute piece's key poses (about 330): how long the strip takes
// to build, to paint what is on screen, to show a review decision (in place) and an added key pose
// (the strip built again), and to scroll through every page, drawing each figure the first time
// it is shown. Wall time and process CPU time; run under xvfb-run (bench/README.md).
#include <QApplication>
#include <QElapsedTimer>
#include <QScrollArea>
#include <QScrollBar>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>

#include "motion/body_model.h"
#include "skeleton/key_pose_gallery.h"
#include "skeleton/key_pose_thumbnail.h"
#include "synth/performance_synth.h"

namespace {

struct Timing {
  double wall_ms = 0.0, cpu_ms = 0.0;
};

template <typename F>
Timing timed(F&& f) {
  QElapsedTimer wall;
  const std::clock_t cpu = std::clock();
  wall.start();
  f();
  return {double(wall.nsecsElapsed()) / 1e6, 1e3 * double(std::clock() - cpu) / CLOCKS_PER_SEC};
}

void report(const char* what, Timing t) {
  std::printf("%-52s %8.1f ms wall %8.1f ms CPU\n", what, t.wall_ms, t.cpu_ms);
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  const double minutes = argc > 1 ? std::atof(argv[1]) : 10.0;
  kp::synth::SynthSettings settings;
  settings.duration_s = 60.0 * minutes;
  settings.fps = 60.0;
  auto clip = std::make_shared<kp::MotionClip>(kp::synth::synthesize_performance(settings).markers);
  const kp::BodyModel body = kp::BodyModel::detect(*clip);
  // The paper's pieces have a key pose every 1.8 s or so: 330 in 10 minutes.
  std::vector<kp::KeyPose> keys;
  for (double t = 0.9; t < settings.duration_s; t += 1.8) {
    kp::KeyPose k;
    k.id = int(keys.size()) + 1;
    k.time_s = t;
    keys.push_back(k);
  }
  std::printf("%zu key poses over %.0f s, %d points per frame, window 1400 x 220\n", keys.size(),
              settings.duration_s, clip->point_count());

  kp::ui::KeyPoseGallery gallery;
  gallery.resize(1400, 220);
  gallery.setClip(clip, body);
  report("build the strip (setKeyPoses)", timed([&] { gallery.setKeyPoses(keys); }));
  report("show and first paint (figures on screen drawn)", timed([&] {
           gallery.show();
           while (!gallery.isVisible() || gallery.figures().renderCount() == 0) app.processEvents();
           gallery.repaint();
         }));
  const int first = gallery.figures().renderCount();
  std::printf("%-52s %8d of %zu\n", "figures drawn after the first paint", first, keys.size());
  report("repaint the visible strip (figures cached)", timed([&] { gallery.repaint(); }));

  keys[3].status = kp::KeyPoseStatus::Rejected;
  report("reject one (in place) and repaint", timed([&] {
           gallery.setKeyPoses(keys);
           gallery.repaint();
         }));
  kp::KeyPose added;
  added.id = 10000;
  added.time_s = 2.0;
  added.status = kp::KeyPoseStatus::Added;
  keys.push_back(added);
  const int rebuilds = gallery.rebuildCount();
  report("add one (strip built again) and repaint", timed([&] {
           gallery.setKeyPoses(keys);
           app.processEvents();
           gallery.repaint();
         }));
  if (gallery.rebuildCount() != rebuilds + 1) std::printf("unexpected: no rebuild\n");

  auto* scroll = gallery.findChild<QScrollArea*>();
  QScrollBar* bar = scroll->horizontalScrollBar();
  int pages = 0;
  const Timing through = timed([&] {
    for (int v = 0;; v += bar->pageStep(), ++pages) {
      bar->setValue(std::min(v, bar->maximum()));
      gallery.repaint();
      app.processEvents();
      if (v >= bar->maximum()) break;
    }
    ++pages;
  });
  std::printf("%-52s %8.1f ms wall %8.1f ms CPU per page (%d pages)\n",
              "scroll through every page (new figures drawn)", through.wall_ms / pages,
              through.cpu_ms / pages, pages);
  std::printf("%-52s %8d (%.2f ms CPU each, drawing included)\n", "figures drawn in all",
              gallery.figures().renderCount(),
              through.cpu_ms / std::max(1, gallery.figures().renderCount() - first));
  const Timing back = timed([&] {
    for (int v = bar->maximum(); v >= 0; v -= bar->pageStep()) {
      bar->setValue(v);
      gallery.repaint();
      app.processEvents();
    }
  });
  std::printf("%-52s %8.1f ms wall %8.1f ms CPU per page\n", "scroll back (all cached)",
              back.wall_ms / pages, back.cpu_ms / pages);
  return 0;
}
