#include "timeline/beat_lines.h"

#include <algorithm>

#include <qcustomplot.h>

namespace kp::ui {

namespace {
constexpr int kPixelsPerLine = 4;

QCPGraph* impulse_graph(QCustomPlot* plot, QCPAxisRect* rect, const QPen& pen) {
  QCPGraph* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setLineStyle(QCPGraph::lsImpulse);
  g->setPen(pen);
  return g;
}

void set_impulses(QCPGraph* graph, const std::vector<double>& times, double top) {
  QVector<double> keys(times.begin(), times.end()), values(qsizetype(times.size()), top);
  graph->setData(keys, values, true);
}

std::ptrdiff_t count_in(const std::vector<double>& times, double start, double end) {
  return std::upper_bound(times.begin(), times.end(), end) -
         std::lower_bound(times.begin(), times.end(), start);
}
}  // namespace

BeatLines::BeatLines(QCustomPlot* plot, QCPAxisRect* rect, const QPen& detected, const QPen& edited,
                     double top)
    : rect_(rect),
      detected_graph_(impulse_graph(plot, rect, detected)),
      edited_graph_(impulse_graph(plot, rect, edited)),
      bars_graph_(plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft))),
      guide_(new QCPItemStraightLine(plot)),
      top_(top) {
  bars_graph_->setLineStyle(QCPGraph::lsNone);
  bars_graph_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, edited.color(), edited.color(), 8));
  guide_->setClipAxisRect(rect);
  for (QCPItemPosition* p : {guide_->point1, guide_->point2}) {
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    p->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  QPen guide_pen = edited;
  guide_pen.setStyle(Qt::DashLine);
  guide_->setPen(guide_pen);
  guide_->setVisible(false);
}

void BeatLines::setBeats(const std::vector<double>& detected, const std::vector<double>& edited) {
  detected_ = detected;
  edited_ = edited;
  redraw();
}

void BeatLines::setSnapshotBeats(const std::vector<double>& detected) {
  if (from_review_) return;
  setBeats(detected, {});
}

void BeatLines::setBars(const std::vector<double>& downbeats) {
  bars_ = downbeats;
  redraw();
}

void BeatLines::setTop(double top) {
  if (top == top_) return;
  top_ = top;
  redraw();
}

void BeatLines::setNames(const QString& detected, const QString& edited, const QString& bars) {
  detected_graph_->setName(detected);
  edited_graph_->setName(edited);
  bars_graph_->setName(bars);
}

void BeatLines::redraw() {
  set_impulses(detected_graph_, detected_, top_);
  set_impulses(edited_graph_, edited_, top_);
  set_impulses(bars_graph_, bars_, top_);
  visibleRangeChanged(start_, end_, pixels_);
}

void BeatLines::visibleRangeChanged(double start, double end, int pixels) {
  start_ = start;
  end_ = end;
  pixels_ = std::max(pixels, 1);
  const std::ptrdiff_t n = count_in(detected_, start, end) + count_in(edited_, start, end);
  const bool sparse = n * kPixelsPerLine <= pixels_;
  detected_graph_->setVisible(sparse);
  edited_graph_->setVisible(sparse);
  // A bar's triangle needs about three lines' room (it hides before the lines in bars of 2).
  bars_graph_->setVisible(count_in(bars_, start, end) * 3 * kPixelsPerLine <= pixels_);
}

bool BeatLines::barsShown() const {
  return bars_graph_->visible();
}

bool BeatLines::shown() const {
  return detected_graph_->visible();
}

void BeatLines::showGuide(double time_s) {
  guide_->point1->setCoords(time_s, 0);
  guide_->point2->setCoords(time_s, 1);
  guide_->setVisible(true);
}

void BeatLines::hideGuide() {
  guide_->setVisible(false);
}

bool BeatLines::guideShown() const {
  return guide_->visible();
}

double BeatLines::guideTime() const {
  return guide_->point1->coords().x();
}

}  // namespace kp::ui
