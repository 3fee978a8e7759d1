#pragma once
// The speed of one body part (m/s) with its two thresholds (a stop must be slower than the lower
// line; the movement between stops must exceed the upper one) and its candidates. Left parts are
// red and right parts green (Vicon, Mokka), always with the letter L or R in the label as well.
#include <QColor>
#include <QCoreApplication>

#include "motion/speed_curves.h"
#include "timeline/timeline_lane.h"

class QCPItemStraightLine;

namespace kp::ui {

class SpeedLane : public TimelineLane {
  Q_DECLARE_TR_FUNCTIONS(kp::ui::SpeedLane)
public:
  SpeedLane(QCustomPlot* plot, QCPAxisRect* rect, Part part);

  int stretch() const override { return 9; }
  // Four of them: at a large text size they give up height first (two ticks still fit).
  double minimumTextLines() const override { return 2.6; }
  void setSnapshot(const AnalysisSnapshot& snapshot) override;
  void retranslate() override;

  Part part() const { return part_; }
  // The threshold lines (m/s), for ThresholdDrag to move while one is dragged.
  QCPItemStraightLine* stopLine() const { return stop_line_; }
  QCPItemStraightLine* peakLine() const { return peak_line_; }
  static QColor colour(Part part);
  static QString label(Part part);  // translated, e.g. "L hand"

private:
  Part part_;
  QCPGraph* speed_;
  QCPGraph* candidates_;
  QCPItemStraightLine* stop_line_;
  QCPItemStraightLine* peak_line_;
};

}  // namespace kp::ui
