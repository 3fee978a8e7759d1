#include "timeline/speed_lane.h"

#include <algorithm>
#include <cmath>

#include <qcustomplot.h>

namespace kp::ui {

namespace {
// Which candidate group of the rule a speed curve feeds (both feet share one group).
CandidateGroup group_of(Part part) {
  switch (part) {
    case Part::LeftHand:
      return CandidateGroup::LeftHand;
    case Part::RightHand:
      return CandidateGroup::RightHand;
    case Part::LeftFoot:
    case Part::RightFoot:
      return CandidateGroup::Feet;
    case Part::Com:
      break;
  }
  return CandidateGroup::Com;
}

QCPItemStraightLine* horizontal_line(QCustomPlot* plot, QCPAxisRect* rect, const QPen& pen) {
  auto* line = new QCPItemStraightLine(plot);
  line->setClipAxisRect(rect);
  line->setClipToAxisRect(true);
  for (QCPItemPosition* p : {line->point1, line->point2})
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  line->point1->setCoords(0, 0);
  line->point2->setCoords(1, 0);
  line->setPen(pen);
  return line;
}
}  // namespace

QColor SpeedLane::colour(Part part) {
  switch (part) {
    case Part::LeftHand:
      return QColor(210, 30, 30);
    case Part::RightHand:
      return QColor(20, 150, 40);
    case Part::LeftFoot:
      return QColor(150, 20, 20);
    case Part::RightFoot:
      return QColor(10, 100, 30);
    case Part::Com:
      break;
  }
  return QColor(30, 60, 170);
}

QString SpeedLane::label(Part part) {
  switch (part) {
    case Part::LeftHand:
      return tr("L hand");
    case Part::RightHand:
      return tr("R hand");
    case Part::LeftFoot:
      return tr("L foot");
    case Part::RightFoot:
      return tr("R foot");
    case Part::Com:
      break;
  }
  return tr("CoM");
}

SpeedLane::SpeedLane(QCustomPlot* plot, QCPAxisRect* rect, Part part)
    : TimelineLane(rect), part_(part) {
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  const QColor c = colour(part);
  speed_ = plot->addGraph(x, y);
  speed_->setPen(QPen(c, 1));
  speed_->setAdaptiveSampling(true);
  candidates_ = plot->addGraph(x, y);
  candidates_->setLineStyle(QCPGraph::lsNone);
  // Candidates are triangles pointing down at the curve: a shape, not only a colour.
  candidates_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, QPen(Qt::black, 1), QBrush(c), 8));
  stop_line_ = horizontal_line(plot, rect, QPen(c.darker(130), 1, Qt::DashLine));
  peak_line_ = horizontal_line(plot, rect, QPen(c.lighter(130), 1, Qt::DotLine));
  y->setRange(0, 1);
  y->setLabelColor(c);
  retranslate();
}

void SpeedLane::retranslate() {
  // Short: the lanes are low. The unit (m/s) is in the tooltips and the threshold drag's label.
  rect()->axis(QCPAxis::atLeft)->setLabel(label(part_));
  speed_->setName(label(part_));
  candidates_->setName(tr("Candidates"));
}

void SpeedLane::setSnapshot(const AnalysisSnapshot& snapshot) {
  // The curve and its axis top were prepared in the analysis worker: swapping the container in
  // copies nothing on the UI thread.
  double top = 0.0;
  if (snapshot.speed_plot && snapshot.speed_plot->curves[int(part_)]) {
    speed_->setData(snapshot.speed_plot->curves[int(part_)]);
    top = snapshot.speed_plot->tops[int(part_)];
  } else {
    speed_->setData(QSharedPointer<QCPGraphDataContainer>::create());  // never clear a shared one
  }

  QVector<double> ck, cv;
  if (snapshot.result) {
    const auto& list = snapshot.result->candidates[int(group_of(part_))];
    for (const Candidate& c : list) {
      ck.push_back(c.time_s);
      double v = c.speed;
      // Mark the candidate on this part's own curve (the feet share their candidates).
      if (snapshot.speeds && snapshot.speeds->frame_rate > 0) {
        const SpeedCurve& curve = (*snapshot.speeds)[part_];
        const int f = int(
            std::lround((c.time_s - snapshot.speeds->start_time_s) * snapshot.speeds->frame_rate));
        if (f >= 0 && f < int(curve.speed.size()) && std::isfinite(curve.speed[std::size_t(f)]))
          v = curve.speed[std::size_t(f)];
      }
      cv.push_back(v);
    }
    const PartThresholds& t = snapshot.result->thresholds[int(part_)];
    stop_line_->point1->setCoords(0, t.stop_speed);
    stop_line_->point2->setCoords(1, t.stop_speed);
    peak_line_->point1->setCoords(0, t.peak_speed);
    peak_line_->point2->setCoords(1, t.peak_speed);
    stop_line_->setVisible(t.stop_speed > 0);
    peak_line_->setVisible(t.peak_speed > 0);
    top = std::max(top, t.peak_speed * 1.15);
  }
  candidates_->setData(ck, cv);
  rect()->axis(QCPAxis::atLeft)->setRange(0, top > 0 ? top : 1.0);
}

}  // namespace kp::ui
