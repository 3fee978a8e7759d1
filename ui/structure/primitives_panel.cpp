#include "structure/primitives_panel.h"

#include <cmath>
#include <limits>

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "annotation/structure_decisions.h"
#include "structure/structure_resolver.h"
#include "time_cursor.h"
#include "timeline/structure_lane.h"

namespace kp::ui {
namespace {

constexpr int kOccurrenceRole = Qt::UserRole + 1;  // index into the structure's occurrences
constexpr int kClassRole = Qt::UserRole + 2;       // index into the structure's classes
constexpr QSize kThumbnail(64, 44);                // small enough to leave the class its name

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

PrimitivesPanel::PrimitivesPanel(TimeCursor* cursor, StructureResolver* resolver, QWidget* parent)
    : QWidget(parent), cursor_(cursor), resolver_(resolver), structure_(resolver->structure()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // The edits: name, merge into, move to, split off (menus list the other classes).
  auto* tools = new QHBoxLayout;
  tools->setSpacing(2);
  name_ = new QAction(this);
  name_->setObjectName(QStringLiteral("nameClass"));
  connect(name_, &QAction::triggered, this, &PrimitivesPanel::askName);
  split_ = new QAction(this);
  split_->setObjectName(QStringLiteral("splitClass"));
  connect(split_, &QAction::triggered, this,
          [this] { resolver_->splitClass(selectedOccurrences()); });
  merge_menu_ = new QMenu(this);
  merge_menu_->setObjectName(QStringLiteral("mergeClassMenu"));
  move_menu_ = new QMenu(this);
  move_menu_->setObjectName(QStringLiteral("moveOccurrenceMenu"));
  connect(merge_menu_, &QMenu::aboutToShow, this, &PrimitivesPanel::fillMenus);
  connect(move_menu_, &QMenu::aboutToShow, this, &PrimitivesPanel::fillMenus);
  // Push buttons that follow their action (text, tip, enabled); the two with menus draw the
  // menu's arrow beside their text. No style sheet: it would fix their font size.
  const auto button = [&](QAction* action, QMenu* menu) {
    auto* b = new QPushButton(this);
    if (menu)
      b->setMenu(menu);
    else
      connect(b, &QPushButton::clicked, action, &QAction::trigger);
    const auto follow = [b, action] {
      b->setText(action->text());
      b->setToolTip(action->toolTip());
      b->setEnabled(action->isEnabled());
    };
    connect(action, &QAction::changed, b, follow);
    follow();
    tools->addWidget(b);
  };
  button(name_, nullptr);
  button(merge_menu_->menuAction(), merge_menu_);
  button(move_menu_->menuAction(), move_menu_);
  button(split_, nullptr);
  tools->addStretch(1);
  tree_ = new QTreeWidget(this);
  tree_->setColumnCount(3);
  tree_->setIconSize(kThumbnail);
  tree_->setRootIsDecorated(true);
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  // The count and the spread always in view; the class and its occurrences take the rest.
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  layout->addWidget(summary_);
  layout->addLayout(tools);
  layout->addWidget(tree_, 1);
  connect(tree_, &QTreeWidget::itemClicked, this,
          [this](QTreeWidgetItem* item) { activate(item); });
  connect(tree_, &QTreeWidget::itemActivated, this,
          [this](QTreeWidgetItem* item) { activate(item); });
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, &PrimitivesPanel::updateActions);
  connect(tree_, &QTreeWidget::currentItemChanged, this, &PrimitivesPanel::updateActions);
  connect(tree_, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
    fillMenus();
    QMenu menu;
    menu.addAction(name_);
    menu.addMenu(merge_menu_);
    menu.addMenu(move_menu_);
    menu.addAction(split_);
    menu.exec(tree_->viewport()->mapToGlobal(at));
  });
  connect(resolver_, &StructureResolver::structureChanged, this,
          [this](std::shared_ptr<const DanceStructure> s) { setStructure(std::move(s)); });
  retranslate();
}

QSize PrimitivesPanel::sizeHint() const {
  const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
  return {kThumbnail.width() + 30 * em, 36 * fontMetrics().height()};
}

void PrimitivesPanel::setStructure(std::shared_ptr<const DanceStructure> structure) {
  structure_ = std::move(structure);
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
  name_->setText(tr("&Name…"));
  name_->setToolTip(
      tr("Give the class a name (e.g. 手拍子); it stays with the movement when "
         "the analysis runs again"));
  merge_menu_->setTitle(tr("&Merge into"));
  merge_menu_->menuAction()->setToolTip(tr("Make this class and another one the same movement"));
  move_menu_->setTitle(tr("M&ove to"));
  move_menu_->menuAction()->setToolTip(tr("Put this occurrence in another class"));
  split_->setText(tr("&Split off"));
  split_->setToolTip(tr("Make the selected occurrences a class of their own"));
  rebuild();
}

