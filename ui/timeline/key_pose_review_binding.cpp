#include "timeline/key_pose_review_binding.h"

#include <cmath>
#include <limits>

#include "review/key_pose_model.h"
#include "timeline/key_pose_lane.h"

namespace kp::ui {

KeyPoseReviewBinding::KeyPoseReviewBinding(KeyPoseModel* model, KeyPoseLane* lane, QObject* parent)
    : QObject(parent), model_(model), lane_(lane), snap_(&model->document()) {
  lane_->setMarksFromReview(true);
  connect(model_, &KeyPoseModel::keyPosesChanged, this, &KeyPoseReviewBinding::refreshMarks);
  connect(model_, &KeyPoseModel::keyPoseChanged, this, &KeyPoseReviewBinding::refreshMarks);
  connect(model_, &KeyPoseModel::referenceChanged, this, &KeyPoseReviewBinding::refreshMarks);
  connect(model_, &KeyPoseModel::documentReset, this, &KeyPoseReviewBinding::refreshMarks);
  refreshMarks();
}

void KeyPoseReviewBinding::refreshMarks() {
  const AnnotationDocument& doc = model_->document();
  std::vector<KeyPoseMark> marks;
  marks.reserve(doc.key_poses().size());
  for (const KeyPose& k : doc.key_poses()) marks.push_back({k.id, k.time_s, k.status});
  lane_->setMarks(marks);
  lane_->setReference(doc.reference ? doc.reference->times_s : std::vector<double>{});
  emit changed();
}

int KeyPoseReviewBinding::keyPoseNear(double time_s, double tolerance_s) const {
  const int index = lane_->markNear(time_s, tolerance_s);
  return index < 0 ? 0 : lane_->marks()[std::size_t(index)].id;
}

bool KeyPoseReviewBinding::beginDrag(int id) {
  if (!model_->beginKeyPoseDrag(id)) return false;
  drag_id_ = id;
  return true;
}

double KeyPoseReviewBinding::dragTo(double time_s, double tolerance_s, bool free_move) {
  if (!drag_id_) return time_s;
  const SnapTarget target = snap_.snap(time_s, tolerance_s, free_move, drag_id_);
  // A guide line only for musical targets and key poses; a frame snap is too small to show.
  const bool guide = target.snapped() && target.kind != SnapKind::Frame;
  model_->dragKeyPose(target.time_s);
  lane_->showDragPreview(target.time_s,
                         guide ? target.time_s : std::numeric_limits<double>::quiet_NaN());
  emit changed();
  return target.time_s;
}

void KeyPoseReviewBinding::endDrag() {
  if (!drag_id_) return;
  drag_id_ = 0;
  model_->endKeyPoseDrag();
  lane_->hideDragPreview();
  emit changed();
}

void KeyPoseReviewBinding::cancelDrag() {
  if (!drag_id_) return;
  drag_id_ = 0;
  model_->cancelDrag();
  lane_->hideDragPreview();
  emit changed();
}

}  // namespace kp::ui
