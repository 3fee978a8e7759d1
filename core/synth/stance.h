#pragma once
// Where a synthetic dancer's feet and pelvis are at a key pose, and the world positions that
// follow from it (shared by the choreography planners in synth/choreography.cpp and
// synth/phrase_choreography.cpp). World: metres, Z-up, heading 0 facing +y with left = +x.
#include <cmath>

#include <Eigen/Core>

namespace kp::synth {

struct Stance {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // between the ankles, world
  double heading = 0.0;
  double width = 0.22;                              // between the ankles (m)
  double stagger = 0.0;                             // left ankle ahead of the right by this (m)
  double toe_out = 0.15;                            // rad
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();  // pelvis relative to the centre, body frame
  double height = 0.90;                             // Hips joint above the floor
};

inline Eigen::Vector2d turned(double heading, const Eigen::Vector2d& v) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

inline Eigen::Vector3d ankle_of(const Stance& st, int side, double ankle_height) {
  const double sgn = side == 0 ? 1.0 : -1.0;
  const Eigen::Vector2d p =
      st.centre + turned(st.heading, {sgn * st.width / 2, sgn * st.stagger / 2});
  return {p.x(), p.y(), ankle_height};
}
inline double foot_heading_of(const Stance& st, int side) {
  return st.heading - (side == 0 ? 1.0 : -1.0) * st.toe_out;  // toes turn outwards
}
inline Eigen::Vector3d pelvis_of(const Stance& st) {
  const Eigen::Vector2d p = st.centre + turned(st.heading, st.shift);
  return {p.x(), p.y(), st.height};
}

}  // namespace kp::synth
