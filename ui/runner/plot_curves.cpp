#include "runner/plot_curves.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <qcustomplot.h>

namespace kp::ui {

namespace {
// Shares `points` with a new container (QVector is implicitly shared: no copy).
QSharedPointer<QCPGraphDataContainer> container_of(const QVector<QCPGraphData>& points) {
  auto container = QSharedPointer<QCPGraphDataContainer>::create();
  container->set(points, true);  // keys ascend by construction
  return container;
}
}  // namespace

SpeedPlotData speed_plot_data(const SpeedCurves& speeds) {
  SpeedPlotData plot;
  if (speeds.frame_rate <= 0) return plot;
  std::vector<float> known;
  for (Part part : kAllParts) {
    const SpeedCurve& curve = speeds[part];
    const qsizetype n = qsizetype(curve.speed.size());
    QVector<QCPGraphData> points(n);
    known.clear();
    known.reserve(std::size_t(n));
    for (qsizetype i = 0; i < n; ++i) {
      const float v = curve.speed[std::size_t(i)];
      const bool ok = (curve.valid.empty() || curve.valid[std::size_t(i)]) && std::isfinite(v);
      points[i] = QCPGraphData(speeds.time(int(i)), ok ? double(v) : qQNaN());
      if (ok) known.push_back(v);
    }
    plot.curves[int(part)] = container_of(points);
    if (!known.empty()) {
      auto nth = known.begin() + std::ptrdiff_t(0.995 * double(known.size() - 1));
      std::nth_element(known.begin(), nth, known.end());
      plot.tops[int(part)] = *nth * 1.1;
    }
  }
  return plot;
}

OnsetPlotData onset_plot_data(const OnsetFunction& onset, const TimeMapping& clocks) {
  OnsetPlotData plot;
  plot.clocks = clocks;
  const qsizetype n = qsizetype(onset.values.size());
  float peak = 0.0f;
  for (float v : onset.values) peak = std::max(peak, v);
  const double scale = peak > 0 ? 1.0 / peak : 1.0;
  QVector<QCPGraphData> points(n);
  for (qsizetype i = 0; i < n; ++i)
    points[i] =
        QCPGraphData(clocks.motion_time(onset.time(int(i))), onset.values[std::size_t(i)] * scale);
  plot.curve = container_of(points);
  return plot;
}

}  // namespace kp::ui
