#pragma once
// The 3D view's scene without any GL: the clip, its figure and centre of mass, and the vertices
// of one frame (markers, bones, L/R labels, hand and foot trails, the CoM and its shadow on the
// floor) built at a time. Every buffer is kept between frames, so a frame allocates nothing once
// the first few have been built.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "motion/body_model.h"
#include "motion/motion_clip.h"
#include "skeleton/orbit_camera.h"
#include "skeleton/pose_sampler.h"
#include "skeleton/skeleton_figure.h"

namespace kp::ui {

// Shapes of point sprites, drawn by the fragment shader.
enum class PointShape : int { Disc = 0, Square, Diamond, Ring, GlyphL, GlyphR };

// One vertex, for points and lines alike (lines ignore size, shape and offset).
struct SceneVertex {
  float x, y, z;
  float r, g, b, a;
  float size;                // point diameter in pixels
  float shape;               // PointShape
  float offset_x, offset_y;  // pixels, screen space (y up), e.g. a label beside its hand
  float pad;
};

struct VertexRange {
  int first = 0, count = 0;
};

// One frame's vertices and where each kind starts in them.
struct FrameGeometry {
  std::vector<SceneVertex> vertices;
  VertexRange markers, labels;          // points
  VertexRange bones, trails, com_drop;  // line segments (pairs of vertices)
};

class SkeletonScene {
public:
  static constexpr double kTrailHalfWindow = 0.5;  // seconds either side of the cursor

  void setClip(std::shared_ptr<const MotionClip> clip, const BodyModel& body);
  // The centre of mass per clip frame (NaN where unknown); empty = none drawn.
  void setCentreOfMass(std::vector<Eigen::Vector3f> com);

  const MotionClip* clip() const { return clip_.get(); }
  const SkeletonFigure& figure() const { return figure_; }
  Bounds bounds() const { return bounds_; }

  // The figure points at time_s (as drawn by the last build() when the time is the same).
  const std::vector<Eigen::Vector3f>& poseAt(double time_s);
  std::optional<Eigen::Vector3f> facingAt(double time_s);

  void build(double time_s, FrameGeometry& out);

  // The floor: a grid of 0.5 m squares on z = 0 around the dancer's space.
  std::vector<SceneVertex> floorGrid() const;

private:
  std::shared_ptr<const MotionClip> clip_;
  SkeletonFigure figure_;
  std::vector<Eigen::Vector3f> com_;
  Bounds bounds_;
  std::vector<Eigen::Vector3f> pose_;
  double pose_time_ = NAN;
  std::vector<TrailSample> trail_;
};

}  // namespace kp::ui
