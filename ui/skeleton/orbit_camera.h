#pragma once
// The orbit camera of the 3D view and of the gallery's thumbnails (one camera model, so both show
// a pose the same way). Mokka's convention: the camera turns around a target point and a fixed up
// axis, world +Z (core data is Z-up; readers convert), so the dancer never tips over.
#include <optional>

#include <Eigen/Core>

namespace kp::ui {

enum class CameraPreset { Front, Side, Top };

// An axis-aligned box; empty until the first point is added.
struct Bounds {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(1.0f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(-1.0f);

  bool empty() const { return (min.array() > max.array()).any(); }
  void add(const Eigen::Vector3f& p);  // NaN points are ignored
  Eigen::Vector3f centre() const { return 0.5f * (min + max); }
  float radius() const { return empty() ? 0.0f : 0.5f * (max - min).norm(); }
};

class OrbitCamera {
public:
  // The eye sits at target + distance * (cos(el) cos(az), cos(el) sin(az), sin(el)).
  Eigen::Vector3f target() const { return target_; }
  float distance() const { return distance_; }
  float azimuth() const { return azimuth_; }      // radians around +Z
  float elevation() const { return elevation_; }  // radians above the floor
  float verticalFov() const { return kVerticalFov; }

  void setTarget(const Eigen::Vector3f& target) { target_ = target; }
  void setDistance(float distance);
  void setAngles(float azimuth, float elevation);

  // Front looks along +Y (world +X to the right), side along -X (world +Y to the right), top
  // down -Z (+X right, +Y up the screen). With a facing direction (the dancer's forward, any
  // horizontal vector) front looks at the dancer's face and side at their left flank instead.
  void setPreset(CameraPreset preset, std::optional<Eigen::Vector3f> facing = std::nullopt);

  // Mouse gestures in pixels: drag turns around the up axis and tilts; pan moves the target in
  // the screen plane so that the point under the mouse follows it; zoom steps are wheel notches
  // (positive = closer).
  void orbit(float dx_px, float dy_px);
  void pan(float dx_px, float dy_px, int viewport_height);
  void zoom(float steps);

  // Looks at the box from the current direction, close enough that it fills the view.
  void frame(const Bounds& bounds, float aspect);

  Eigen::Vector3f eye() const;
  Eigen::Vector3f viewDirection() const;  // unit, from the eye towards the target
  Eigen::Vector3f screenRight() const;    // unit, world direction of screen +x
  Eigen::Vector3f screenUp() const;       // unit, world direction of screen +y (up)

  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect) const;  // OpenGL clip space, perspective

  // A world point in pixels of a width x height image (x right, y DOWN, origin top-left), as the
  // GL view draws it. Nothing for points behind the eye or NaN points.
  std::optional<Eigen::Vector2f> project(const Eigen::Vector3f& p, int width, int height) const;

private:
  static constexpr float kVerticalFov = 0.6981317f;  // 40 degrees
  Eigen::Vector3f target_ = Eigen::Vector3f(0.0f, 0.0f, 0.9f);
  float distance_ = 4.0f;
  float azimuth_ = -1.5707963f;
  float elevation_ = 0.15f;
};

}  // namespace kp::ui
