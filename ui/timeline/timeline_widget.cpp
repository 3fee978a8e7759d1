#include "timeline/timeline_widget.h"

#include <qcustomplot.h>
#include <QEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QTimer>
#include <QVBoxLayout>

#include "time_cursor.h"
#include "timeline/key_pose_lane.h"
#include "timeline/onset_lane.h"
#include "timeline/spectrogram_lane.h"
#include "timeline/speed_lane.h"
#include "timeline/structure_lane.h"
#include "timeline/threshold_drag.h"
#include "timeline/timeline_mouse.h"
#include "timeline/timeline_viewport.h"

namespace kp::ui {

namespace {
const QString kCursorLayer = QStringLiteral("cursor");
}

TimelineWidget::TimelineWidget(TimeCursor* cursor, TimelineViewport* viewport, QWidget* parent)
    : QWidget(parent),
      cursor_(cursor),
      viewport_(viewport),
      plot_(new QCustomPlot(this)),
      text_fit_(plot_) {
  setAccessibleName(tr("Timeline"));
  plot_->setAccessibleName(tr("Timeline lanes"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  // The lanes scroll when the window is too low for all of them at a readable size (a large
  // text size): they are never squeezed until their text overlaps.
  scroll_ = new QScrollArea(this);
  scroll_->setFrameShape(QFrame::NoFrame);
  scroll_->setWidgetResizable(true);
  scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll_->setWidget(plot_);
  layout->addWidget(scroll_);
  setMinimumHeight(kMinimumHeight);

  plot_->setNoAntialiasingOnDrag(true);
  // Antialiased curves of 70,000 points cost the raster engine most of a frame; the lanes are
  // read for timing, not beauty. Scatter shapes (key poses, candidates) stay smooth.
  plot_->setNotAntialiasedElements(QCP::aePlottables | QCP::aeItems | QCP::aeGrid | QCP::aeSubGrid |
                                   QCP::aeFills | QCP::aeZeroLine);
  plot_->setAntialiasedElements(QCP::aeScatters);
  plot_->setPlottingHint(QCP::phCacheLabels, true);
  plot_->plotLayout()->clear();
  plot_->plotLayout()->setRowSpacing(0);
  plot_->addLayer(kCursorLayer, plot_->layer(QStringLiteral("overlay")), QCustomPlot::limAbove);
  plot_->layer(kCursorLayer)->setMode(QCPLayer::lmBuffered);

  auto* margins = new QCPMarginGroup(plot_);
  auto new_rect = [&] {
    auto* rect = new QCPAxisRect(plot_);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    rect->setAutoMargins(QCP::msLeft | QCP::msRight);
    rect->setMargins(QMargins(0, 3, 0, 3));
    rect->axis(QCPAxis::atBottom)->setTickLabels(false);
    rect->axis(QCPAxis::atLeft)->setLabelPadding(4);
    plot_->plotLayout()->addElement(plot_->plotLayout()->rowCount(), 0, rect);
    return rect;
  };
  auto* spectrogram = new SpectrogramLane(plot_, new_rect());
  spectrogram_lane_ = spectrogram;
  addLane(spectrogram);
  onset_lane_ = new OnsetLane(plot_, new_rect());
  addLane(onset_lane_);
  for (Part part : kAllParts) {
    speed_lanes_.push_back(new SpeedLane(plot_, new_rect(), part));
    addLane(speed_lanes_.back());
  }
  threshold_drag_ = new ThresholdDrag(plot_, speed_lanes_, this);
  connect(threshold_drag_, &ThresholdDrag::valueDragged, this, &TimelineWidget::thresholdDragged);
  structure_lane_ = new StructureLane(plot_, new_rect());
  addLane(structure_lane_);
  key_pose_lane_ = new KeyPoseLane(plot_, new_rect());
  addLane(key_pose_lane_);
  // Only the bottom lane labels the time axis.
  QCPAxisRect* bottom = key_pose_lane_->rect();
  bottom->setAutoMargins(QCP::msLeft | QCP::msRight | QCP::msBottom);
  bottom->axis(QCPAxis::atBottom)->setTickLabels(true);
  bottom->axis(QCPAxis::atBottom)->setLabel(tr("Time (s)"));
  auto ticker = QSharedPointer<QCPAxisTickerTime>::create();
  ticker->setTimeFormat(QStringLiteral("%m:%s.%z"));
  for (const auto& lane : lanes_) lane->rect()->axis(QCPAxis::atBottom)->setTicker(ticker);

  for (const auto& lane : lanes_) text_fit_.addLane(lane->rect(), lane->minimumTextLines());
  applyFont();
  connect(plot_, &QCustomPlot::afterLayout, this, [this] {
    spectrogram_lane_->refreshIfResized();
    // Labels shortened or ticks thinned for the new sizes: one more replot shows the ticks.
    if (text_fit_.fit()) plot_->replot(QCustomPlot::rpQueuedReplot);
  });
  connect(plot_, &QCustomPlot::afterReplot, this, [this] { ++replots_; });
  connect(viewport_, &TimelineViewport::rangeChanged, this, &TimelineWidget::applyRange);
  connect(cursor_, &TimeCursor::timeChanged, this, [this](double t) {
    moveCursorLines(t);
    plot_->layer(kCursorLayer)->replot();
  });
  connect(cursor_, &TimeCursor::durationChanged, viewport_, &TimelineViewport::setDuration);
  mouse_ = new TimelineMouse(this);
  applyRange(viewport_->start(), viewport_->end());
  moveCursorLines(cursor_->time());
}

TimelineWidget::~TimelineWidget() = default;

void TimelineWidget::paintPicture(QCPPainter& painter, const QSize& size) {
  QCPLayer* cursor = plot_->layer(kCursorLayer);
  cursor->setVisible(false);
  plot_->toPainter(&painter, size.width(), size.height());
  cursor->setVisible(true);
  plot_->replot(QCustomPlot::rpQueuedReplot);  // the layout of the widget's own size again
}

void TimelineWidget::addLane(TimelineLane* lane) {
  QCPAxisRect* rect = lane->rect();
  plot_->plotLayout()->setRowStretchFactor(plot_->plotLayout()->rowCount() - 1,
                                           lane->stretch() / 10.0);
  lanes_.emplace_back(lane);

  auto* line = new QCPItemStraightLine(plot_);
  line->setLayer(kCursorLayer);
  line->setClipAxisRect(rect);
  for (QCPItemPosition* p : {line->point1, line->point2})
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  line->setPen(QPen(QColor(230, 0, 120), 2));
  cursor_lines_.push_back(line);

  auto* sel = new QCPItemRect(plot_);
  sel->setLayer(QStringLiteral("overlay"));
  sel->setClipAxisRect(rect);
  for (QCPItemPosition* p : {sel->topLeft, sel->bottomRight}) {
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    p->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  sel->setPen(QPen(QColor(60, 120, 220, 160)));
  sel->setBrush(QColor(60, 120, 220, 50));
  sel->setVisible(false);
  selection_rects_.push_back(sel);
}

void TimelineWidget::setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot) {
  snapshot_ = std::move(snapshot);
  if (!snapshot_) return;
  const bool first = viewport_->duration() <= 0;
  for (const auto& lane : lanes_) lane->setSnapshot(*snapshot_);
  threshold_drag_->setSnapshot(snapshot_);
  threshold_drag_->reapply();  // a re-run during a threshold drag: the line stays under the pointer
  if (snapshot_->duration_s > 0) {
    cursor_->setDuration(snapshot_->duration_s);
    if (first) viewport_->zoomToFit();
  }
  applyRange(viewport_->start(), viewport_->end());
}

void TimelineWidget::setStructure(const DanceStructure& structure) {
  structure_lane_->setStructure(structure);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TimelineWidget::setClockPreview(const std::vector<double>& best,
                                     const std::vector<double>& second) {
  onset_lane_->setClockPreview(best, second);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TimelineWidget::setLogFrequency(bool log) {
  spectrogram_lane_->setLogFrequency(log);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

std::vector<BeatLines*> TimelineWidget::beatLines() const {
  return {&spectrogram_lane_->beatLines(), &onset_lane_->beatLines()};
}

std::vector<QCPAxisRect*> TimelineWidget::beatLaneRects() const {
  return {spectrogram_lane_->rect(), onset_lane_->rect()};
}

bool TimelineWidget::logFrequency() const {
  return spectrogram_lane_->logFrequency();
}

void TimelineWidget::applyRange(double start, double end) {
  for (const auto& lane : lanes_) {
    lane->rect()->axis(QCPAxis::atBottom)->setRange(start, end);
    lane->visibleRangeChanged(start, end);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TimelineWidget::moveCursorLines(double t) {
  for (QCPItemStraightLine* line : cursor_lines_) {
    line->point1->setCoords(t, 0);
    line->point2->setCoords(t, 1);
  }
}

double TimelineWidget::timeAt(int x) const {
  return lanes_.front()->rect()->axis(QCPAxis::atBottom)->pixelToCoord(x);
}

int TimelineWidget::xAt(double time_s) const {
  return int(std::lround(lanes_.front()->rect()->axis(QCPAxis::atBottom)->coordToPixel(time_s)));
}

QCPAxisRect* TimelineWidget::laneRectAt(const QPoint& pos) const {
  for (const auto& lane : lanes_)
    if (lane->rect()->rect().contains(pos)) return lane->rect();
  return nullptr;
}

void TimelineWidget::setSelection(std::optional<std::pair<double, double>> range) {
  selection_ = range;
  for (QCPItemRect* r : selection_rects_) {
    r->setVisible(range.has_value());
    if (range) {
      r->topLeft->setCoords(std::min(range->first, range->second), 0);
      r->bottomRight->setCoords(std::max(range->first, range->second), 1);
    }
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TimelineWidget::zoomToSelection() {
  if (!selection_) return;
  viewport_->setRange(std::min(selection_->first, selection_->second),
                      std::max(selection_->first, selection_->second));
}

void TimelineWidget::replotNow() {
  plot_->replot(QCustomPlot::rpImmediateRefresh);
}

void TimelineWidget::applyFont() {
  text_fit_.setFont(font());
  plot_->setMinimumHeight(text_fit_.minimumHeight());
}

void TimelineWidget::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange || event->type() == QEvent::ApplicationFontChange) {
    applyFont();
    plot_->replot(QCustomPlot::rpQueuedReplot);
  }
  if (event->type() == QEvent::LanguageChange) {
    for (const auto& lane : lanes_) lane->retranslate();
    key_pose_lane_->rect()->axis(QCPAxis::atBottom)->setLabel(tr("Time (s)"));
    plot_->replot(QCustomPlot::rpQueuedReplot);
  }
  QWidget::changeEvent(event);
}

void TimelineWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // When the lanes scroll (a large text size in a low window), the review lanes at the bottom
  // stay in view: the key poses, the reference and the time axis are what the master works on.
  QScrollBar* bar = scroll_->verticalScrollBar();
  const bool at_bottom = bar->value() >= bar->maximum();
  const int old_maximum = bar->maximum();
  QTimer::singleShot(0, this, [bar, at_bottom, old_maximum] {
    // Kept where the user scrolled to, unless the view was at its bottom or the room changed.
    if (at_bottom || bar->maximum() != old_maximum) bar->setValue(bar->maximum());
  });
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace kp::ui
