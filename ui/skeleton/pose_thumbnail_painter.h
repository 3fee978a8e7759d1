#pragma once
// A pose drawn with QPainter through the same orbit camera as the 3D view (the gallery's
// thumbnails): cheap, needs no GL, and shows the pose as the view would from the front.
#include <QPainter>
#include <QRectF>
#include <vector>

#include <Eigen/Core>

#include "skeleton/orbit_camera.h"
#include "skeleton/skeleton_figure.h"

namespace kp::ui {

// Facing the dancer (the view's front preset) and framing this one pose in a rect of that aspect.
OrbitCamera thumbnail_camera(const std::vector<Eigen::Vector3f>& pose, const SkeletonFigure& figure,
                             float aspect);

// Segments in their side's colour, hands and feet as discs (left) and squares (right), a floor
// line under the feet; opacity < 1 greys a rejected pose out.
void paint_pose(QPainter& painter, const QRectF& rect, const std::vector<Eigen::Vector3f>& pose,
                const SkeletonFigure& figure, const OrbitCamera& camera, double opacity = 1.0);

}  // namespace kp::ui
