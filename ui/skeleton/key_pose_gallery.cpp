#include "skeleton/key_pose_gallery.h"

#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "skeleton/key_pose_thumbnail.h"
#include "skeleton/pose_sampler.h"
#include "time_cursor.h"

namespace kp::ui {

KeyPoseGallery::KeyPoseGallery(QWidget* parent) : QWidget(parent) {
  setAccessibleName(tr("Key pose gallery"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  scroll_ = new QScrollArea(this);
  scroll_->setWidgetResizable(true);
  scroll_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  scroll_->setAccessibleName(tr("Key pose thumbnails"));
  layout->addWidget(scroll_);
  empty_ = new QLabel(tr("No key poses yet."), this);
  empty_->setAlignment(Qt::AlignCenter);
  layout->addWidget(empty_);
  rebuild();
}

void KeyPoseGallery::setClip(std::shared_ptr<const MotionClip> clip, const BodyModel& body) {
  clip_ = std::move(clip);
  figure_ = clip_ ? std::make_shared<const SkeletonFigure>(SkeletonFigure::build(*clip_, body)) : nullptr;
  rebuild();
}

void KeyPoseGallery::setKeyPoses(const std::vector<KeyPose>& key_poses) {
  key_poses_ = key_poses;
  std::stable_sort(key_poses_.begin(), key_poses_.end(),
                   [](const KeyPose& a, const KeyPose& b) { return a.time_s < b.time_s; });
  rebuild();
}

void KeyPoseGallery::setReferencePoses(std::vector<double> times_s) {
  reference_ = std::move(times_s);
  std::sort(reference_.begin(), reference_.end());
  rebuild();
}

void KeyPoseGallery::setMatchTolerance(double seconds) {
  tolerance_ = std::max(0.0, seconds);
  rebuild();
}

void KeyPoseGallery::setTimeCursor(TimeCursor* cursor) {
  if (cursor_) disconnect(cursor_, nullptr, this, nullptr);
  cursor_ = cursor;
  if (!cursor) return;
  connect(cursor, &TimeCursor::timeChanged, this, &KeyPoseGallery::highlight);
  highlight(cursor->time());
}

KeyPoseThumbnail* KeyPoseGallery::makeThumbnail(double time_s, std::optional<KeyPoseStatus> status) {
  std::vector<Eigen::Vector3f> pose;
  if (clip_ && figure_) sample_pose(*clip_, *figure_, time_s, pose);
  auto* thumb = new KeyPoseThumbnail(time_s, status, figure_, std::move(pose), strip_);
  connect(thumb, &QAbstractButton::clicked, this, [this, time_s] {
    if (cursor_) cursor_->setTime(time_s);
    emit poseClicked(time_s);
  });
  return thumb;
}

void KeyPoseGallery::rebuild() {
  key_thumbs_.clear();
  reference_thumbs_.clear();
  strip_ = new QWidget;  // the scroll area deletes the old strip and its thumbnails
  grid_ = new QGridLayout(strip_);
  grid_->setSpacing(4);
  grid_->setContentsMargins(4, 4, 4, 4);
  const bool with_reference = !reference_.empty();
  if (with_reference) {  // row titles, only needed when there are two rows
    auto* detected = new QLabel(tr("Detected"), strip_);
    auto* reference = new QLabel(tr("Reference"), strip_);
    grid_->addWidget(detected, 0, 0);
    grid_->addWidget(reference, 1, 0);
  }
  // Merge the two sorted lists into columns: a detected and a reference pose within the
  // tolerance of each other share one; anything unmatched has a column of its own.
  std::size_t k = 0, r = 0;
  int column = 1;
  while (k < key_poses_.size() || r < reference_.size()) {
    const bool has_k = k < key_poses_.size(), has_r = r < reference_.size();
    const bool together = has_k && has_r && std::abs(key_poses_[k].time_s - reference_[r]) <= tolerance_;
    const bool key_first = has_k && (!has_r || key_poses_[k].time_s <= reference_[r]);
    if (together || key_first) {
      KeyPoseThumbnail* t = makeThumbnail(key_poses_[k].time_s, key_poses_[k].status);
      grid_->addWidget(t, 0, column);
      key_thumbs_.push_back(t);
      ++k;
    }
    if (together || !key_first) {
      KeyPoseThumbnail* t = makeThumbnail(reference_[r], std::nullopt);
      grid_->addWidget(t, 1, column);
      reference_thumbs_.push_back(t);
      ++r;
    }
    ++column;
  }
  grid_->setColumnStretch(column, 1);
  grid_->setRowStretch(2, 1);
  scroll_->setWidget(strip_);
  const bool empty = key_thumbs_.empty() && reference_thumbs_.empty();
  empty_->setVisible(empty);
  scroll_->setVisible(!empty);
  if (cursor_) highlight(cursor_->time());
}

void KeyPoseGallery::highlight(double time_s) {
  // The cursor is at a pose when it is within half a frame of it (or 1 ms without a clip).
  const double near = clip_ && clip_->frame_rate > 0 ? 0.5 / clip_->frame_rate : 1e-3;
  KeyPoseThumbnail* current = nullptr;
  for (auto* list : {&key_thumbs_, &reference_thumbs_})
    for (KeyPoseThumbnail* t : *list) {
      const bool here = std::abs(t->time() - time_s) <= near;
      t->setCurrent(here);
      if (here && !current) current = t;
    }
  if (current) scroll_->ensureWidgetVisible(current);
}

}  // namespace kp::ui
