#include "timeline/onset_lane.h"

#include <algorithm>

#include <qcustomplot.h>

namespace kp::ui {

OnsetLane::OnsetLane(QCustomPlot* plot, QCPAxisRect* rect)
    : TimelineLane(rect),
      beats_(plot, rect, QPen(QColor(40, 90, 200, 170), 1), QPen(QColor(230, 120, 0), 2), 1.05) {
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  onset_ = plot->addGraph(x, y);
  onset_->setPen(QPen(QColor(50, 50, 50), 1));
  onset_->setAdaptiveSampling(true);
  y->setTicks(false);
  y->setTickLabels(false);
  y->setRange(0, 1.05);
  retranslate();
}

void OnsetLane::retranslate() {
  rect()
      ->axis(QCPAxis::atLeft)
      ->setLabel(tr("Onsets"));  // short: the lane is low (the curve is named in full)
  onset_->setName(tr("Onset function"));
  beats_.setNames(tr("Beats"), tr("Edited beats"));
}

void OnsetLane::setSnapshot(const AnalysisSnapshot& snapshot) {
  // D(t), scaled and on the motion clock, was prepared in the analysis worker (no copy here).
  if (snapshot.onset_plot && snapshot.onset_plot->curve)
    onset_->setData(snapshot.onset_plot->curve);
  else
    onset_->setData(QSharedPointer<QCPGraphDataContainer>::create());  // never clear a shared one
  beats_.setSnapshotBeats(snapshot.result ? snapshot.result->beats.times_s : std::vector<double>{});
}

void OnsetLane::visibleRangeChanged(double start, double end) {
  beats_.visibleRangeChanged(start, end, rect()->width());
}

}  // namespace kp::ui
