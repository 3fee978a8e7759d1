#include "timeline/threshold_drag.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>
#include <QCoreApplication>
#include <QLocale>

#include "timeline/speed_lane.h"
#include "tuning/parameter_panel.h"

namespace kp::ui {

namespace {
void set_height(QCPItemStraightLine* line, double speed) {
  line->point1->setCoords(0, speed);
  line->point2->setCoords(1, speed);
  line->setVisible(speed > 0);
}
}  // namespace

ThresholdDrag::ThresholdDrag(QCustomPlot* plot, std::vector<SpeedLane*> lanes, QObject* parent)
    : QObject(parent), plot_(plot), lanes_(std::move(lanes)), label_(new QCPItemText(plot)) {
  label_->setLayer(QStringLiteral("overlay"));
  label_->setClipToAxisRect(false);
  label_->position->setType(QCPItemPosition::ptAbsolute);
  label_->setPadding(QMargins(4, 1, 4, 1));
  label_->setBrush(QColor(255, 255, 255, 230));
  label_->setPen(QPen(QColor(90, 90, 90)));
  label_->setVisible(false);
}

QCPItemStraightLine* ThresholdDrag::itemOf(const Line& line) {
  return line.peak ? line.lane->peakLine() : line.lane->stopLine();
}

std::string ThresholdDrag::parameterOf(const Line& line) {
  switch (line.lane->part()) {
    case Part::LeftHand:
    case Part::RightHand:
      return line.peak ? "hands.peak_ratio" : "hands.stop_ratio";
    case Part::LeftFoot:
    case Part::RightFoot:
      return "feet.move_ratio";  // feet have one line: the moving speed
    case Part::Com:
      break;
  }
  return line.peak ? "com.peak_ratio" : "com.stop_ratio";
}

ThresholdDrag::Line ThresholdDrag::lineAt(const QPoint& pos, int pixels) const {
  Line best;
  double best_distance = pixels;
  for (SpeedLane* lane : lanes_) {
    // A line on the lane's edge can be grabbed from just outside it too.
    if (!lane->rect()->rect().adjusted(0, -pixels, 0, pixels).contains(pos)) continue;
    for (bool peak : {false, true}) {
      const Line candidate{lane, peak};
      QCPItemStraightLine* item = itemOf(candidate);
      if (!item->visible()) continue;
      const double y =
          lane->rect()->axis(QCPAxis::atLeft)->coordToPixel(item->point1->coords().y());
      const double d = std::abs(y - pos.y());
      if (d <= best_distance) {
        best_distance = d;
        best = candidate;
      }
    }
  }
  return best;
}

ThresholdDrag::Line ThresholdDrag::pulledApart(const Line& line, int dy) const {
  if (!line) return line;
  QCPAxis* axis = line.lane->rect()->axis(QCPAxis::atLeft);
  const double stop = axis->coordToPixel(line.lane->stopLine()->point1->coords().y());
  const double peak = axis->coordToPixel(line.lane->peakLine()->point1->coords().y());
  if (!line.lane->peakLine()->visible() || std::abs(stop - peak) > 1.0) return line;
  return {line.lane, dy < 0};  // pixels grow downwards
}

void ThresholdDrag::setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot) {
  snapshot_ = std::move(snapshot);
}

bool ThresholdDrag::begin(const Line& line) {
  if (!line || !snapshot_ || !snapshot_->speeds || !snapshot_->result) return false;
  try {
    parameters_ = Parameters::from_json(snapshot_->result->parameters);
  } catch (const std::exception&) {
    parameters_ = Parameters();  // an analysis without provenance: the defaults made it
  }
  scale_ = speed_scale(*snapshot_->speeds, parameters_.get("motion.reference_percentile"));
  if (!(scale_.reference[int(line.lane->part())] > 0)) return false;  // a part that never moves
  line_ = line;
  key_ = parameterOf(line);
  before_ = parameters_.get(key_);
  QCPItemStraightLine* item = itemOf(line);
  pen_ = item->pen();
  QPen bold = pen_;
  bold.setWidthF(2.5);
  item->setPen(bold);
  const QCPRange range = line.lane->rect()->axis(QCPAxis::atLeft)->range();
  range_lower_ = range.lower;
  range_upper_ = range.upper;
  return true;
}

