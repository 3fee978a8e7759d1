#include "timeline/structure_lane.h"

#include <array>

#include <qcustomplot.h>

namespace kp::ui {

QColor structureClassColour(int class_index) {
  // Light, distinct hues without pure red or green (left and right); letters carry the class too.
  static constexpr std::array<QRgb, 10> kColours = {0xf6c85f, 0x6f9fd8, 0xc39bd3, 0x9fd8d6,
                                                    0xf4a582, 0xb8b8e0, 0xe6d690, 0x92c5de,
                                                    0xd7b5a6, 0xd9a0c8};
  if (class_index < 0) return QColor(220, 220, 220);
  return QColor::fromRgb(kColours[std::size_t(class_index) % kColours.size()]);
}

StructureLane::StructureLane(QCustomPlot* plot, QCPAxisRect* rect)
    : TimelineLane(rect), plot_(plot) {
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  y->setRange(0, 1);
  y->setTicks(false);
  y->setTickLabels(false);
  retranslate();
}

void StructureLane::retranslate() {
  // "Form" as in a song's form (A A B A): short enough for the lane's height at any text size.
  rect()->axis(QCPAxis::atLeft)->setLabel(tr("Form"));
}

void StructureLane::setStructure(const DanceStructure& s) {
  for (QCPItemRect* r : bars_) plot_->removeItem(r);
  for (QCPItemText* t : labels_) plot_->removeItem(t);
  bars_.clear();
  labels_.clear();
  spans_.clear();
  QCPAxis* x = rect()->axis(QCPAxis::atBottom);
  QCPAxis* y = rect()->axis(QCPAxis::atLeft);
  for (std::size_t i = 0; i < s.occurrences.size(); ++i) {
    const PrimitiveOccurrence& o = s.occurrences[i];
    auto* bar = new QCPItemRect(plot_);
    bar->setClipAxisRect(rect());
    for (QCPItemPosition* p : {bar->topLeft, bar->bottomRight}) p->setAxes(x, y);
    bar->topLeft->setCoords(o.start_s, 0.92);
    bar->bottomRight->setCoords(o.end_s, 0.08);
    const QColor colour = structureClassColour(o.class_index);
    bar->setBrush(colour);
    bar->setPen(QPen(colour.darker(160), 1));
    auto* label = new QCPItemText(plot_);
    label->setClipAxisRect(rect());
    label->position->setAxes(x, y);
    label->position->setCoords(0.5 * (o.start_s + o.end_s), 0.5);
    label->setText(QString::fromStdString(s.classes[std::size_t(o.class_index)].label) +
                   (o.mirrored ? QStringLiteral("'") : QString()));
    label->setColor(Qt::black);
    bars_.push_back(bar);
    labels_.push_back(label);
    spans_.push_back({o.start_s, o.end_s});
  }
  if (shown_end_ > shown_start_) visibleRangeChanged(shown_start_, shown_end_);
}

void StructureLane::visibleRangeChanged(double start, double end) {
  shown_start_ = start, shown_end_ = end;
  const double pixels_per_s = end > start ? rect()->width() / (end - start) : 0.0;
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const QFontMetrics metrics(labels_[i]->font());
    const double width = (spans_[i].second - spans_[i].first) * pixels_per_s;
    labels_[i]->setVisible(width >= metrics.horizontalAdvance(labels_[i]->text()) + 4);
  }
}

QString StructureLane::labelAt(int occurrence) const {
  if (occurrence < 0 || std::size_t(occurrence) >= labels_.size()) return {};
  return labels_[std::size_t(occurrence)]->text();
}

int StructureLane::occurrenceAt(double time_s) const {
  for (std::size_t i = 0; i < spans_.size(); ++i)
    if (time_s >= spans_[i].first && time_s < spans_[i].second) return int(i);
  return -1;
}

}  // namespace kp::ui
