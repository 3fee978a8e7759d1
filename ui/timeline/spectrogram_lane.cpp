#include "timeline/spectrogram_lane.h"

#include <cmath>

#include <QFontMetrics>

#include <qcustomplot.h>

namespace kp::ui {

namespace {
constexpr double kMinimumLogHz = 40.0;
constexpr int kMaximumColumns = 2400;
}  // namespace

SpectrogramLane::SpectrogramLane(QCustomPlot* plot, QCPAxisRect* rect)
    : TimelineLane(rect),
      map_(new QCPColorMap(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft))),
      // Edited beats: solid and twice as wide as the dashed detected ones, in amber, which the
      // thermal colours of a quiet spectrogram do not reach.
      beats_(plot, rect, QPen(QColor(120, 220, 255, 210), 1, Qt::DashLine),
             QPen(QColor(255, 200, 0), 2), 4096.0) {
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  map_->setGradient(QCPColorGradient(QCPColorGradient::gpThermal));
  map_->setDataRange(QCPRange(0, 255));
  map_->setInterpolate(false);
  map_->setTightBoundary(true);
  y->setRange(0, 1);
  retranslate();
}

void SpectrogramLane::retranslate() {
  rect()->axis(QCPAxis::atLeft)->setLabel(tr("Spectrogram"));
  beats_.setNames(tr("Beats"), tr("Edited beats"), tr("Bars"));
}

void SpectrogramLane::setSnapshot(const AnalysisSnapshot& snapshot) {
  pyramid_ = snapshot.spectrogram;
  clocks_ = snapshot.result ? snapshot.result->clocks() : TimeMapping{};
  beats_.setSnapshotBeats(snapshot.result ? snapshot.result->beats.times_s : std::vector<double>{});
  beats_.setBars(snapshot.result ? snapshot.result->beats.downbeats_s : std::vector<double>{});
  visibleRangeChanged(start_, end_);
}

void SpectrogramLane::setLogFrequency(bool log) {
  if (log == log_frequency_) return;
  log_frequency_ = log;
  visibleRangeChanged(start_, end_);
}

void SpectrogramLane::visibleRangeChanged(double start, double end) {
  start_ = start;
  end_ = end;
  beats_.visibleRangeChanged(start, end, rect()->width());
  QCPColorMapData* data = map_->data();
  if (!pyramid_ || pyramid_->empty()) {
    data->setSize(1, 1);
    data->setCell(0, 0, 0);
    map_->setVisible(false);
    // No music: no frequency axis either (an empty text ticker shows no ticks).
    rect()->axis(QCPAxis::atLeft)->setTicker(QSharedPointer<QCPAxisTickerText>::create());
    return;
  }
  map_->setVisible(true);
  const QRect r = rect()->rect();
  sampled_size_ = r.size();
  const int columns = std::clamp(r.width(), 16, kMaximumColumns);
  const int wanted_rows = std::clamp(r.height(), 16, 512);
  const int rows = log_frequency_ ? wanted_rows : std::min(wanted_rows, pyramid_->bins());
  const auto bins = pyramid_->rows(rows, log_frequency_, kMinimumLogHz);
  // The pyramid is on the audio clock (analysis/time_mapping.h).
  pyramid_->sample(clocks_.audio_time(start), clocks_.audio_time(end), columns, bins, cells_);

  data->setSize(columns, rows);
  const double column_s = (end - start) / columns;
  data->setRange(QCPRange(start + column_s / 2, end - column_s / 2), QCPRange(0.5, rows - 0.5));
  for (int c = 0; c < columns; ++c) {
    const std::uint8_t* column = &cells_[std::size_t(c) * rows];
    for (int row = 0; row < rows; ++row) data->setCell(c, row, column[row]);
  }
  rect()->axis(QCPAxis::atLeft)->setRange(0, rows);
  updateFrequencyTicks(rows);
}

void SpectrogramLane::refreshIfResized() {
  if (rect()->rect().size() != sampled_size_) visibleRangeChanged(start_, end_);
}

void SpectrogramLane::updateFrequencyTicks(int rows) {
  const double nyquist = pyramid_->bins() * pyramid_->bin_hz();
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  auto row_of = [&](double hz) {
    if (log_frequency_)
      return rows * std::log(hz / kMinimumLogHz) / std::log(nyquist / kMinimumLogHz);
    return rows * hz / nyquist;
  };
  const double log_ticks[] = {100, 300, 1000, 3000, 10000};
  const double linear_ticks[] = {2000, 4000, 8000, 12000, 16000, 20000};
  // Ticks whose labels would touch the one below are left out (a low lane, a large text size).
  const double line = QFontMetrics(rect()->axis(QCPAxis::atLeft)->tickLabelFont()).height();
  const double pixels_per_row = double(std::max(1, rect()->height())) / rows;
  double last_row = -1e9;
  auto add = [&](double hz) {
    if (hz >= nyquist) return;
    const double row = row_of(hz);
    if ((row - last_row) * pixels_per_row < 1.1 * line) return;
    last_row = row;
    const QString label = hz >= 1000 ? tr("%1 kHz").arg(hz / 1000) : tr("%1 Hz").arg(hz);
    ticker->addTick(row, label);
  };
  if (log_frequency_)
    for (double hz : log_ticks) add(hz);
  else
    for (double hz : linear_ticks) add(hz);
  rect()->axis(QCPAxis::atLeft)->setTicker(ticker);
}

}  // namespace kp::ui
