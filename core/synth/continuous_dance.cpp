#include "synth/continuous_dance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace kp::synth {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kStageRadius = 1.0;
constexpr int kLeftHand = 0, kRightHand = 1, kFeet = 2, kCom = 3;
constexpr std::array<const char*, 4> kGroupKeys = {"left_hand", "right_hand", "feet", "com"};

// Wrist positions relative to the left shoulder in the body frame (mirrored for the right).
constexpr std::array<std::array<double, 3>, 9> kReach = {{{0.10, 0.12, 0.42},
                                                          {0.40, 0.08, 0.25},
                                                          {0.48, 0.12, -0.02},
                                                          {-0.05, 0.42, 0.02},
                                                          {0.12, 0.38, 0.28},
                                                          {0.05, 0.34, -0.30},
                                                          {0.15, 0.06, -0.45},
                                                          {-0.22, 0.32, -0.12},
                                                          {0.30, 0.30, 0.10}}};

Vector2d turned(double heading, const Vector2d& v) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

Vector3d wrist_target(int side, const Vector3d& avoid, const SkeletonRig& rig,
                      RandomSource& random) {
  const Vector3d shoulder = rig.shoulder_in_body(Side(side));
  const double sgn = side == 0 ? 1.0 : -1.0;
  Vector3d w = avoid;
  for (int attempt = 0; attempt < 40; ++attempt) {
    const auto& p = kReach[std::size_t(random.integer(0, int(kReach.size()) - 1))];
    Vector3d rel(sgn * p[0], p[1], p[2]);
    for (int a = 0; a < 3; ++a) rel[a] += random.uniform(-0.06, 0.06);
    rel.y() = std::max(rel.y(), -0.14);
    const double d = rel.norm(), reach = rig.arm_reach();
    if (d > 0.85 * reach) rel *= 0.85 * reach / d;
    if (d < 0.22) rel *= 0.22 / std::max(d, 1e-6);
    w = shoulder + rel;
    if ((w - avoid).norm() >= 0.3) break;
  }
  return w;
}

Vector3d random_arc(const Vector3d& from, const Vector3d& to, double size, RandomSource& random) {
  const Vector3d d = to - from;
  Vector3d r(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  if (d.norm() < 1e-6 || size <= 0) return Vector3d::Zero();
  r -= r.dot(d) / d.squaredNorm() * d;
  if (r.norm() < 1e-6) return Vector3d::Zero();
  return r.normalized() * random.uniform(0.3 * size, size);
}

// The velocity with which a part passes point `cur` between `prev` and `next`: along the mean
// of the two strokes' directions, at `ratio` of their mean speed.
Vector3d via_velocity(const Vector3d& prev, const Vector3d& cur, const Vector3d& next,
                      double dt_prev, double dt_next, double ratio) {
  const Vector3d in = (cur - prev) / dt_prev, out = (next - cur) / dt_next;
  if (in.norm() < 1e-6 || out.norm() < 1e-6) return Vector3d::Zero();
  Vector3d d = in.normalized() + out.normalized();
  if (d.norm() < 0.3) {
    // Turning back: the part curls round through the point instead of stopping in it.
    d = in.cross(Vector3d::UnitZ());
    if (d.norm() < 1e-6 * in.norm()) d = in.cross(Vector3d::UnitX());
  }
  return d.normalized() * ratio * 0.5 * (in.norm() + out.norm());
}

struct Boundary {
  int beat = 0;
  bool stop = false;
  double hold = 0.0;
  std::array<double, 4> jitter{};
  std::array<double, 4> dip{};  // per group: speed at the boundary / mean speed
  Vector2d centre = Vector2d::Zero();
  double heading = 0.0, height = 0.9;
  Vector2d shift = Vector2d::Zero();
  std::array<Vector3d, 2> wrist{Vector3d::Zero(), Vector3d::Zero()};
};

}  // namespace

