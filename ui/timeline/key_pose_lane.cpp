#include "timeline/key_pose_lane.h"

#include <cmath>

#include <qcustomplot.h>

#include "annotation/key_pose_status_style.h"

namespace kp::ui {

namespace {
constexpr double kMarksRow = 1.0;
constexpr double kReferenceRow = 0.0;

QColor qt_colour(StatusRgb c) {
  return QColor(c.r, c.g, c.b);
}

// The mark of core/annotation/key_pose_status_style.h, the same as on the PDF sheet.
QCPScatterStyle style_of(KeyPoseStatus s) {
  const KeyPoseStatusStyle& style = key_pose_status_style(s);
  const QPen pen(qt_colour(style.colour), 2);
  const QBrush fill(qt_colour(style.fill));
  switch (style.shape) {
    case StatusMarkShape::Ring:
      return {QCPScatterStyle::ssCircle, pen, fill, 11};
    case StatusMarkShape::Disc:
      return {QCPScatterStyle::ssDisc, QPen(qt_colour(style.colour), 1), fill, 11};
    case StatusMarkShape::Cross:
      return {QCPScatterStyle::ssCross, pen, QBrush(Qt::NoBrush), 10};
    case StatusMarkShape::Diamond:
      return {QCPScatterStyle::ssDiamond, pen, fill, 12};
    case StatusMarkShape::Square:
      return {QCPScatterStyle::ssSquare, pen, fill, 10};
  }
  return {};
}
}  // namespace

QString KeyPoseLane::statusName(KeyPoseStatus s) {
  switch (s) {
    case KeyPoseStatus::Detected:
      return tr("Detected");
    case KeyPoseStatus::Accepted:
      return tr("Accepted");
    case KeyPoseStatus::Rejected:
      return tr("Rejected");
    case KeyPoseStatus::Moved:
      return tr("Moved");
    case KeyPoseStatus::Added:
      return tr("Added");
  }
  return {};
}

KeyPoseLane::KeyPoseLane(QCustomPlot* plot, QCPAxisRect* rect) : TimelineLane(rect) {
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  for (int i = 0; i < kStatusCount; ++i) {
    status_graphs_[i] = plot->addGraph(x, y);
    status_graphs_[i]->setLineStyle(QCPGraph::lsNone);
    status_graphs_[i]->setScatterStyle(style_of(KeyPoseStatus(i)));
  }
  reference_ = plot->addGraph(x, y);
  reference_->setLineStyle(QCPGraph::lsNone);
  reference_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(Qt::black, 1.5), QBrush(Qt::black), 10));
  // A key pose being dragged previews its new place in the colour of a moved one.
  const QColor moved = qt_colour(key_pose_status_style(KeyPoseStatus::Moved).colour);
  preview_ = plot->addGraph(x, y);
  preview_->setLineStyle(QCPGraph::lsNone);
  preview_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond,
                                            QPen(moved, 2, Qt::DashLine), QBrush(Qt::NoBrush), 14));
  guide_ = new QCPItemStraightLine(plot);
  guide_->setClipAxisRect(rect);
  for (QCPItemPosition* p : {guide_->point1, guide_->point2}) p->setAxes(x, y);
  guide_->setPen(QPen(moved, 1, Qt::DashLine));
  guide_->setVisible(false);
  y->setRange(-0.6, 1.6);
  y->setSubTicks(false);
  retranslate();
}

void KeyPoseLane::retranslate() {
  QCPAxis* y = rect()->axis(QCPAxis::atLeft);
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  ticker->addTick(kMarksRow, tr("Key poses"));
  ticker->addTick(kReferenceRow, tr("Reference"));
  y->setTicker(ticker);
  for (int i = 0; i < kStatusCount; ++i) status_graphs_[i]->setName(statusName(KeyPoseStatus(i)));
  reference_->setName(tr("Reference"));
}

void KeyPoseLane::setSnapshot(const AnalysisSnapshot& snapshot) {
  if (marks_from_review_) return;
  std::vector<KeyPoseMark> marks;
  if (snapshot.result)
    for (const KeyPoseDetection& k : snapshot.result->keyposes)
      marks.push_back({0, k.time_s, KeyPoseStatus::Detected});
  setMarks(marks);
}

void KeyPoseLane::setMarks(const std::vector<KeyPoseMark>& marks) {
  marks_ = marks;
  redrawMarks();
}

void KeyPoseLane::redrawMarks() {
  QVector<double> keys[kStatusCount];
  for (const KeyPoseMark& m : marks_) keys[int(m.status)].push_back(m.time_s);
  for (int i = 0; i < kStatusCount; ++i) {
    std::sort(keys[i].begin(), keys[i].end());
    status_graphs_[i]->setData(keys[i], QVector<double>(keys[i].size(), kMarksRow), true);
  }
}

void KeyPoseLane::setReference(const std::vector<double>& times_s) {
  QVector<double> keys(times_s.begin(), times_s.end());
  std::sort(keys.begin(), keys.end());
  reference_->setData(keys, QVector<double>(keys.size(), kReferenceRow), true);
}

int KeyPoseLane::markNear(double time_s, double tolerance_s) const {
  int best = -1;
  double best_distance = tolerance_s;
  for (std::size_t i = 0; i < marks_.size(); ++i) {
    const double d = std::abs(marks_[i].time_s - time_s);
    if (d <= best_distance) {
      best_distance = d;
      best = int(i);
    }
  }
  return best;
}

void KeyPoseLane::showDragPreview(double time_s, double guide_s) {
  preview_->setData(QVector<double>{time_s}, QVector<double>{kMarksRow}, true);
  guide_->setVisible(std::isfinite(guide_s));
  if (std::isfinite(guide_s)) {
    guide_->point1->setCoords(guide_s, 0);
    guide_->point2->setCoords(guide_s, 1);
  }
}

void KeyPoseLane::hideDragPreview() {
  preview_->data()->clear();
  guide_->setVisible(false);
}

}  // namespace kp::ui
