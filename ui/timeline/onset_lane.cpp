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
  const QPen pens[2] = {QPen(QColor(235, 120, 0), 2),
                        QPen(QColor(120, 60, 170), 1.5, Qt::DashLine)};
  for (int i = 0; i < 2; ++i) {
    preview_[i] = plot->addGraph(x, y);
    preview_[i]->setPen(pens[i]);
    preview_[i]->removeFromLegend();
  }
  retranslate();
}

void OnsetLane::setClockPreview(const std::vector<double>& best,
                                const std::vector<double>& second) {
  preview_best_ = best;
  const std::vector<double>* lists[2] = {&best, &second};
  for (int i = 0; i < 2; ++i) {
    QVector<double> keys, values;
    for (double t : *lists[i]) {
      keys << t << t << t;
      values << 0.0 << 1.05 << qQNaN();
    }
    preview_[i]->setData(keys, values, true);
  }
}

void OnsetLane::retranslate() {
  rect()
      ->axis(QCPAxis::atLeft)
      ->setLabel(tr("Onsets"));  // short: the lane is low (the curve is named in full)
  onset_->setName(tr("Onset function"));
  beats_.setNames(tr("Beats"), tr("Edited beats"), tr("Bars"));
}

void OnsetLane::setSnapshot(const AnalysisSnapshot& snapshot) {
  // D(t), scaled and on the motion clock, was prepared in the analysis worker (no copy here).
  if (snapshot.onset_plot && snapshot.onset_plot->curve)
    onset_->setData(snapshot.onset_plot->curve);
  else
    onset_->setData(QSharedPointer<QCPGraphDataContainer>::create());  // never clear a shared one
  beats_.setSnapshotBeats(snapshot.result ? snapshot.result->beats.times_s : std::vector<double>{});
  beats_.setBars(snapshot.result ? snapshot.result->beats.downbeats_s : std::vector<double>{});
}

void OnsetLane::visibleRangeChanged(double start, double end) {
  beats_.visibleRangeChanged(start, end, rect()->width());
}

}  // namespace kp::ui
