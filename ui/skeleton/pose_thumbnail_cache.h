#pragma once
// The gallery's figures, each drawn once. A 10-minute piece has about 330 key poses, but only the
// thumbnails on screen paint: a thumbnail asks for its figure when it first paints, the pose is
// sampled and drawn into a pixmap then, and the pixmap is reused while scrolling, after a status
// change and after the gallery is rebuilt (accept, reject, add, undo). Only the figure is cached;
// the frame, badge and time are cheap and drawn by the thumbnail itself.
#include <QPixmap>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "motion/motion_clip.h"
#include "skeleton/skeleton_figure.h"

namespace kp::ui {

class PoseThumbnailCache {
public:
  // The motion the figures show; forgets every pixmap.
  void setClip(std::shared_ptr<const MotionClip> clip,
               std::shared_ptr<const SkeletonFigure> figure);
  bool hasFigure() const { return clip_ && figure_; }

  // The pose at time_s framed in a transparent pixmap of `size` (device-independent pixels),
  // greyed out when dimmed (a rejected key pose). Null pixmap without a clip.
  QPixmap figure(double time_s, QSize size, qreal device_pixel_ratio, bool dimmed);

  int renderCount() const { return renders_; }  // figures drawn so far (tests, benchmarks)
  int size() const { return int(pixmaps_.size()); }

  // Past this many pixmaps (about 50 MB at 100 x 130 px, twice the poses of a long piece) the
  // cache starts again: simpler than LRU and never reached in practice.
  static constexpr int kMaxPixmaps = 1000;

private:
  using Key = std::tuple<double, int, int, int, bool>;  // time, width, height, dpr %, dimmed
  std::shared_ptr<const MotionClip> clip_;
  std::shared_ptr<const SkeletonFigure> figure_;
  std::map<Key, QPixmap> pixmaps_;
  std::vector<Eigen::Vector3f> pose_;  // reused between renders
  int renders_ = 0;
};

}  // namespace kp::ui
