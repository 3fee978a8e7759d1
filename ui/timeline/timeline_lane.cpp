#include "timeline/timeline_lane.h"

#include <algorithm>

#include <qcustomplot.h>

namespace kp::ui {

void TimelineLane::setImpulses(QCPGraph* graph, const std::vector<double>& times, double top) {
  QVector<double> keys(qsizetype(times.size())), values(qsizetype(times.size()), top);
  for (std::size_t i = 0; i < times.size(); ++i) keys[qsizetype(i)] = times[i];
  graph->setData(keys, values, true);
}

void TimelineLane::showImpulsesIfSparse(QCPGraph* graph, const std::vector<double>& times,
                                        double start, double end, int pixels) {
  const auto first = std::lower_bound(times.begin(), times.end(), start);
  const auto last = std::upper_bound(times.begin(), times.end(), end);
  constexpr int kPixelsPerLine = 4;
  graph->setVisible((last - first) * kPixelsPerLine <= std::max(pixels, 1));
}

}  // namespace kp::ui
