#pragma once
// What the 3D view writes over its picture of the markers: the label of the marker under the
// mouse (or of every marker, when labels are toggled on), rings round the markers a mapping has
// selected, and which markers are in a gap now (so a gap is seen, not only missed). Computed from
// the scene's pose at the view's time and the camera; painted with QPainter over the GL frame.
#include <optional>
#include <vector>

#include <QPointF>
#include <QString>

#include "skeleton/orbit_camera.h"
#include "skeleton/skeleton_scene.h"

class QPainter;

namespace kp::ui {

struct MarkerLabel {
  int point = -1;
  QPointF position;  // widget pixels
  QString text;
};

struct MarkerOverlay {
  std::vector<MarkerLabel> labels;  // to write beside their marker
  std::vector<QPointF> highlights;  // rings round selected markers that are seen now
  std::vector<QString> in_gap;      // labels of the markers not seen at this time
  int marker_count = 0;

  void paint(QPainter& painter) const;
};

// The clip point nearest to `mouse` on the screen within `radius` pixels, if any.
std::optional<int> marker_at(SkeletonScene& scene, const OrbitCamera& camera, double time_s,
                             QPointF mouse, int width, int height, double radius = 10.0);

// `all`: every seen marker's label; else only `hovered`'s. `highlighted`: clip points to ring.
MarkerOverlay marker_overlay(SkeletonScene& scene, const OrbitCamera& camera, double time_s,
                             int width, int height, bool all, std::optional<int> hovered,
                             const std::vector<int>& highlighted);

}  // namespace kp::ui
