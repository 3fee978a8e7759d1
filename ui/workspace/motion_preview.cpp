#include "workspace/motion_preview.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

namespace kp::ui {

MotionPreview::MotionPreview(QWidget* parent) : QWidget(parent) {
  setMinimumSize(260, 260);
  setAccessibleName(tr("Preview of the first frame"));
}

void MotionPreview::setClip(std::shared_ptr<const MotionClip> clip) {
  clip_ = std::move(clip);
  setTransform(loaded_up_, up_, scale_);
}

void MotionPreview::setTransform(char loaded_up, char up, double scale) {
  loaded_up_ = loaded_up;
  up_ = up;
  scale_ = scale;
  const auto points = framePoints();
  float lo = INFINITY, hi = -INFINITY;
  for (const auto& p : points) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
  }
  height_m_ = points.empty() ? 0.0 : hi - lo;
  update();
}

namespace {

// A world point (z up) of a clip loaded with the file's axis `loaded` up, as it would be with the
// file's axis `up` up: back to the file's axes, then to the world as to_world_axes does.
Eigen::Vector3f with_up_axis(const Eigen::Vector3f& w, char loaded, char up) {
  if (loaded == up) return w;
  Eigen::Vector3f f = w;  // the file's (x, y, z)
  if (loaded == 'y') f = {w.x(), w.z(), -w.y()};
  if (loaded == 'x') f = {w.z(), w.x(), w.y()};
  if (up == 'y') return {f.x(), -f.z(), f.y()};
  if (up == 'x') return {f.y(), f.z(), f.x()};
  return f;
}

}  // namespace

std::vector<Eigen::Vector3f> MotionPreview::framePoints() const {
  std::vector<Eigen::Vector3f> out;
  if (!clip_ || clip_->frame_count <= 0) return out;
  // The first frame where most points are present (captures often start with gaps).
  int frame = 0;
  for (int f = 0; f < std::min(clip_->frame_count, 600); f += 10) {
    int valid = 0;
    for (int p = 0; p < clip_->point_count(); ++p) valid += clip_->valid(f, p);
    if (valid * 10 >= clip_->point_count() * 9) {
      frame = f;
      break;
    }
  }
  for (int p = 0; p < clip_->point_count(); ++p) {
    if (!clip_->valid(frame, p)) continue;
    out.push_back(with_up_axis(clip_->position(frame, p) * float(scale_), loaded_up_, up_));
  }
  return out;
}

void MotionPreview::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), QColor(250, 250, 248));
  const auto points = framePoints();
  if (points.empty()) {
    painter.drawText(rect(), Qt::AlignCenter, tr("Nothing to preview"));
    return;
  }
  float x0 = INFINITY, x1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    z0 = std::min(z0, p.z());
    z1 = std::max(z1, p.z());
  }
  // Fit at least 2.5 m so the grid keeps its meaning: a tiny figure looks tiny.
  const double span = std::max({double(x1 - x0), double(z1 - z0), 2.5});
  const double px_per_m = 0.85 * std::min(width(), height()) / span;
  const double cx = (x0 + x1) / 2, cz = (z0 + z1) / 2;
  auto to_screen = [&](double x, double z) {
    return QPointF(width() / 2.0 + (x - cx) * px_per_m, height() / 2.0 - (z - cz) * px_per_m);
  };
  painter.setPen(QPen(QColor(210, 210, 210), 1));
  for (int m = int(std::floor(cz - span)); m <= int(std::ceil(cz + span)); ++m)
    painter.drawLine(to_screen(cx - span, m), to_screen(cx + span, m));
  for (int m = int(std::floor(cx - span)); m <= int(std::ceil(cx + span)); ++m)
    painter.drawLine(to_screen(m, cz - span), to_screen(m, cz + span));
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(30, 60, 170));
  for (const auto& p : points) painter.drawEllipse(to_screen(p.x(), p.z()), 2.5, 2.5);
  painter.setPen(Qt::black);
  painter.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop,
                   tr("Height %1 m (grid: 1 m)").arg(height_m_, 0, 'f', 2));
}

}  // namespace kp::ui
