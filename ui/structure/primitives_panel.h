#pragma once
// The Primitives dock: one row per movement class of the dance's structure (its label in the
// class's colour and the master's name for it, a thumbnail of its occurrences' hand paths drawn
// over each other, how many times it is danced and how much the repetitions differ), and under
// it each occurrence (its time span, marked when mirrored). Clicking an occurrence moves the time
// cursor to its start; clicking a class moves it to the class's typical example.
//
// The master corrects the classes here (the toolbar, or the right mouse button): name a class,
// merge it into another, move an occurrence to another class, or split the selected occurrences
// off into a class of their own. Each is one undo step, done through StructureResolver, which
// owns nothing either: the panel shows what it resolved and keeps no state of its own.
#include <memory>

#include <QPixmap>
#include <QWidget>

#include "analysis/primitive_classes.h"

class QAction;
class QLabel;
class QMenu;
class QTreeWidget;
class QTreeWidgetItem;

namespace kp::ui {

class StructureResolver;
class TimeCursor;

// Both hands' paths of every occurrence of a class, seen from the front (left hand red, right
// hand green; mirrored occurrences drawn as mirrored back, so that they overlay the class).
QPixmap primitive_class_thumbnail(const DanceStructure& structure, int class_index, QSize size);

class PrimitivesPanel : public QWidget {
  Q_OBJECT
public:
  PrimitivesPanel(TimeCursor* cursor, StructureResolver* resolver, QWidget* parent = nullptr);

  QTreeWidget* tree() const { return tree_; }
  // The edits as the toolbar and the context menu offer them (tests drive them).
  QAction* nameAction() const { return name_; }
  QAction* splitAction() const { return split_; }
  QMenu* mergeMenu() const { return merge_menu_; }
  QMenu* moveMenu() const { return move_menu_; }

  // Wide enough for a class's name and an occurrence's time span beside the thumbnail.
  QSize sizeHint() const override;

protected:
  void changeEvent(QEvent* event) override;

private:
  void setStructure(std::shared_ptr<const DanceStructure> structure);
  void rebuild();
  void retranslate();
  void activate(QTreeWidgetItem* item);
  void updateActions();
  void fillMenus();
  void askName();
  // The class of the current item (a class row or an occurrence's), or -1.
  int currentClass() const;
  int currentOccurrence() const;  // -1 unless an occurrence row is current
  std::vector<int> selectedOccurrences() const;

  TimeCursor* cursor_;
  StructureResolver* resolver_;
  std::shared_ptr<const DanceStructure> structure_;
  QLabel* summary_;
  QTreeWidget* tree_;
  QAction* name_;
  QAction* split_;
  QMenu* merge_menu_;
  QMenu* move_menu_;
};

}  // namespace kp::ui
