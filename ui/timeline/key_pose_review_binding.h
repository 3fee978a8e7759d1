#pragma once
// Joins the key pose lane to the review model: the lane shows the model's key poses (and its
// reference annotation), and a drag on the lane moves a key pose through the model, snapped by the
// snap model with a guide line, as ONE undo step (begin / drag / end).
#include <QObject>

#include "review/snap_model.h"

namespace kp::ui {

class KeyPoseLane;
class KeyPoseModel;

class KeyPoseReviewBinding : public QObject {
  Q_OBJECT
public:
  KeyPoseReviewBinding(KeyPoseModel* model, KeyPoseLane* lane, QObject* parent = nullptr);

  KeyPoseModel* model() const { return model_; }
  SnapModel& snap() { return snap_; }

  // The key pose within tolerance_s of time_s (id), or 0.
  int keyPoseNear(double time_s, double tolerance_s) const;
  bool beginDrag(int id);
  // free_move: Shift held (no snapping). Returns the time the key pose went to.
  double dragTo(double time_s, double tolerance_s, bool free_move);
  void endDrag();
  void cancelDrag();
  bool dragging() const { return drag_id_ != 0; }

signals:
  void changed();  // the lane needs a redraw

private:
  void refreshMarks();

  KeyPoseModel* model_;
  KeyPoseLane* lane_;
  SnapModel snap_;
  int drag_id_ = 0;
};

}  // namespace kp::ui
