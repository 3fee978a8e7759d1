#include "structure/primitives_panel.h"

#include <cmath>
#include <limits>

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "time_cursor.h"
#include "timeline/structure_lane.h"

namespace kp::ui {
namespace {

constexpr int kOccurrenceRole = Qt::UserRole + 1;  // index into the structure's occurrences
constexpr QSize kThumbnail(96, 64);

QString clock_text(double s) {
  const int minutes = int(s / 60.0);
  return QStringLiteral("%1:%2").arg(minutes).arg(s - 60.0 * minutes, 5, 'f', 2, QLatin1Char('0'));
}

}  // namespace

QPixmap primitive_class_thumbnail(const DanceStructure& structure, int class_index, QSize size) {
  QPixmap pixmap(size);
  pixmap.fill(Qt::white);
  if (class_index < 0 || std::size_t(class_index) >= structure.classes.size()) return pixmap;
  const PrimitiveClass& c = structure.classes[std::size_t(class_index)];
  // Front view: the dancer's left (body x) to the right of the picture, up (body z) up.
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_z = lo_x, hi_z = -lo_x;
  const auto path_of = [&](int occurrence, int hand) {
    const PrimitiveOccurrence& o = structure.occurrences[std::size_t(occurrence)];
    const PrimitiveFeatures f = o.mirrored ? mirrored_features(o.features) : o.features;
    std::vector<QPointF> points;
    if (f.values.size() != std::size_t(kStructureSamples * kStructureChannels)) return points;
    for (int k = 0; k < kStructureSamples; ++k) {
      const float* v = &f.values[std::size_t(k * kStructureChannels + hand * 3)];
      if (std::isnan(v[0]) || std::isnan(v[2])) continue;
      points.emplace_back(v[0], v[2]);
    }
    return points;
  };
  for (int i : c.occurrences)
    for (int hand = 0; hand < 2; ++hand)
      for (const QPointF& p : path_of(i, hand)) {
        lo_x = std::min(lo_x, p.x()), hi_x = std::max(hi_x, p.x());
        lo_z = std::min(lo_z, p.y()), hi_z = std::max(hi_z, p.y());
      }
  if (!std::isfinite(lo_x)) return pixmap;
  const double span = std::max({hi_x - lo_x, hi_z - lo_z, 0.2});
  const double scale = (std::min(size.width(), size.height()) - 8) / span;
  const QPointF centre(0.5 * (lo_x + hi_x), 0.5 * (lo_z + hi_z));
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(structureClassColour(class_index).darker(140), 3));
  painter.drawRect(QRect(QPoint(0, 0), size).adjusted(1, 1, -2, -2));
  for (int i : c.occurrences)
    for (int hand = 0; hand < 2; ++hand) {
      const std::vector<QPointF> points = path_of(i, hand);
      if (points.size() < 2) continue;
      QPainterPath path;
      for (std::size_t k = 0; k < points.size(); ++k) {
        const QPointF q(size.width() / 2.0 + (points[k].x() - centre.x()) * scale,
                        size.height() / 2.0 - (points[k].y() - centre.y()) * scale);
        if (k == 0)
          path.moveTo(q);
        else
          path.lineTo(q);
      }
      const QColor colour = hand == 0 ? QColor(200, 30, 30, 150) : QColor(20, 150, 40, 150);
      painter.setPen(QPen(colour, 1.5));
      painter.drawPath(path);
    }
  return pixmap;
}

PrimitivesPanel::PrimitivesPanel(TimeCursor* cursor, QWidget* parent)
    : QWidget(parent), cursor_(cursor) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  tree_ = new QTreeWidget(this);
  tree_->setColumnCount(3);
  tree_->setIconSize(kThumbnail);
  tree_->setRootIsDecorated(true);
  // The count and the spread always in view; the class and its occurrences take the rest.
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  layout->addWidget(summary_);
  layout->addWidget(tree_, 1);
  connect(tree_, &QTreeWidget::itemClicked, this,
          [this](QTreeWidgetItem* item) { activate(item); });
  connect(tree_, &QTreeWidget::itemActivated, this,
          [this](QTreeWidgetItem* item) { activate(item); });
  retranslate();
}

void PrimitivesPanel::setResult(std::shared_ptr<const AnalysisResult> result) {
  result_ = std::move(result);
  rebuild();
}

void PrimitivesPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void PrimitivesPanel::retranslate() {
  setAccessibleName(tr("Primitives"));
  tree_->setAccessibleName(tr("Movement classes"));
  tree_->setHeaderLabels({tr("Class"), tr("Count"), tr("Spread")});
  rebuild();
}

void PrimitivesPanel::rebuild() {
  tree_->clear();
  if (!result_ || result_->structure.empty()) {
    summary_->setText(tr("No primitives yet: the structure appears once key poses are found."));
    return;
  }
  const DanceStructure& s = result_->structure;
  summary_->setText(tr("Structure: %1").arg(QString::fromStdString(s.text)));
  summary_->setToolTip(summary_->text());
  for (std::size_t c = 0; c < s.classes.size(); ++c) {
    const PrimitiveClass& k = s.classes[c];
    auto* row = new QTreeWidgetItem(tree_);
    row->setText(0, QString::fromStdString(k.label));
    row->setIcon(0, QIcon(primitive_class_thumbnail(s, int(c), kThumbnail)));
    row->setBackground(0, structureClassColour(int(c)));
    row->setText(1, QString::number(k.occurrences.size()));
    row->setText(2, k.occurrences.size() > 1 ? tr("%1 cm").arg(k.spread_m * 100.0, 0, 'f', 1)
                                             : QStringLiteral("–"));
    row->setData(0, kOccurrenceRole, k.typical);
    row->setToolTip(
        0, tr("Class %1: click to go to its typical example").arg(QString::fromStdString(k.label)));
    for (int i : k.occurrences) {
      const PrimitiveOccurrence& o = s.occurrences[std::size_t(i)];
      auto* child = new QTreeWidgetItem(row);
      QString text = tr("%1 – %2").arg(clock_text(o.start_s), clock_text(o.end_s));
      if (o.mirrored) text += QLatin1Char(' ') + tr("(mirrored)");
      if (i == k.typical) text += QLatin1Char(' ') + tr("(typical)");
      child->setText(0, text);
      child->setText(2,
                     i == k.typical ? QString() : tr("%1 cm").arg(o.distance_m * 100.0, 0, 'f', 1));
      child->setData(0, kOccurrenceRole, i);
    }
  }
}

void PrimitivesPanel::activate(QTreeWidgetItem* item) {
  if (!item || !result_) return;
  const QVariant v = item->data(0, kOccurrenceRole);
  const int i = v.isValid() ? v.toInt() : -1;
  if (i < 0 || std::size_t(i) >= result_->structure.occurrences.size()) return;
  cursor_->setTime(result_->structure.occurrences[std::size_t(i)].start_s);
}

}  // namespace kp::ui