Choreography plan_continuous_dance(const std::vector<double>& beats, double duration_s,
                                   const DanceSettings& settings, const SkeletonRig& rig,
                                   RandomSource& random) {
  (void)duration_s;
  const int n = int(beats.size());
  const auto period = [&](int i) {
    if (n < 2) return 0.6;
    return i + 1 < n ? beats[std::size_t(i) + 1] - beats[std::size_t(i)]
                     : beats[std::size_t(n) - 1] - beats[std::size_t(n) - 2];
  };
  const double ankle_h = rig.ankle_height();
  const double width = 0.24;
  std::array<Vector3d, 2> neutral_wrist;
  for (int s = 0; s < 2; ++s)
    neutral_wrist[s] = rig.shoulder_in_body(Side(s)) + Vector3d(s == 0 ? 0.06 : -0.06, 0.03, -0.50);
  const auto ankle_at = [&](const Vector2d& centre, double heading, int side, double along) {
    const double sgn = side == 0 ? 1.0 : -1.0;
    const Vector2d p = centre + turned(heading, {sgn * width / 2, along});
    return Vector3d(p.x(), p.y(), ankle_h);
  };
  const auto foot_heading = [](double heading, int side) {
    return heading - (side == 0 ? 1.0 : -1.0) * 0.15;
  };

  Choreography c;
  c.pelvis = Trajectory(Vector3d(0, 0, 0.92));
  c.heading = Trajectory(Vector3d::Zero());
  for (int s = 0; s < 2; ++s) {
    c.wrist[s] = Trajectory(neutral_wrist[s]);
    c.ankle[s] = Trajectory(ankle_at(Vector2d::Zero(), 0.0, s, 0.0));
    c.foot_heading[s] = Trajectory(Vector3d(foot_heading(0.0, s), 0, 0));
  }
  const int k0 = n > 0 && beats[0] >= 1.2 * period(0) ? 0 : 1;
  if (n < k0 + 3) return c;

  // ---- boundaries: a stop at k0 and at every phrase end, dips between ----
  const int shortest = std::max(1, settings.phrase_min_beats);
  const int longest = std::max(shortest, settings.phrase_max_beats);
  const int phrase = std::max(shortest, settings.stop_every_beats);
  std::vector<Boundary> bounds(1);
  bounds[0].beat = k0;
  bounds[0].stop = true;
  for (int start = k0; start < n - 1; start += phrase) {
    const int end = start + phrase;
    int cur = start;
    while (cur < end && cur < n - 1) {
      int len = random.integer(shortest, longest);
      if (cur + len > end || end - (cur + len) < shortest) len = end - cur;
      cur = std::min(cur + len, n - 1);
      Boundary b;
      b.beat = cur;
      b.stop = cur == end;
      bounds.push_back(b);
    }
  }
  bounds.back().stop = true;
  const double max_hold = std::max(0.2, settings.hold_max_s);
  for (std::size_t j = 0; j < bounds.size(); ++j) {
    Boundary& b = bounds[j];
    b.hold = b.stop ? random.uniform(0.2, max_hold) : 0.0;
    for (double& x : b.jitter) x = random.normal(settings.jitter_s, 2.5);
    for (double& x : b.dip) x = random.uniform(settings.dip_min, settings.dip_max);
    if (j == 0) {
      b.height = 0.9;
      for (int s = 0; s < 2; ++s) b.wrist[s] = wrist_target(s, neutral_wrist[s], rig, random);
      continue;
    }
    const Boundary& a = bounds[j - 1];
    const double angle = random.uniform(-kPi, kPi);
    Vector2d move = random.uniform(0.05, 0.22) * Vector2d(std::cos(angle), std::sin(angle));
    if ((a.centre + move).norm() > kStageRadius) move = -move;
    b.centre = a.centre + move;
    b.heading = a.heading + (a.stop ? random.uniform(-kPi / 4, kPi / 4) : 0.0);
    b.shift = {random.uniform(-0.04, 0.04), random.uniform(-0.03, 0.03)};
    b.height = random.uniform(0.88, 0.91);
    for (int s = 0; s < 2; ++s) b.wrist[s] = wrist_target(s, a.wrist[s], rig, random);
  }
  const auto part_time = [&](const Boundary& b, int group) {
    return beats[std::size_t(b.beat)] + b.jitter[std::size_t(group)];
  };
  const double pickup_start = std::max(0.0, beats[std::size_t(k0)] - 1.5 * period(k0));

  // ---- pelvis (with the heading) and wrists: one stroke per primitive ----
  const auto pelvis_at = [](const Boundary& b) {
    const Vector2d p = b.centre + turned(b.heading, b.shift);
    return Vector3d(p.x(), p.y(), b.height);
  };
  c.segments.push_back({SegmentKind::Pickup, -1, k0, pickup_start, beats[std::size_t(k0)]});
  for (std::size_t j = 0; j < bounds.size(); ++j) {
    const Boundary& b = bounds[j];
    const double t1 = part_time(b, kCom) - b.hold / 2;
    const double t0 =
        j == 0 ? pickup_start : part_time(bounds[j - 1], kCom) + bounds[j - 1].hold / 2;
    Vector3d v = Vector3d::Zero();
    if (!b.stop && j + 1 < bounds.size())
      v = via_velocity(pelvis_at(bounds[j - 1]), pelvis_at(b), pelvis_at(bounds[j + 1]), t1 - t0,
                       part_time(bounds[j + 1], kCom) - t1, b.dip[kCom]);
    if (v.isZero())
      c.pelvis.move_to(t0, t1, pelvis_at(b));
    else
      c.pelvis.pass_through(t0, t1, pelvis_at(b), v);
    c.heading.move_to(t0, std::max(t1, t0 + 1e-3), Vector3d(b.heading, 0, 0));
    if (j > 0)
      c.segments.push_back({SegmentKind::Step, bounds[j - 1].beat, b.beat,
                            beats[std::size_t(bounds[j - 1].beat)], beats[std::size_t(b.beat)]});
  }
  for (int s = 0; s < 2; ++s) {
    const Vector3d shoulder = rig.shoulder_in_body(Side(s));
    const double reach = rig.arm_reach();
    for (std::size_t j = 0; j < bounds.size(); ++j) {
      const Boundary& b = bounds[j];
      const double t1 = part_time(b, s) - b.hold / 2;
      const double t0 =
          j == 0 ? pickup_start : part_time(bounds[j - 1], s) + bounds[j - 1].hold / 2;
      Vector3d v = Vector3d::Zero();
      if (!b.stop && j + 1 < bounds.size())
        v = via_velocity(bounds[j - 1].wrist[s], b.wrist[s], bounds[j + 1].wrist[s], t1 - t0,
                         part_time(bounds[j + 1], s) - t1, b.dip[std::size_t(s)]);
      Vector3d arc = random_arc(c.wrist[s].end(), b.wrist[s], 0.1, random);
      // Shrink the swing and the passing speed until the whole path stays within reach.
      for (int attempt = 0; attempt < 8; ++attempt) {
        const Stroke trial{t0, t1, c.wrist[s].end(), b.wrist[s], arc, c.wrist[s].end_velocity(), v};
        bool inside = true;
        for (double u = 0.05; u < 1.0 && inside; u += 0.05)
          inside = (trial.at(t0 + u * (t1 - t0)) - shoulder).norm() < 0.93 * reach;
        if (inside) break;
        arc *= 0.5;
        v *= 0.7;
      }
      if (v.isZero())
        c.wrist[s].move_to(t0, t1, b.wrist[s], arc);
      else
        c.wrist[s].pass_through(t0, t1, b.wrist[s], v, arc);
    }
  }

  // ---- feet: a step lands on every beat, the feet taking turns; both rest at a stop ----
  std::vector<int> stop_of(std::size_t(n), -1);  // boundary index of a stop on that beat
  std::vector<int> bound_of(std::size_t(n), -1);
  for (std::size_t j = 0; j < bounds.size(); ++j) {
    bound_of[std::size_t(bounds[j].beat)] = int(j);
    if (bounds[j].stop) stop_of[std::size_t(bounds[j].beat)] = int(j);
  }
  // The stance at each beat: linear between the boundaries around it.
  const auto stance_at = [&](int beat, Vector2d& centre, double& heading) {
    std::size_t j = 1;
    while (j < bounds.size() && bounds[j].beat < beat) ++j;
    if (j >= bounds.size()) {
      centre = bounds.back().centre, heading = bounds.back().heading;
      return;
    }
    const Boundary& a = bounds[j - 1];
    const Boundary& b = bounds[j];
    const double u = double(beat - a.beat) / double(std::max(1, b.beat - a.beat));
    centre = a.centre + u * (b.centre - a.centre);
    heading = a.heading + u * (b.heading - a.heading);
  };
  const int last = bounds.back().beat;
  int foot = random.integer(0, 1);
  for (int m = k0 + 1; m <= last; ++m) {
    const int prev = m - 1;
    double lift = beats[std::size_t(prev)] + 0.3 * period(prev);
    if (stop_of[std::size_t(prev)] >= 0)
      lift = std::max(lift, part_time(bounds[std::size_t(stop_of[std::size_t(prev)])], kFeet) +
                                bounds[std::size_t(stop_of[std::size_t(prev)])].hold / 2 + 0.05);
    double land = beats[std::size_t(m)] + random.normal(settings.jitter_s, 2.5);
    if (bound_of[std::size_t(m)] >= 0) {
      const Boundary& b = bounds[std::size_t(bound_of[std::size_t(m)])];
      land = part_time(b, kFeet) - b.hold / 2;
    }
    if (land < lift + 0.1) continue;
    Vector2d centre;
    double heading = 0.0;
    stance_at(m, centre, heading);
    const double along = (m % 2 == 0 ? 1.0 : -1.0) * random.uniform(0.03, 0.07);
    c.ankle[foot].move_to(lift, land, ankle_at(centre, heading, foot, along),
                          Vector3d(0, 0, random.uniform(0.04, 0.07)));
    c.foot_heading[foot].move_to(lift, land, Vector3d(foot_heading(heading, foot), 0, 0));
    foot = 1 - foot;
  }

  // ---- the bounce: down on every beat, up between; none over a stop ----
  c.bounce = Trajectory(Vector3d::Zero());
  for (int m = k0 + 1; m < last; ++m) {
    if (stop_of[std::size_t(m)] >= 0) continue;
    double down = 0.5 * (beats[std::size_t(m) - 1] + beats[std::size_t(m)]);
    double up = 0.5 * (beats[std::size_t(m)] + beats[std::size_t(m) + 1]);
    if (const int j = stop_of[std::size_t(m) - 1]; j >= 0)
      down =
          std::max(down, part_time(bounds[std::size_t(j)], kCom) + bounds[std::size_t(j)].hold / 2);
    if (const int j = stop_of[std::size_t(m) + 1]; j >= 0)
      up = std::min(up, part_time(bounds[std::size_t(j)], kCom) - bounds[std::size_t(j)].hold / 2);
    const double t = beats[std::size_t(m)];
    if (!(down < t - 0.02 && up > t + 0.02)) continue;
    const double depth = settings.bounce_m * random.uniform(0.8, 1.2);
    c.bounce.move_to(
        std::max(down, c.bounce.strokes().empty() ? down : c.bounce.strokes().back().t1), t,
        Vector3d(0, 0, -depth));
    c.bounce.move_to(t, up, Vector3d::Zero());
  }

  // ---- the truth ----
  for (const Boundary& b : bounds) {
    TruthKeyPose t;
    t.time_s = beats[std::size_t(b.beat)];
    t.beat_index = b.beat;
    t.hold_s = b.hold;
    for (int g = 0; g < 4; ++g) {
      t.parts.push_back(kGroupKeys[std::size_t(g)]);
      t.part_times_s.push_back(part_time(b, g));
    }
    c.key_poses.push_back(std::move(t));
  }
  return c;
}

}  // namespace kp::synth
