#pragma once
// The key poses under the workspace's views (View > Key poses): the note editor of the selected
// key pose beside the gallery of thumbnails (the paper's Fig. 10). It keeps both in step
// with the review model (every accept, reject, move, add, delete, undo and reset), shows the
// reference key poses as the gallery's second row once a reference is imported, and a click on a
// thumbnail moves the shared cursor there, which selects that key pose: the selected key pose
// is always the one at the cursor, the same one the A, R and Delete keys act on.
#include <functional>
#include <memory>

#include <QWidget>

#include "motion/motion_clip.h"

namespace kp::ui {

class KeyPoseGallery;
class KeyPoseModel;
class KeyPoseNoteEditor;
class TimeCursor;

class KeyPosePanel : public QWidget {
  Q_OBJECT
public:
  // key_pose_at_cursor: the id of the selected key pose, 0 for none.
  KeyPosePanel(KeyPoseModel* model, TimeCursor* cursor, std::function<int()> key_pose_at_cursor,
               QWidget* parent = nullptr);

  // The motion the thumbnails show; the same clip again does nothing.
  void setClip(std::shared_ptr<const MotionClip> clip);

  KeyPoseGallery* gallery() const { return gallery_; }
  KeyPoseNoteEditor* noteEditor() const { return editor_; }

private:
  void showKeyPoses();
  void showReference();
  void showSelection();

  KeyPoseModel* model_;
  TimeCursor* cursor_;
  std::function<int()> key_pose_at_cursor_;
  KeyPoseGallery* gallery_;
  KeyPoseNoteEditor* editor_;
  std::shared_ptr<const MotionClip> clip_;
};

}  // namespace kp::ui
