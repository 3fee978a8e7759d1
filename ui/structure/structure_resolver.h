#pragma once
// The dance's structure as the master sees it, kept current: the primitives between the
// document's active key poses (so a deleted, moved or added key pose changes them at once),
// classified from the analysis's processed motion (analysis/primitive_classes.h), with the
// master's decisions laid over them (annotation/structure_decisions.h). Derived state: it owns
// nothing the user decided (the decisions live in the document, behind KeyPoseModel's undo
// stack); it writes what it resolved back into the document as its derived rows, so that saves
// and exports carry the structure as shown. The Structure lane and the Primitives dock show it;
// the dock's edits go through here, each one undo step.
#include <memory>
#include <vector>

#include <QObject>
#include <QTimer>

#include "analysis/primitive_classes.h"
#include "analysis_snapshot.h"

namespace kp::ui {

class ReviewSession;

class StructureResolver : public QObject {
  Q_OBJECT
public:
  // More primitives than this are not classified (the comparison is quadratic in them).
  static constexpr int kMaxPrimitives = 3000;

  explicit StructureResolver(ReviewSession* session, QObject* parent = nullptr);

  void setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot);
  // Never null; empty before an analysis with motion has finished.
  std::shared_ptr<const DanceStructure> structure() const { return structure_; }
  // Resolves now (otherwise it happens once control returns to the event loop).
  void resolveNow();

  // ---- the master's edits: each one undo step; indices into structure() ----
  void mergeClasses(int from_class, int into_class);
  void splitClass(const std::vector<int>& occurrences);
  void moveOccurrence(int occurrence, int into_class);  // -1: into a new class
  void nameClass(int class_index, const QString& name);

signals:
  void structureChanged(std::shared_ptr<const kp::DanceStructure> structure);

private:
  void schedule();
  // One edit: the new decisions from the structure as shown and the current ones, one undo step.
  template <typename Edit>
  void edit(Edit make_decisions, const QString& text);

  ReviewSession* session_;
  std::shared_ptr<const AnalysisSnapshot> snapshot_;
  std::shared_ptr<const DanceStructure> structure_;
  QTimer timer_;
};

}  // namespace kp::ui
