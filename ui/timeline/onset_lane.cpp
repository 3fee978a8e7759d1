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
  rect()->axis(QCPAxis::atLeft)->setLabel(tr("Onsets D(t)"));
  onset_->setName(tr("Onset function"));
  beats_.setNames(tr("Beats"), tr("Edited beats"));
}

void OnsetLane::setSnapshot(const AnalysisSnapshot& snapshot) {
  const double offset = snapshot.result ? snapshot.result->offset_s : 0.0;
  QVector<double> keys, values;
  if (snapshot.audio) {
    const OnsetFunction& d = snapshot.audio->onset;
    keys.resize(qsizetype(d.values.size()));
    values.resize(keys.size());
    // Scaled so the loudest onset reaches the top: D has no physical unit worth an axis.
    float peak = 0.0f;
    for (float v : d.values) peak = std::max(peak, v);
    const double scale = peak > 0 ? 1.0 / peak : 1.0;
    for (qsizetype i = 0; i < keys.size(); ++i) {
      keys[i] = d.time(int(i)) - offset;  // motion clock
      values[i] = d.values[std::size_t(i)] * scale;
    }
  }
  onset_->setData(keys, values, true);
  beats_.setSnapshotBeats(snapshot.result ? snapshot.result->beats.times_s : std::vector<double>{});
}

void OnsetLane::visibleRangeChanged(double start, double end) {
  beats_.visibleRangeChanged(start, end, rect()->width());
}

}  // namespace kp::ui
