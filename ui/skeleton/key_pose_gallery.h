#pragma once
// The key pose gallery (the paper's Fig. 10): a strip of thumbnails of the skeleton at each key
// pose, with its review status; when a reference annotation is loaded, its key poses in a second
// row, each under the detected one it matches (within the match tolerance) so that misses and
// false detections show as gaps. A click moves the shared cursor to the pose; the pose at the
// cursor is highlighted and scrolled into view.
#include <QPointer>
#include <QWidget>
#include <memory>
#include <vector>

#include "annotation/annotation_document.h"
#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "skeleton/skeleton_figure.h"

class QGridLayout;
class QLabel;
class QScrollArea;

namespace kp::ui {

class KeyPoseThumbnail;
class TimeCursor;

class KeyPoseGallery : public QWidget {
  Q_OBJECT
public:
  explicit KeyPoseGallery(QWidget* parent = nullptr);

  // The motion the thumbnails show (null = none: the strip is empty).
  void setClip(std::shared_ptr<const MotionClip> clip, const BodyModel& body);
  // The key poses under review, any order (e.g. AnnotationDocument::key_poses()).
  void setKeyPoses(const std::vector<KeyPose>& key_poses);
  // The reference key poses (seconds, motion clock); empty = no reference row.
  void setReferencePoses(std::vector<double> times_s);
  // A detected and a reference pose closer than this share a column (default 0.2 s).
  void setMatchTolerance(double seconds);
  // Clicks move this cursor; its time highlights the thumbnail there.
  void setTimeCursor(TimeCursor* cursor);

  const std::vector<KeyPoseThumbnail*>& keyPoseThumbnails() const { return key_thumbs_; }
  const std::vector<KeyPoseThumbnail*>& referenceThumbnails() const { return reference_thumbs_; }

signals:
  void poseClicked(double time_s);

private:
  void rebuild();
  KeyPoseThumbnail* makeThumbnail(double time_s, std::optional<KeyPoseStatus> status);
  void highlight(double time_s);

  std::shared_ptr<const MotionClip> clip_;
  std::shared_ptr<const SkeletonFigure> figure_;
  std::vector<KeyPose> key_poses_;
  std::vector<double> reference_;
  double tolerance_ = 0.2;
  QPointer<TimeCursor> cursor_;

  QScrollArea* scroll_ = nullptr;
  QWidget* strip_ = nullptr;
  QGridLayout* grid_ = nullptr;
  QLabel* empty_ = nullptr;
  std::vector<KeyPoseThumbnail*> key_thumbs_, reference_thumbs_;
};

}  // namespace kp::ui
