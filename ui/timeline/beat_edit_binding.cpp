#include "timeline/beat_edit_binding.h"

#include <cmath>
#include <limits>

#include <qcustomplot.h>

#include "review/key_pose_model.h"
#include "timeline/beat_lines.h"
#include "timeline/beat_snap.h"
#include "timeline/timeline_widget.h"

namespace kp::ui {

BeatEditBinding::BeatEditBinding(KeyPoseModel* model, TimelineWidget* timeline, QObject* parent)
    : QObject(parent), model_(model), timeline_(timeline), lines_(timeline->beatLines()) {
  for (BeatLines* lines : lines_) lines->setFromReview(true);
  connect(model_, &KeyPoseModel::beatsChanged, this, &BeatEditBinding::refreshLines);
  connect(model_, &KeyPoseModel::documentReset, this, &BeatEditBinding::refreshLines);
  refreshLines();
}

void BeatEditBinding::refreshLines() {
  std::vector<double> detected, edited;
  for (const Beat& b : model_->document().beats())
    (b.edited ? edited : detected).push_back(b.time_s);
  for (BeatLines* lines : lines_) lines->setBeats(detected, edited);
  timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
}

int BeatEditBinding::beatNear(double time_s, double tolerance_s) const {
  if (lines_.empty() || !lines_.front()->shown()) return 0;
  const std::vector<Beat>& beats = model_->document().beats();
  int best = -1;
  double best_distance = tolerance_s;
  for (std::size_t i = 0; i < beats.size(); ++i) {
    const double d = std::abs(beats[i].time_s - time_s);
    if (d <= best_distance) {
      best_distance = d;
      best = int(i);
    }
  }
  if (best < 0) return 0;
  // Lines closer together than a few grab distances cannot be told apart by the pointer: a press
  // there seeks, as elsewhere, rather than pick one of them at random.
  const double t = beats[std::size_t(best)].time_s;
  const double ambiguous = 3 * tolerance_s;
  if ((best > 0 && t - beats[std::size_t(best) - 1].time_s < ambiguous) ||
      (best + 1 < int(beats.size()) && beats[std::size_t(best) + 1].time_s - t < ambiguous))
    return 0;
  return beats[std::size_t(best)].id;
}

bool BeatEditBinding::beginDrag(int id) {
  if (!model_->beginBeatDrag(id)) return false;
  drag_id_ = id;
  // The grid of this drag; the snapshot is kept so that its onset function outlives a re-run.
  grid_ = {};
  grid_snapshot_ = timeline_->snapshot();
  if (grid_snapshot_) {
    if (grid_snapshot_->audio) {
      grid_.onset = &grid_snapshot_->audio->onset;
      grid_.onset_peak = largest_onset(grid_snapshot_->audio->onset);
    }
    if (grid_snapshot_->result) grid_.clocks = grid_snapshot_->result->clocks();
  }
  grid_.motion_rate = model_->document().frame_rate;
  grid_.motion_start_s = model_->document().motion_start_s;
  const double t = model_->document().beat(id)->time_s;
  for (BeatLines* lines : lines_) lines->showGuide(t);
  return true;
}

double BeatEditBinding::dragTo(double time_s, double tolerance_s, bool free_move) {
  if (!drag_id_) return time_s;
  if (!model_->dragging()) {  // a re-run of the analysis replaced the beats mid-drag
    drag_id_ = 0;
    hideGuides();
    return time_s;
  }
  const BeatSnapTarget target = snap_beat(grid_, time_s, tolerance_s, free_move);
  model_->dragBeat(target.time_s);
  for (BeatLines* lines : lines_) lines->showGuide(target.time_s);
  return target.time_s;
}

double BeatEditBinding::endDrag() {
  if (!drag_id_) return std::numeric_limits<double>::quiet_NaN();
  const int id = drag_id_;
  drag_id_ = 0;
  model_->endBeatDrag();
  hideGuides();
  const Beat* b = model_->document().beat(id);
  return b ? b->time_s : std::numeric_limits<double>::quiet_NaN();
}

void BeatEditBinding::cancelDrag() {
  if (!drag_id_) return;
  drag_id_ = 0;
  model_->cancelDrag();
  hideGuides();
}

void BeatEditBinding::hideGuides() {
  grid_snapshot_.reset();
  for (BeatLines* lines : lines_) lines->hideGuide();
  timeline_->plot()->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace kp::ui
