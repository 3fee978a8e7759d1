#pragma once
// Joins the beat lines of the timeline (spectrogram and onset lanes) to the review model, as
// KeyPoseReviewBinding does for key poses: the lanes draw the model's beats (detected and edited
// ones apart) and follow every edit and undo; a drag on a beat line moves the beat through the
// model, snapped by snap_beat() (onset peaks, else analysis frames; Shift moves freely) with a
// guide line, as ONE undo step (begin / drag / end); cancelDrag() (Esc) puts it back.
#include <memory>
#include <vector>

#include <QObject>

#include "analysis_snapshot.h"
#include "timeline/beat_snap.h"

namespace kp::ui {

class BeatLines;
class KeyPoseModel;
class TimelineWidget;

class BeatEditBinding : public QObject {
  Q_OBJECT
public:
  BeatEditBinding(KeyPoseModel* model, TimelineWidget* timeline, QObject* parent = nullptr);

  KeyPoseModel* model() const { return model_; }

  // The beat within tolerance_s of time_s (its id), or 0. Beats hidden at this zoom (too dense to
  // tell apart) cannot be grabbed.
  int beatNear(double time_s, double tolerance_s) const;
  bool beginDrag(int id);
  // free_move: Shift held. Returns the time the beat went to.
  double dragTo(double time_s, double tolerance_s, bool free_move);
  // Returns where the beat was left (NaN without a drag).
  double endDrag();
  void cancelDrag();
  bool dragging() const { return drag_id_ != 0; }

private:
  void refreshLines();
  void hideGuides();

  KeyPoseModel* model_;
  TimelineWidget* timeline_;
  std::vector<BeatLines*> lines_;
  int drag_id_ = 0;
  BeatSnapGrid grid_;
  std::shared_ptr<const AnalysisSnapshot> grid_snapshot_;
};

}  // namespace kp::ui
