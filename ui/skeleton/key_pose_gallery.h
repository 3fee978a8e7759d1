#pragma once
// The key pose gallery (the paper's Fig. 10): a strip of thumbnails of the skeleton at each key
// pose, with its review status; when a reference annotation is loaded, its key poses in a second
// row, each under the detected one it matches (within the match tolerance) so that misses and
// false detections show as gaps. A click moves the shared cursor to the pose; the pose at the
// cursor is highlighted and scrolled into view.
//
// Cheap with hundreds of key poses: figures are drawn only when a thumbnail is first shown and
// then cached (PoseThumbnailCache); a change that keeps the columns (accept, reject, a note, a
// key pose dragged among its neighbours) updates the thumbnails in place, and only a change of
// the columns (add, delete, a move past a neighbour, a new reference) builds the strip again.
// The thumbnails fit the strip's height (one row, or two with a reference), so the dock they sit
// in decides how large they are.
#include <QPointer>
#include <QWidget>
#include <memory>
#include <vector>

#include "annotation/annotation_document.h"
#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "skeleton/pose_thumbnail_cache.h"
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
  const PoseThumbnailCache& figures() const { return figures_; }
  int rebuildCount() const { return rebuilds_; }  // strips built so far (tests, benchmarks)

  QSize thumbnailSize() const { return thumb_size_; }

signals:
  void poseClicked(double time_s);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  // One column of the strip: the index of its detected key pose and of its reference pose
  // (-1 when it has none).
  struct Column {
    int key = -1, reference = -1;
    bool operator==(const Column&) const = default;
  };
  std::vector<Column> planColumns() const;
  void refresh();  // in place when the columns stay, else rebuild()
  void rebuild(std::vector<Column> columns);
  KeyPoseThumbnail* makeThumbnail(double time_s, std::optional<KeyPoseStatus> status);
  void highlight(double time_s);
  void fitThumbnails();  // to the height of the scroll area's viewport

  std::shared_ptr<const MotionClip> clip_;
  PoseThumbnailCache figures_;
  std::vector<Column> columns_;
  QSize thumb_size_;
  int rebuilds_ = 0;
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
