#pragma once
// The key pose lane: the key poses under review on the upper row and, when one is loaded, the
// reference annotation (a master's key poses) on the lower row. Status shows by colour AND by
// shape, so it reads in grey print and for colour-blind reviewers.
#include <vector>

#include <QCoreApplication>

#include "annotation/annotation_document.h"
#include "timeline/timeline_lane.h"

class QCPItemStraightLine;

namespace kp::ui {

struct KeyPoseMark {
  int id = 0;  // the review model's id (0 before a review model supplies the marks)
  double time_s = 0.0;
  KeyPoseStatus status = KeyPoseStatus::Detected;
};

class KeyPoseLane : public TimelineLane {
  Q_DECLARE_TR_FUNCTIONS(kp::ui::KeyPoseLane)
public:
  KeyPoseLane(QCustomPlot* plot, QCPAxisRect* rect);

  int stretch() const override { return 8; }
  double minimumTextLines() const override { return 2.8; }  // two rows of marks, each labelled
  // Shows the detected key poses until a review model supplies marks of its own.
  void setSnapshot(const AnalysisSnapshot& snapshot) override;
  void retranslate() override;

  void setMarks(const std::vector<KeyPoseMark>& marks);
  void setReference(const std::vector<double>& times_s);
  const std::vector<KeyPoseMark>& marks() const { return marks_; }
  // Index of the mark nearest `time_s` within `tolerance_s`, or -1.
  int markNear(double time_s, double tolerance_s) const;
  // While a mark is dragged: where it would land, and the guide line (NaN hides it).
  void showDragPreview(double time_s, double guide_s);
  void hideDragPreview();
  // Whether the marks come from the review model (then snapshots no longer replace them).
  void setMarksFromReview(bool on) { marks_from_review_ = on; }

  static QString statusName(KeyPoseStatus status);

private:
  static constexpr int kStatusCount = kKeyPoseStatusCount;
  void redrawMarks();

  QCPGraph* status_graphs_[kStatusCount];
  QCPGraph* reference_;
  QCPGraph* preview_;
  QCPItemStraightLine* guide_;
  std::vector<KeyPoseMark> marks_;
  bool marks_from_review_ = false;
};

}  // namespace kp::ui