void PrimitivesPanel::rebuild() {
  // Keep the selection (by class and occurrence) across a rebuild after an edit.
  const int current_class = currentClass(), current_occurrence = currentOccurrence();
  tree_->clear();
  if (!structure_ || structure_->empty()) {
    summary_->setText(tr("No primitives yet: the structure appears once key poses are found."));
    updateActions();
    return;
  }
  const DanceStructure& s = *structure_;
  // The structure string, then each name the master gave ("A 手拍子").
  QString summary = tr("Structure: %1").arg(QString::fromStdString(s.text));
  for (const PrimitiveClass& k : s.classes)
    if (!k.name.empty())
      summary += QStringLiteral("   ") + QString::fromStdString(structure_class_title(k));
  summary_->setText(summary);
  summary_->setToolTip(summary_->text());
  QTreeWidgetItem* restore = nullptr;
  for (std::size_t c = 0; c < s.classes.size(); ++c) {
    const PrimitiveClass& k = s.classes[c];
    auto* row = new QTreeWidgetItem(tree_);
    row->setText(0, QString::fromStdString(structure_class_title(k)));
    row->setIcon(0, QIcon(primitive_class_thumbnail(s, int(c), kThumbnail)));
    row->setBackground(0, structureClassColour(int(c)));
    row->setText(1, QString::number(k.occurrences.size()));
    row->setText(2, k.occurrences.size() > 1 ? tr("%1 cm").arg(k.spread_m * 100.0, 0, 'f', 1)
                                             : QStringLiteral("–"));
    row->setData(0, kOccurrenceRole, k.typical);
    row->setData(0, kClassRole, int(c));
    row->setToolTip(0, tr("Class %1: click to go to its typical example")
                           .arg(QString::fromStdString(structure_class_title(k))));
    if (int(c) == current_class && current_occurrence < 0) restore = row;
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
      child->setData(0, kClassRole, int(c));
      if (i == current_occurrence) restore = child;
    }
  }
  if (restore) tree_->setCurrentItem(restore);
  updateActions();
}

int PrimitivesPanel::currentClass() const {
  const QTreeWidgetItem* item = tree_->currentItem();
  return item ? item->data(0, kClassRole).toInt() : -1;
}

int PrimitivesPanel::currentOccurrence() const {
  const QTreeWidgetItem* item = tree_->currentItem();
  return item && item->parent() ? item->data(0, kOccurrenceRole).toInt() : -1;
}

std::vector<int> PrimitivesPanel::selectedOccurrences() const {
  std::vector<int> out;
  for (const QTreeWidgetItem* item : tree_->selectedItems())
    if (item->parent()) out.push_back(item->data(0, kOccurrenceRole).toInt());
  return out;
}

void PrimitivesPanel::updateActions() {
  const bool has_class = currentClass() >= 0 && structure_ && !structure_->empty();
  const std::size_t classes = structure_ ? structure_->classes.size() : 0;
  name_->setEnabled(has_class);
  merge_menu_->menuAction()->setEnabled(has_class && classes > 1);
  move_menu_->menuAction()->setEnabled(currentOccurrence() >= 0);
  // Split off: occurrences of one class, not all of them.
  const std::vector<int> chosen = selectedOccurrences();
  bool can_split = !chosen.empty() && structure_;
  if (can_split) {
    const int k = structure_->occurrences[std::size_t(chosen.front())].class_index;
    for (int i : chosen) can_split &= structure_->occurrences[std::size_t(i)].class_index == k;
    can_split &= chosen.size() < structure_->classes[std::size_t(k)].occurrences.size();
  }
  split_->setEnabled(can_split);
}

void PrimitivesPanel::fillMenus() {
  merge_menu_->clear();
  move_menu_->clear();
  const int from = currentClass(), occurrence = currentOccurrence();
  if (!structure_ || from < 0) return;
  for (std::size_t c = 0; c < structure_->classes.size(); ++c) {
    if (int(c) == from) continue;
    const QString title = QString::fromStdString(structure_class_title(structure_->classes[c]));
    merge_menu_->addAction(title, this, [this, from, c] { resolver_->mergeClasses(from, int(c)); });
    if (occurrence >= 0)
      move_menu_->addAction(
          title, this, [this, occurrence, c] { resolver_->moveOccurrence(occurrence, int(c)); });
  }
  if (occurrence >= 0) {
    move_menu_->addSeparator();
    move_menu_->addAction(tr("A new class"), this,
                          [this, occurrence] { resolver_->moveOccurrence(occurrence, -1); });
  }
}

void PrimitivesPanel::askName() {
  const int k = currentClass();
  if (!structure_ || k < 0 || std::size_t(k) >= structure_->classes.size()) return;
  const PrimitiveClass& c = structure_->classes[std::size_t(k)];
  bool ok = false;
  const QString name = QInputDialog::getText(
      this, tr("Name class %1").arg(QString::fromStdString(c.label)),
      tr("Name of movement class %1 (empty: none):").arg(QString::fromStdString(c.label)),
      QLineEdit::Normal, QString::fromStdString(c.name), &ok);
  if (ok) resolver_->nameClass(k, name);
}

void PrimitivesPanel::activate(QTreeWidgetItem* item) {
  if (!item || !structure_) return;
  const QVariant v = item->data(0, kOccurrenceRole);
  const int i = v.isValid() ? v.toInt() : -1;
  if (i < 0 || std::size_t(i) >= structure_->occurrences.size()) return;
  cursor_->setTime(structure_->occurrences[std::size_t(i)].start_s);
}

}  // namespace kp::ui
