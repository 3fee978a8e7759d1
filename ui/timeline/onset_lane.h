#pragma once
// The onset function D(t) (paper eq. 1-2) with the beats found from it (and those a master
// corrected, BeatLines), on the motion clock.
#include <QCoreApplication>

#include "timeline/beat_lines.h"
#include "timeline/timeline_lane.h"

namespace kp::ui {

class OnsetLane : public TimelineLane {
  Q_DECLARE_TR_FUNCTIONS(kp::ui::OnsetLane)
public:
  OnsetLane(QCustomPlot* plot, QCPAxisRect* rect);

  int stretch() const override { return 12; }
  double minimumTextLines() const override { return 2.2; }  // no ticks
  void setSnapshot(const AnalysisSnapshot& snapshot) override;
  void retranslate() override;
  void visibleRangeChanged(double start, double end) override;
  BeatLines& beatLines() { return beats_; }

  // While the master is asked about an offset estimate: the active key poses where they would
  // fall on the music with the best mapping (solid orange) and the runner-up (dashed purple),
  // in this lane's clock (the current mapping); empty lists hide them.
  void setClockPreview(const std::vector<double>& best, const std::vector<double>& second);
  const std::vector<double>& previewBest() const { return preview_best_; }

private:
  BeatLines beats_;  // before the curve: the curve is drawn over the lines
  QCPGraph* onset_;
  QCPGraph* preview_[2];  // best, runner-up: vertical segments separated by NaN
  std::vector<double> preview_best_;
};

}  // namespace kp::ui
