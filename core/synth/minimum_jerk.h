#pragma once
// Minimum-jerk strokes (Flash & Hogan 1985, "The coordination of arm movements", J. Neurosci.
// 5(7)): a point-to-point movement that minimises the integrated squared jerk follows
// x(s) = x0 + (x1 - x0)(10 s^3 - 15 s^4 + 6 s^5), s = (t - t0) / (t1 - t0): a straight path with a
// bell-shaped speed that is zero, with zero acceleration, at both ends. A stroke may add a
// curved excursion `arc * 64 s^3 (1 - s)^3`, which also starts and ends with zero velocity and
// acceleration, so swings curve without creating extra stops at their ends. A stroke through a
// via point (a sloppy arm that passes its key pose without stopping) ends with a velocity: the
// quintic then also matches the end velocities, still with zero acceleration (the quintic Hermite
// basis, the form of Flash & Hogan's via-point solution).
#include <algorithm>
#include <vector>

#include <Eigen/Core>

namespace kp::synth {

inline double minimum_jerk_shape(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}
inline double minimum_jerk_rate(double s) {  // d shape / ds
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return 30.0 * s * s * (1.0 - s) * (1.0 - s);
}
inline double arc_shape(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  const double u = s * (1.0 - s);
  return 64.0 * u * u * u;
}
inline double arc_rate(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  const double u = s * (1.0 - s);
  return 192.0 * u * u * (1.0 - 2.0 * s);
}

// Quintic Hermite basis for a unit start velocity (h1) and a unit end velocity (h4), both with
// zero acceleration at the ends; and their derivatives.
inline double start_velocity_shape(double s) {
  return s * (1.0 + s * s * (-6.0 + s * (8.0 - 3.0 * s)));
}
inline double start_velocity_rate(double s) {
  return 1.0 + s * s * (-18.0 + s * (32.0 - 15.0 * s));
}
inline double end_velocity_shape(double s) {
  return s * s * s * (-4.0 + s * (7.0 - 3.0 * s));
}
inline double end_velocity_rate(double s) {
  return s * s * (-12.0 + s * (28.0 - 15.0 * s));
}

struct Stroke {
  double t0 = 0.0, t1 = 0.0;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  Eigen::Vector3d arc = Eigen::Vector3d::Zero();  // excursion at mid-stroke
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();   // velocity at t0 (m/s; zero for a stop)
  Eigen::Vector3d v1 = Eigen::Vector3d::Zero();   // velocity at t1

  Eigen::Vector3d at(double t) const {
    const double T = t1 - t0, s = std::clamp((t - t0) / T, 0.0, 1.0);
    return from + (to - from) * minimum_jerk_shape(s) + arc * arc_shape(s) +
           T * (v0 * start_velocity_shape(s) + v1 * end_velocity_shape(s));
  }
  Eigen::Vector3d velocity(double t) const {
    const double T = t1 - t0, s = (t - t0) / T;
    if (s < 0.0 || s > 1.0) return Eigen::Vector3d::Zero();
    return ((to - from) * minimum_jerk_rate(s) + arc * arc_rate(s)) / T +
           v0 * start_velocity_rate(s) + v1 * end_velocity_rate(s);
  }
};

// A chain of strokes with holds between them: each stroke starts where the previous one ended.
class Trajectory {
public:
  explicit Trajectory(Eigen::Vector3d start = Eigen::Vector3d::Zero()) : start_(start) {}

  // Appends a stroke from the current end point to `to` over [t0, t1]; t0 must not precede the
  // previous stroke's end, and t1 > t0.
  void move_to(double t0, double t1, const Eigen::Vector3d& to,
               const Eigen::Vector3d& arc = Eigen::Vector3d::Zero()) {
    strokes_.push_back({t0, t1, end(), to, arc, end_velocity(), Eigen::Vector3d::Zero()});
  }
  // Like move_to, but arriving at `to` with `velocity` (a via point): the next stroke must start
  // at t1 and carries that velocity on.
  void pass_through(double t0, double t1, const Eigen::Vector3d& to,
                    const Eigen::Vector3d& velocity,
                    const Eigen::Vector3d& arc = Eigen::Vector3d::Zero()) {
    strokes_.push_back({t0, t1, end(), to, arc, end_velocity(), velocity});
  }
  Eigen::Vector3d end_velocity() const {
    return strokes_.empty() ? Eigen::Vector3d::Zero() : strokes_.back().v1;
  }
  Eigen::Vector3d end() const { return strokes_.empty() ? start_ : strokes_.back().to; }
  const std::vector<Stroke>& strokes() const { return strokes_; }

  Eigen::Vector3d at(double t) const {
    const Stroke* s = find(t);
    if (!s) return strokes_.empty() || t < strokes_.front().t0 ? start_ : end();
    return t >= s->t1 ? s->to : s->at(t);
  }
  Eigen::Vector3d velocity(double t) const {
    const Stroke* s = find(t);
    return s && t < s->t1 ? s->velocity(t) : Eigen::Vector3d::Zero();
  }
  // True when no stroke is under way at t (before, between or after the strokes).
  bool still_at(double t) const {
    const Stroke* s = find(t);
    return !s || ((t <= s->t0 && s->v0.isZero()) || (t >= s->t1 && s->v1.isZero()));
  }

private:
  // The last stroke starting at or before t, or null.
  const Stroke* find(double t) const {
    auto it = std::upper_bound(strokes_.begin(), strokes_.end(), t,
                               [](double v, const Stroke& s) { return v < s.t0; });
    return it == strokes_.begin() ? nullptr : &*(it - 1);
  }
  Eigen::Vector3d start_;
  std::vector<Stroke> strokes_;
};

}  // namespace kp::synth
