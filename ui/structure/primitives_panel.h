#pragma once
// The Primitives dock: one row per movement class of the dance's structure (its label in the
// class's colour, a thumbnail of its occurrences' hand paths drawn over each other, how many
// times it is danced and how much the repetitions differ), and under it each occurrence (its
// time span, marked when mirrored). Clicking an occurrence moves the time cursor to its start;
// clicking a class moves it to the class's typical example. The classes are derived (computed
// with the analysis): this panel shows them and keeps no state of its own.
#include <memory>

#include <QPixmap>
#include <QWidget>

#include "analysis/analysis_result.h"

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace kp::ui {

class TimeCursor;

// Both hands' paths of every occurrence of a class, seen from the front (left hand red, right
// hand green; mirrored occurrences drawn as mirrored back, so that they overlay the class).
QPixmap primitive_class_thumbnail(const DanceStructure& structure, int class_index, QSize size);

class PrimitivesPanel : public QWidget {
  Q_OBJECT
public:
  PrimitivesPanel(TimeCursor* cursor, QWidget* parent = nullptr);

  void setResult(std::shared_ptr<const AnalysisResult> result);
  QTreeWidget* tree() const { return tree_; }

protected:
  void changeEvent(QEvent* event) override;

private:
  void rebuild();
  void retranslate();
  void activate(QTreeWidgetItem* item);

  TimeCursor* cursor_;
  std::shared_ptr<const AnalysisResult> result_;
  QLabel* summary_;
  QTreeWidget* tree_;
};

}  // namespace kp::ui
