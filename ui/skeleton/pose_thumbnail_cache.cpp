#include "skeleton/pose_thumbnail_cache.h"

#include <QPainter>
#include <cmath>

#include "skeleton/pose_sampler.h"
#include "skeleton/pose_thumbnail_painter.h"

namespace kp::ui {

void PoseThumbnailCache::setClip(std::shared_ptr<const MotionClip> clip,
                                 std::shared_ptr<const SkeletonFigure> figure) {
  clip_ = std::move(clip);
  figure_ = std::move(figure);
  pixmaps_.clear();
}

QPixmap PoseThumbnailCache::figure(double time_s, QSize size, qreal device_pixel_ratio,
                                   bool dimmed) {
  if (!hasFigure() || size.width() < 2 || size.height() < 2) return {};
  const Key key{time_s, size.width(), size.height(), int(std::lround(device_pixel_ratio * 100)),
                dimmed};
  if (const auto it = pixmaps_.find(key); it != pixmaps_.end()) return it->second;
  if (int(pixmaps_.size()) >= kMaxPixmaps) pixmaps_.clear();

  sample_pose(*clip_, *figure_, time_s, pose_);
  QPixmap pixmap(size * device_pixel_ratio);
  pixmap.setDevicePixelRatio(device_pixel_ratio);
  pixmap.fill(Qt::transparent);
  {
    QPainter painter(&pixmap);
    const OrbitCamera camera =
        thumbnail_camera(pose_, *figure_, float(size.width()) / float(size.height()));
    paint_pose(painter, QRectF(QPointF(0, 0), QSizeF(size)), pose_, *figure_, camera,
               dimmed ? 0.35 : 1.0);
  }
  ++renders_;
  pixmaps_.emplace(key, pixmap);
  return pixmap;
}

}  // namespace kp::ui
