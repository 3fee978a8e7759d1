#include "skeleton/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace kp::ui {

namespace {
// Just short of straight down/up: at exactly +-90 degrees the up axis and the view direction are
// parallel and the screen's right vector is undefined.
constexpr float kMaxElevation = 1.5620696f;  // 89.5 degrees
constexpr float kRadiansPerPixel = 0.008f;
constexpr float kZoomPerStep = 0.85f;
constexpr float kMinDistance = 0.05f;
constexpr float kMaxDistance = 500.0f;
const Eigen::Vector3f kUp = Eigen::Vector3f::UnitZ();
}  // namespace

void Bounds::add(const Eigen::Vector3f& p) {
  if (!p.allFinite()) return;
  if (empty()) {
    min = max = p;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void OrbitCamera::setDistance(float distance) {
  distance_ = std::clamp(distance, kMinDistance, kMaxDistance);
}

void OrbitCamera::setAngles(float azimuth, float elevation) {
  azimuth_ = std::remainder(azimuth, 2.0f * float(M_PI));
  elevation_ = std::clamp(elevation, -kMaxElevation, kMaxElevation);
}

void OrbitCamera::setPreset(CameraPreset preset, std::optional<Eigen::Vector3f> facing) {
  // Azimuth of the direction from the target to the eye.
  float front = -0.5f * float(M_PI);  // eye on -Y
  if (facing && facing->head<2>().norm() > 1e-6f) front = std::atan2((*facing)(1), (*facing)(0));
  switch (preset) {
    case CameraPreset::Front:
      setAngles(front, 0.1f);
      break;
    // A quarter turn clockwise seen from above: from the dancer's left (from +X in world terms).
    case CameraPreset::Side:
      setAngles(front + 0.5f * float(M_PI), 0.1f);
      break;
    // From above with the front at the bottom of the screen.
    case CameraPreset::Top:
      setAngles(front, kMaxElevation);
      break;
  }
}

void OrbitCamera::orbit(float dx_px, float dy_px) {
  setAngles(azimuth_ - dx_px * kRadiansPerPixel, elevation_ + dy_px * kRadiansPerPixel);
}

void OrbitCamera::pan(float dx_px, float dy_px, int viewport_height) {
  if (viewport_height <= 0) return;
  const float metres_per_pixel =
      2.0f * distance_ * std::tan(0.5f * kVerticalFov) / float(viewport_height);
  target_ += metres_per_pixel * (-dx_px * screenRight() + dy_px * screenUp());
}

void OrbitCamera::zoom(float steps) {
  setDistance(distance_ * std::pow(kZoomPerStep, steps));
}

void OrbitCamera::frame(const Bounds& bounds, float aspect) {
  if (bounds.empty()) return;
  target_ = bounds.centre();
  const float tan_vertical = std::tan(0.5f * kVerticalFov);
  const float tan_horizontal = tan_vertical * std::max(aspect, 0.05f);
  const Eigen::Vector3f right = screenRight(), up = screenUp(), towards_eye = -viewDirection();
  // The nearest eye distance that keeps all eight corners inside the frustum (then the whole box
  // is, as it is convex): a corner at depth w towards the eye and offsets r, u across the screen
  // needs distance >= w + |r| / tan(half horizontal fov), and the same for u vertically. Tighter
  // than a bounding sphere, so a dancer fills the view.
  float distance = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3f p((corner & 1) ? bounds.max.x() : bounds.min.x(),
                            (corner & 2) ? bounds.max.y() : bounds.min.y(),
                            (corner & 4) ? bounds.max.z() : bounds.min.z());
    const Eigen::Vector3f o = p - target_;
    const float w = o.dot(towards_eye);
    distance = std::max({distance, w + std::abs(o.dot(right)) / tan_horizontal,
                         w + std::abs(o.dot(up)) / tan_vertical});
  }
  setDistance(1.08f * std::max(distance, 0.5f));  // a small margin round the edges
}

Eigen::Vector3f OrbitCamera::eye() const {
  const float c = std::cos(elevation_);
  return target_ + distance_ * Eigen::Vector3f(c * std::cos(azimuth_), c * std::sin(azimuth_),
                                               std::sin(elevation_));
}

Eigen::Vector3f OrbitCamera::viewDirection() const {
  return (target_ - eye()).normalized();
}

Eigen::Vector3f OrbitCamera::screenRight() const {
  return viewDirection().cross(kUp).normalized();
}

Eigen::Vector3f OrbitCamera::screenUp() const {
  return screenRight().cross(viewDirection());
}

Eigen::Matrix4f OrbitCamera::view() const {
  const Eigen::Vector3f f = viewDirection(), s = screenRight(), u = screenUp(), e = eye();
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4f OrbitCamera::projection(float aspect) const {
  // Near and far follow the distance so that depth precision stays where the dancer is.
  const float near_plane = 0.02f * distance_, far_plane = 50.0f * distance_ + 20.0f;
  const float f = 1.0f / std::tan(0.5f * kVerticalFov);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / std::max(aspect, 1e-3f);
  m(1, 1) = f;
  m(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  m(2, 3) = 2.0f * far_plane * near_plane / (near_plane - far_plane);
  m(3, 2) = -1.0f;
  return m;
}

std::optional<Eigen::Vector2f> OrbitCamera::project(const Eigen::Vector3f& p, int width,
                                                    int height) const {
  if (!p.allFinite() || width <= 0 || height <= 0) return std::nullopt;
  const Eigen::Vector4f clip =
      projection(float(width) / float(height)) * view() * Eigen::Vector4f(p(0), p(1), p(2), 1.0f);
  if (clip(3) <= 1e-6f) return std::nullopt;
  const float x_ndc = clip(0) / clip(3), y_ndc = clip(1) / clip(3);
  return Eigen::Vector2f(0.5f * (x_ndc + 1.0f) * float(width),
                         0.5f * (1.0f - y_ndc) * float(height));
}

}  // namespace kp::ui
