#include "skeleton/key_pose_gallery.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "skeleton/key_pose_thumbnail.h"
#include "time_cursor.h"

namespace kp::ui {

namespace {
constexpr int kSpacing = 4;
// Thumbnail heights (px) between which they follow the strip's height, and their shape.
constexpr int kMinHeight = 90, kMaxHeight = 200;  // one row (no reference) grows
constexpr double kAspect = 104.0 / 150.0;
}  // namespace

KeyPoseGallery::KeyPoseGallery(QWidget* parent) : QWidget(parent) {
  setAccessibleName(tr("Key pose gallery"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  scroll_ = new QScrollArea(this);
  scroll_->setWidgetResizable(true);
  scroll_->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  scroll_->setAccessibleName(tr("Key pose thumbnails"));
  scroll_->viewport()->installEventFilter(this);
  thumb_size_ = QSize(int(kMaxHeight * kAspect), kMaxHeight);
  layout->addWidget(scroll_);
  empty_ = new QLabel(tr("No key poses yet."), this);
  empty_->setAlignment(Qt::AlignCenter);
  layout->addWidget(empty_);
  rebuild({});
}

void KeyPoseGallery::setClip(std::shared_ptr<const MotionClip> clip, const BodyModel& body) {
  clip_ = std::move(clip);
  figures_.setClip(
      clip_, clip_ ? std::make_shared<const SkeletonFigure>(SkeletonFigure::build(*clip_, body))
                   : nullptr);
  for (auto* list : {&key_thumbs_, &reference_thumbs_})
    for (KeyPoseThumbnail* t : *list) t->update();
}

void KeyPoseGallery::setKeyPoses(const std::vector<KeyPose>& key_poses) {
  key_poses_ = key_poses;
  std::stable_sort(key_poses_.begin(), key_poses_.end(),
                   [](const KeyPose& a, const KeyPose& b) { return a.time_s < b.time_s; });
  refresh();
}

void KeyPoseGallery::setReferencePoses(std::vector<double> times_s) {
  reference_ = std::move(times_s);
  std::sort(reference_.begin(), reference_.end());
  refresh();
}

void KeyPoseGallery::setMatchTolerance(double seconds) {
  tolerance_ = std::max(0.0, seconds);
  refresh();
}

void KeyPoseGallery::setTimeCursor(TimeCursor* cursor) {
  if (cursor_) disconnect(cursor_, nullptr, this, nullptr);
  cursor_ = cursor;
  if (!cursor) return;
  connect(cursor, &TimeCursor::timeChanged, this, &KeyPoseGallery::highlight);
  highlight(cursor->time());
}

KeyPoseThumbnail* KeyPoseGallery::makeThumbnail(double time_s,
                                                std::optional<KeyPoseStatus> status) {
  auto* thumb = new KeyPoseThumbnail(time_s, status, &figures_, strip_);
  thumb->setFixedSize(thumb_size_);
  connect(thumb, &QAbstractButton::clicked, this, [this, thumb] {
    const double t = thumb->time();  // read now: the thumbnail may have been updated in place
    if (cursor_) cursor_->setTime(t);
    emit poseClicked(t);
  });
  return thumb;
}

std::vector<KeyPoseGallery::Column> KeyPoseGallery::planColumns() const {
  // Merge the two sorted lists into columns: a detected and a reference pose within the
  // tolerance of each other share one; anything unmatched has a column of its own.
  std::vector<Column> columns;
  std::size_t k = 0, r = 0;
  while (k < key_poses_.size() || r < reference_.size()) {
    const bool has_k = k < key_poses_.size(), has_r = r < reference_.size();
    const bool together =
        has_k && has_r && std::abs(key_poses_[k].time_s - reference_[r]) <= tolerance_;
    const bool key_first = has_k && (!has_r || key_poses_[k].time_s <= reference_[r]);
    Column c;
    if (together || key_first) c.key = int(k++);
    if (together || !key_first) c.reference = int(r++);
    columns.push_back(c);
  }
  return columns;
}

void KeyPoseGallery::refresh() {
  std::vector<Column> columns = planColumns();
  if (columns != columns_) {
    rebuild(std::move(columns));
    return;
  }
  // Same columns: the same thumbnails show the new times and statuses (lists are in time order).
  for (std::size_t i = 0; i < key_thumbs_.size(); ++i)
    key_thumbs_[i]->setKeyPose(key_poses_[i].time_s, key_poses_[i].status);
  for (std::size_t i = 0; i < reference_thumbs_.size(); ++i)
    reference_thumbs_[i]->setKeyPose(reference_[i], std::nullopt);
  if (cursor_) highlight(cursor_->time());
}

void KeyPoseGallery::rebuild(std::vector<Column> columns) {
  ++rebuilds_;
  columns_ = std::move(columns);
  key_thumbs_.clear();
  reference_thumbs_.clear();
  strip_ = new QWidget;  // the scroll area deletes the old strip and its thumbnails
  grid_ = new QGridLayout(strip_);
  grid_->setSpacing(kSpacing);
  grid_->setContentsMargins(kSpacing, kSpacing, kSpacing, kSpacing);
  if (!reference_.empty()) {  // row titles, only needed when there are two rows
    auto* detected = new QLabel(tr("Detected"), strip_);
    auto* reference = new QLabel(tr("Reference"), strip_);
    grid_->addWidget(detected, 0, 0);
    grid_->addWidget(reference, 1, 0);
  }
  int column = 1;
  for (const Column& c : columns_) {
    if (c.key >= 0) {
      const KeyPose& k = key_poses_[std::size_t(c.key)];
      KeyPoseThumbnail* t = makeThumbnail(k.time_s, k.status);
      grid_->addWidget(t, 0, column);
      key_thumbs_.push_back(t);
    }
    if (c.reference >= 0) {
      KeyPoseThumbnail* t = makeThumbnail(reference_[std::size_t(c.reference)], std::nullopt);
      grid_->addWidget(t, 1, column);
      reference_thumbs_.push_back(t);
    }
    ++column;
  }
  grid_->setColumnStretch(column, 1);
  grid_->setRowStretch(2, 1);
  // The new strip keeps the old one's scroll position (e.g. after adding a key pose at 8 min).
  const int scrolled = scroll_->horizontalScrollBar()->value();
  scroll_->setWidget(strip_);
  scroll_->horizontalScrollBar()->setValue(scrolled);
  const bool empty = key_thumbs_.empty() && reference_thumbs_.empty();
  empty_->setVisible(empty);
  scroll_->setVisible(!empty);
  fitThumbnails();
  if (cursor_) highlight(cursor_->time());
}

bool KeyPoseGallery::eventFilter(QObject* watched, QEvent* event) {
  if (watched == scroll_->viewport() && event->type() == QEvent::Resize) fitThumbnails();
  return QWidget::eventFilter(watched, event);
}

void KeyPoseGallery::fitThumbnails() {
  const int rows = reference_.empty() ? 1 : 2;
  const int available = scroll_->viewport()->height() - 2 * kSpacing - (rows - 1) * kSpacing;
  const int height = std::clamp(available / rows, kMinHeight, kMaxHeight);
  const QSize size(int(std::lround(height * kAspect)), height);
  if (size == thumb_size_) return;
  thumb_size_ = size;
  for (auto* list : {&key_thumbs_, &reference_thumbs_})
    for (KeyPoseThumbnail* t : *list) t->setFixedSize(size);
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
