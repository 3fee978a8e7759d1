#include "synth/second_dancer.h"

#include <algorithm>

namespace kp::synth {
namespace {

using Eigen::Vector3d;

// Rebuilds a trajectory with every point mapped by `point` and every vector (swing, velocity)
// by `vector`: both maps are affine/linear, so the strokes stay minimum-jerk strokes.
template <class Point, class Linear>
Trajectory mapped(const Trajectory& t, Point point, Linear vector) {
  const std::vector<Stroke>& strokes = t.strokes();
  Trajectory out(point(t.at(strokes.empty() ? 0.0 : strokes.front().t0 - 1.0)));
  for (const Stroke& s : strokes) {
    if (s.v1.isZero())
      out.move_to(s.t0, s.t1, point(s.to), vector(s.arc));
    else
      out.pass_through(s.t0, s.t1, point(s.to), vector(s.v1), vector(s.arc));
  }
  return out;
}

}  // namespace

Choreography retarget_choreography(const Choreography& dance, const SkeletonRig& from,
                                   const SkeletonRig& to) {
  Choreography c = dance;
  const double legs = to.proportions().legs / from.proportions().legs;
  const double arms = to.proportions().arms / from.proportions().arms;
  const auto world = [legs](const Vector3d& p) -> Vector3d { return p * legs; };
  c.pelvis = mapped(dance.pelvis, world, world);
  for (int s = 0; s < 2; ++s) {
    c.ankle[s] = mapped(dance.ankle[s], world, world);
    const Vector3d a = from.shoulder_in_body(Side(s)), b = to.shoulder_in_body(Side(s));
    c.wrist[s] = mapped(
        dance.wrist[s], [&](const Vector3d& p) -> Vector3d { return b + (p - a) * arms; },
        [arms](const Vector3d& v) -> Vector3d { return v * arms; });
  }
  return c;
}

DancerClock::DancerClock(const std::vector<double>& key_pose_times_s,
                         const std::vector<double>& errors_s, const std::vector<double>& beats_s) {
  const auto period_at = [&](double t) {
    if (beats_s.size() < 2) return 0.6;
    auto it = std::upper_bound(beats_s.begin(), beats_s.end(), t);
    std::size_t i =
        std::size_t(std::clamp<long>(long(it - beats_s.begin()) - 1, 0, long(beats_s.size()) - 2));
    return beats_s[i + 1] - beats_s[i];
  };
  for (std::size_t k = 0; k < key_pose_times_s.size() && k < errors_s.size(); ++k) {
    const double t = key_pose_times_s[k], e = errors_s[k], w = 0.25 * period_at(t);
    for (double c : {t - w, t + w}) {
      if (!own_.empty() && (c + e <= own_.back() || c <= choreography_.back())) continue;
      own_.push_back(c + e);
      choreography_.push_back(c);
    }
  }
}

double DancerClock::choreography_time(double t) const {
  if (own_.empty()) return t;
  if (t <= own_.front()) return t - (own_.front() - choreography_.front());
  if (t >= own_.back()) return t - (own_.back() - choreography_.back());
  const std::size_t i = std::size_t(std::upper_bound(own_.begin(), own_.end(), t) - own_.begin());
  const double u = (t - own_[i - 1]) / (own_[i] - own_[i - 1]);
  return choreography_[i - 1] + u * (choreography_[i] - choreography_[i - 1]);
}

std::vector<double> key_pose_timing_errors(std::size_t key_poses,
                                           const SecondDancerSettings& settings,
                                           RandomSource& random) {
  std::vector<double> errors;
  for (std::size_t k = 0; k < key_poses; ++k)
    errors.push_back(random.normal(settings.timing_error_s, 2.0));
  return errors;
}

}  // namespace kp::synth
