#include "timeline/lane_text_fit.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>
#include <QFontMetrics>

namespace kp::ui {

namespace {
// The label the lane set, and the shortened one this class put in its place.
constexpr char kFullLabel[] = "kp_full_label";
constexpr char kShownLabel[] = "kp_shown_label";
// Ticks at least this many lines of text apart, so that their labels never touch.
constexpr double kLinesPerTick = 1.8;

// Numeric ticks without the ones within half a line of the lane's top: their labels would stick
// out into the lane above and touch its lowest label.
class LaneTicker : public QCPAxisTicker {
public:
  // A fraction of the visible range, not value units: a new range (each re-run rescales the
  // speed lanes) then needs no second layout pass and replot.
  double top_clearance = 0.0;

protected:
  QVector<double> createTickVector(double step, const QCPRange& range) override {
    QVector<double> ticks = QCPAxisTicker::createTickVector(step, range);
    const double clearance = top_clearance * range.size();
    ticks.removeIf([&](double t) { return t > range.upper - clearance; });
    return ticks;
  }
};
}  // namespace

void LaneTextFit::addLane(QCPAxisRect* rect, double min_lines) {
  rect->setSizeConstraintRect(QCPLayoutElement::scrInnerRect);
  lanes_.push_back({rect, min_lines});
}

void LaneTextFit::setFont(const QFont& font) {
  font_ = font;
  const int line = QFontMetrics(font).height();
  for (const Lane& lane : lanes_) {
    for (QCPAxis* axis : {lane.rect->axis(QCPAxis::atBottom), lane.rect->axis(QCPAxis::atLeft)}) {
      axis->setLabelFont(font);
      axis->setTickLabelFont(font);
    }
    lane.rect->setMinimumSize(0, int(std::ceil(lane.min_lines * line)));
  }
}

int LaneTextFit::minimumHeight() const {
  const int line = QFontMetrics(font_).height();
  double lines = 0;
  for (const Lane& lane : lanes_) lines += lane.min_lines;
  // The lanes, their margins (a few pixels each), and the time axis below: ticks and a label.
  return int(std::ceil(lines * line)) + 6 * int(lanes_.size()) + int(2.5 * line) + 12;
}

QString LaneTextFit::fullLabel(const QCPAxis* axis) {
  const QString full = axis->property(kFullLabel).toString();
  return axis->label() == axis->property(kShownLabel).toString() && !full.isEmpty() ? full
                                                                                    : axis->label();
}

bool LaneTextFit::fit() {
  bool changed = false;
  for (const Lane& lane : lanes_) {
    QCPAxis* axis = lane.rect->axis(QCPAxis::atLeft);
    const int height = lane.rect->height();
    if (height <= 0) continue;
    // The label: the lane's own text, shortened when it is longer than the lane with its margins
    // (centred, it then stays clear of the labels of the lanes around it).
    QString full = axis->property(kFullLabel).toString();
    if (axis->label() != axis->property(kShownLabel).toString()) full = axis->label();  // new text
    const int room = lane.rect->outerRect().height() - 1;
    const QString shown =
        QFontMetrics(axis->labelFont()).elidedText(full, Qt::ElideRight, std::max(0, room));
    axis->setProperty(kFullLabel, full);
    axis->setProperty(kShownLabel, shown);
    if (axis->label() != shown) {
      axis->setLabel(shown);
      changed = true;
    }
    // Numeric ticks: as many as fit (a text ticker places its own).
    QSharedPointer<QCPAxisTicker> ticker = axis->ticker();
    if (!ticker || ticker.dynamicCast<QCPAxisTickerText>() || !axis->tickLabels()) continue;
    auto lane_ticker = ticker.dynamicCast<LaneTicker>();
    if (!lane_ticker) {
      lane_ticker = QSharedPointer<LaneTicker>::create();
      axis->setTicker(lane_ticker);
      changed = true;
    }
    const int line = QFontMetrics(axis->tickLabelFont()).height();
    const int count = std::max(2, int(height / (kLinesPerTick * line)));
    const double clearance = 0.5 * line / height;
    // A pixel more or less of lane height (the layout rounds differently from pass to pass) is no
    // reason for another replot.
    const bool clearance_moved = std::abs(lane_ticker->top_clearance - clearance) > 0.1 * clearance;
    if (lane_ticker->tickCount() != count || clearance_moved) {
      lane_ticker->setTickCount(count);
      lane_ticker->top_clearance = clearance;
      changed = true;
    }
  }
  return changed;
}

}  // namespace kp::ui