void ThresholdDrag::dragTo(const QPoint& pos) {
  if (!line_) return;
  QCPAxis* axis = line_.lane->rect()->axis(QCPAxis::atLeft);
  const double speed = std::max(0.0, axis->pixelToCoord(pos.y()));
  const double reference = scale_.reference[int(line_.lane->part())];
  const ParameterSpec* spec = find_parameter_spec(key_);
  double ratio = speed / reference;
  // On the parameter's own steps, as the panel's slider and spin box show it.
  if (spec->step > 0) ratio = spec->min + std::round((ratio - spec->min) / spec->step) * spec->step;
  const double was = parameters_.get(key_);
  parameters_.set(key_, ratio);  // clamps to the parameter's range
  placeLines();
  updateLabel(pos);
  if (parameters_.get(key_) != was) emit valueDragged(QString::fromStdString(key_), value());
}

void ThresholdDrag::end() {
  if (line_) itemOf(line_)->setPen(pen_);
  line_ = {};
  label_->setVisible(false);
}

void ThresholdDrag::cancel() {
  if (!line_) return;
  const bool changed = parameters_.get(key_) != before_;
  parameters_.set(key_, before_);
  placeLines();
  end();
  if (changed) emit valueDragged(QString::fromStdString(key_), before_);
}

void ThresholdDrag::reapply() {
  if (!line_) return;
  line_.lane->rect()->axis(QCPAxis::atLeft)->setRange(range_lower_, range_upper_);
  placeLines();
}

void ThresholdDrag::placeLines() {
  const auto thresholds = part_thresholds(scale_, parameters_);
  for (SpeedLane* lane : lanes_) {
    const PartThresholds& t = thresholds[int(lane->part())];
    set_height(lane->stopLine(), t.stop_speed);
    set_height(lane->peakLine(), t.peak_speed);
  }
}

double ThresholdDrag::value() const {
  return line_ ? parameters_.get(key_) : 0.0;
}

double ThresholdDrag::lineSpeed() const {
  return line_ ? itemOf(line_)->point1->coords().y() : 0.0;
}

QString ThresholdDrag::labelText() const {
  if (!line_) return {};
  const ParameterSpec* spec = find_parameter_spec(key_);
  const QString name = QCoreApplication::translate("kp::ParameterSpec", spec->label.c_str());
  const QString unit = ParameterPanel::unitText(spec->unit);  // as the panel's spin box shows it
  const QLocale locale;
  const double ratio = parameters_.get(key_);
  const double speed = lineSpeed();
  const QString speed_text = locale.toString(speed, 'f', 3);
  const QString ratio_text = locale.toString(ratio, 'g', 3);
  // The rule never goes below the noise floor (or a peak below its stop): then the line stays.
  const double reference = scale_.reference[int(line_.lane->part())];
  if (speed > ratio * reference * (1 + 1e-9) + 1e-12)
    return tr("%1: %2 m/s (%3 %4, held at its lower limit)")
        .arg(name, speed_text, ratio_text, unit);
  return tr("%1: %2 m/s (%3 %4)").arg(name, speed_text, ratio_text, unit);
}

void ThresholdDrag::updateLabel(const QPoint& pos) {
  QCPAxis* axis = line_.lane->rect()->axis(QCPAxis::atLeft);
  const double y = axis->coordToPixel(lineSpeed());
  label_->setText(labelText());
  // Beside the pointer, on the side with room for the text.
  const bool left = pos.x() > plot_->width() * 0.6;
  label_->setPositionAlignment((left ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignBottom);
  label_->position->setCoords(left ? pos.x() - 14 : pos.x() + 14, y - 3);
  label_->setVisible(true);
}

}  // namespace kp::ui
