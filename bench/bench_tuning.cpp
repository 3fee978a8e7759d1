// bench/README.md: on a 10-minute performance, the time from a threshold change to its result.
//  1. core: AnalysisPipeline::set_parameters + run() (the rules stage only), median and max of 40;
//  2. UI path: a threshold panel spin box edit -> the panel's 30 ms throttle -> AnalysisRunner
//     (worker thread, rules only) -> snapshot delivered on the UI thread -> results box updated,
//     both from the edit (throttle included) and from the throttled emission.
// Usage: bench_tuning [FOLDER]  (FOLDER: where to write the performance; default a temp folder).
// Run under xvfb-run or with QT_QPA_PLATFORM=offscreen.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include "analysis/pipeline.h"
#include "audio/audio_file.h"
#include "motion/motion_file.h"
#include "runner/analysis_runner.h"
#include "ten_minute_performance.h"
#include "tuning/parameter_panel.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void print(const char* what, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::printf("  %-58s median %7.2f ms, max %7.2f ms (n=%zu)\n", what, ms[ms.size() / 2], ms.back(),
              ms.size());
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  std::setvbuf(stdout, nullptr, _IONBF, 0);  // figures appear as measured
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "kp_bench_tuning";
  const auto files = write_ten_minute_performance(dir);
  std::printf("10-minute performance in %s\n", dir.string().c_str());

  // 1. The rules stage in the core pipeline.
  {
    kp::AnalysisInputs in;
    in.audio = std::make_shared<kp::AudioBuffer>(kp::load_audio(files.music));
    in.motion = std::make_shared<kp::MotionClip>(kp::load_motion(files.c3d));
    kp::AnalysisPipeline pipeline;
    pipeline.set_inputs(in);
    pipeline.run();
    kp::Parameters p;
    std::vector<double> ms;
    for (int i = 0; i < 40; ++i) {
      p.set("hands.stop_ratio", 0.10 + 0.002 * i);
      const auto t0 = Clock::now();
      pipeline.set_parameters(p);
      pipeline.run();
      ms.push_back(ms_since(t0));
    }
    std::printf("core: %zu key poses (music-aware), %zu (motion only)\n",
                pipeline.result().keyposes_by_method[0].size(),
                pipeline.result().keyposes_by_method[1].size());
    print("change -> rules result (AnalysisPipeline)", ms);
  }

  // 2. Through the panel and the runner, as the window wires them.
  kp::ui::ParameterPanel panel(nullptr, QString::fromStdString((dir / "settings.ini").string()));
  panel.resize(420, 900);
  panel.show();
  kp::ui::AnalysisRunner runner;
  kp::ui::AnalysisJob job;
  job.audio_path = QString::fromStdString(files.music);
  job.motion_path = QString::fromStdString(files.c3d);
  Clock::time_point emitted;
  bool shown = false;
  QObject::connect(&panel, &kp::ui::ParameterPanel::parametersEdited, &panel,
                   [&](const kp::Parameters& p) {
                     emitted = Clock::now();
                     job.parameters = p;
                     runner.request(job);
                   });
  QObject::connect(&runner, &kp::ui::AnalysisRunner::finished, &panel,
                   [&](std::shared_ptr<const kp::ui::AnalysisSnapshot> snap) {
                     panel.showResult(*snap->result);
                     panel.repaint();  // the results box drawn, not just its text set
                     shown = true;
                   });
  auto wait_shown = [&] {
    QEventLoop loop;
    QTimer poll;
    QElapsedTimer waited;
    waited.start();
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
      if (shown || waited.elapsed() > 120000) loop.quit();  // never hang the bench
    });
    poll.start(0);
    loop.exec();
    return shown;
  };
  const auto t_open = Clock::now();
  runner.request(job);  // the first, whole analysis
  wait_shown();
  std::printf("ui: first analysis %.2f s\n", ms_since(t_open) / 1e3);

  // The same rule-stage threshold as part 1, found by its label as a screen reader would.
  const QString label = QString::fromStdString(kp::find_parameter_spec("hands.stop_ratio")->label);
  QDoubleSpinBox* spin = nullptr;
  for (auto* candidate : panel.findChildren<QDoubleSpinBox*>())
    if (candidate->accessibleName() == label) spin = candidate;
  if (!spin) {
    std::fprintf(stderr, "bench_tuning: no spin box named %s\n", label.toUtf8().constData());
    return 1;
  }
  std::vector<double> from_edit, from_emit;
  for (int i = 0; i < 40; ++i) {
    shown = false;
    // Alternating between two values a step apart: every edit really changes the threshold.
    const double v = spin->value() + (i % 2 ? -1.0 : 1.0) * spin->singleStep();
    const auto t0 = Clock::now();
    spin->setValue(v);
    if (!wait_shown()) {
      std::fprintf(stderr, "bench_tuning: no result 2 minutes after an edit\n");
      return 1;
    }
    from_edit.push_back(ms_since(t0));
    from_emit.push_back(ms_since(emitted));
  }
  std::printf("ui: edited '%s'\n", spin->accessibleName().toUtf8().constData());
  print("edit -> results box repainted (incl. 30 ms throttle)", from_edit);
  print("throttled emission -> runner -> results box repainted", from_emit);
  if (argc <= 1) fs::remove_all(dir);
  return 0;
}
