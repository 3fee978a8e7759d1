#pragma once
// The Structure lane: each motion primitive between two key poses as a bar coloured by its
// movement class, its label drawn on it ("A", "B'" for a mirrored repeat). The colours come from
// one table (structureClassColour) that the Primitives dock shares; they stay clear of the red
// and green that mean left and right on this timeline.
#include <vector>

#include <QColor>
#include <QCoreApplication>

#include "analysis/primitive_classes.h"
#include "timeline/timeline_lane.h"

class QCPItemRect;
class QCPItemText;
class QCustomPlot;

namespace kp::ui {

QColor structureClassColour(int class_index);

class StructureLane : public TimelineLane {
  Q_DECLARE_TR_FUNCTIONS(kp::ui::StructureLane)
public:
  StructureLane(QCustomPlot* plot, QCPAxisRect* rect);

  int stretch() const override { return 5; }
  // Room for the rotated 'Form' label at any text size (at 1.8 lines 150 % text cut it).
  double minimumTextLines() const override { return 2.6; }
  // The structure comes from StructureResolver (the master's key poses and class decisions),
  // not from the snapshot's detection.
  void setSnapshot(const AnalysisSnapshot&) override {}
  void setStructure(const DanceStructure& structure);
  void retranslate() override;
  // A bar too narrow for its label at this zoom shows no label (letters would run together).
  void visibleRangeChanged(double start, double end) override;

  // The primitive under `time_s`, or -1 (index into the structure's occurrences).
  int occurrenceAt(double time_s) const;
  int barCount() const { return int(bars_.size()); }
  QString labelAt(int occurrence) const;

private:
  QCustomPlot* plot_;
  std::vector<QCPItemRect*> bars_;
  std::vector<QCPItemText*> labels_;
  std::vector<std::pair<double, double>> spans_;
  double shown_start_ = 0.0, shown_end_ = 0.0;  // the visible range
};

}  // namespace kp::ui
