#pragma once
// The worker thread's side of AnalysisRunner: the pipeline (which caches each stage) and the
// pieces of the last snapshot that a new one can share when their stage did not re-run, so a
// threshold change copies neither the spectrogram nor the speed curves. Worker thread only.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "analysis/pipeline.h"
#include "analysis_snapshot.h"
#include "runner/analysis_job.h"
#include "runner/input_files.h"

namespace kp::ui {

class AnalysisWorkState {
public:
  // Returns null when `cancel` was set before the job finished. Throws FileError for unreadable
  // files and std::exception for any other failure.
  std::shared_ptr<const AnalysisSnapshot> run(const AnalysisJob& job, int generation,
                                              const std::function<void(double)>& progress,
                                              const std::atomic<bool>* cancel);

private:
  // What a stage's output depends on; the output is reused while it stays the same.
  struct StageKey {
    const void* input = nullptr;
    QString file;  // the music: its path and modification time (InputFiles::audioIdentity)
    std::map<std::string, double> values;
    bool operator==(const StageKey&) const = default;
  };
  static StageKey key_for(const void* input, const QString& file, const Parameters& parameters,
                          Stage stage);

  InputFiles files_;
  AnalysisPipeline pipeline_;
  StageKey audio_key_, motion_key_;
  double audio_duration_s_ = 0.0;  // of the music last decoded
  std::shared_ptr<const AudioAnalysis> audio_;
  std::shared_ptr<const SpectrogramPyramid> pyramid_;
  std::shared_ptr<const SpeedCurves> speeds_;
  std::shared_ptr<const SpeedPlotData> speed_plot_;
  std::shared_ptr<const OnsetPlotData> onset_plot_;  // rebuilt when the audio or offset changes
};

}  // namespace kp::ui
