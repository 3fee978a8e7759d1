#pragma once
// The spectrogram lane: a QCPColorMap resampled, on every change of the visible range, from the
// level of the SpectrogramPyramid that has about one frame per pixel, so the cost of a redraw
// depends on the lane's size in pixels, not on the length of the piece. Beat lines on top
// (detected and edited ones, BeatLines).
#include <cstdint>
#include <memory>
#include <vector>

#include <QCoreApplication>
#include <QSize>

#include "analysis/time_mapping.h"
#include "timeline/beat_lines.h"
#include "timeline/timeline_lane.h"

class QCPColorMap;

namespace kp::ui {

class SpectrogramLane : public TimelineLane {
  Q_DECLARE_TR_FUNCTIONS(kp::ui::SpectrogramLane)
public:
  SpectrogramLane(QCustomPlot* plot, QCPAxisRect* rect);

  int stretch() const override { return 26; }
  double minimumTextLines() const override { return 3.0; }
  void setSnapshot(const AnalysisSnapshot& snapshot) override;
  void visibleRangeChanged(double start, double end) override;
  void retranslate() override;

  // After a layout change: resamples when the lane's size in pixels changed.
  void refreshIfResized();
  void setLogFrequency(bool log);
  bool logFrequency() const { return log_frequency_; }
  BeatLines& beatLines() { return beats_; }

private:
  void updateFrequencyTicks(int rows);

  QCPColorMap* map_;
  BeatLines beats_;
  std::shared_ptr<const SpectrogramPyramid> pyramid_;
  TimeMapping clocks_;  // the pyramid is on the audio clock
  bool log_frequency_ = true;
  double start_ = 0.0, end_ = 10.0;
  std::vector<std::uint8_t> cells_;  // reused between redraws
  QSize sampled_size_;
};

}  // namespace kp::ui
