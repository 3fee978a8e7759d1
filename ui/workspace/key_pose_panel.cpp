#include "workspace/key_pose_panel.h"

#include <QHBoxLayout>

#include "eval/key_pose_matching.h"
#include "motion/body_model.h"
#include "review/key_pose_model.h"
#include "skeleton/key_pose_gallery.h"
#include "time_cursor.h"
#include "workspace/key_pose_note_editor.h"

namespace kp::ui {

KeyPosePanel::KeyPosePanel(KeyPoseModel* model, TimeCursor* cursor,
                           std::function<int()> key_pose_at_cursor, QWidget* parent)
    : QWidget(parent),
      model_(model),
      cursor_(cursor),
      key_pose_at_cursor_(std::move(key_pose_at_cursor)),
      gallery_(new KeyPoseGallery(this)),
      editor_(new KeyPoseNoteEditor(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(editor_);
  layout->addWidget(gallery_, 1);
  gallery_->setTimeCursor(cursor_);

  for (auto signal : {&KeyPoseModel::keyPosesChanged, &KeyPoseModel::documentReset})
    connect(model_, signal, this, [this] {
      showKeyPoses();
      showReference();
    });
  connect(model_, &KeyPoseModel::keyPoseChanged, this, &KeyPosePanel::showKeyPoses);
  connect(model_, &KeyPoseModel::referenceChanged, this, &KeyPosePanel::showReference);
  connect(cursor_, &TimeCursor::timeChanged, this, &KeyPosePanel::showSelection);
  connect(editor_, &KeyPoseNoteEditor::noteEdited, model_, &KeyPoseModel::setKeyPoseNote);
  // No selection yet: the selector may need what its owner builds after this panel.
  gallery_->setKeyPoses(model_->document().key_poses());
  showReference();
}

void KeyPosePanel::setClip(std::shared_ptr<const MotionClip> clip) {
  if (clip == clip_) return;
  clip_ = std::move(clip);
  try {
    gallery_->setClip(clip_, clip_ ? BodyModel::detect(*clip_) : BodyModel());
  } catch (const std::exception&) {
    gallery_->setClip(nullptr, BodyModel());  // the 3D view reports why it cannot draw the body
  }
  showSelection();  // the frame rate decides which key pose is at the cursor
}

void KeyPosePanel::showKeyPoses() {
  gallery_->setKeyPoses(model_->document().key_poses());
  showSelection();
}

void KeyPosePanel::showReference() {
  const AnnotationDocument& document = model_->document();
  const auto& reference = document.reference;
  // Columns match as the score does (File > Import reference), so a gap is a miss it counts.
  gallery_->setMatchTolerance(
      document.beat_period_s > 0 ? default_keypose_tolerance(document.beat_period_s) : 0.1);
  gallery_->setReferencePoses(reference ? reference->times_s : std::vector<double>{});
}

void KeyPosePanel::showSelection() {
  const int id = key_pose_at_cursor_ ? key_pose_at_cursor_() : 0;
  editor_->showKeyPose(id ? model_->document().key_pose(id) : nullptr);
}

}  // namespace kp::ui
