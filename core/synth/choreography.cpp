#include "synth/choreography.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "synth/stance.h"

namespace kp::synth {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kStageRadius = 1.2;  // the dancer stays within this distance of the origin (m)
constexpr int kLeftHand = 0, kRightHand = 1, kFeet = 2, kCom = 3;
constexpr std::array<const char*, 4> kGroupKeys = {"left_hand", "right_hand", "feet", "com"};

// Wrist targets of dance poses, relative to the LEFT shoulder in the body frame (mirrored for
// the right hand): overhead, high and level to the side, in front of the chest, high in front,
// low in front, at the hip, across the body.
constexpr std::array<std::array<double, 3>, 8> kArmPoses = {{{0.12, 0.10, 0.45},
                                                             {0.42, 0.05, 0.28},
                                                             {0.50, 0.10, 0.00},
                                                             {-0.10, 0.40, -0.05},
                                                             {0.08, 0.36, 0.30},
                                                             {0.00, 0.32, -0.33},
                                                             {0.10, 0.04, -0.46},
                                                             {-0.28, 0.30, -0.10}}};
// Walking arms: one reaches forward, the other back (the paper's walking case).
constexpr std::array<double, 3> kArmForward = {0.05, 0.36, -0.24};
constexpr std::array<double, 3> kArmBack = {0.08, -0.12, -0.46};

Vector3d limited_wrist(const SkeletonRig& rig, int side, Vector3d rel) {
  rel.y() = std::max(rel.y(), -0.14);  // behind the body the elbow pole degenerates
  const double d = rel.norm(), reach = rig.arm_reach();
  if (d > 0.88 * reach) rel *= 0.88 * reach / d;
  if (d < 0.22) rel *= 0.22 / std::max(d, 1e-6);
  return rig.shoulder_in_body(Side(side)) + rel;
}

Vector3d arm_pose(const std::array<double, 3>& p, int side, double spread, const SkeletonRig& rig,
                  RandomSource& random) {
  const double sgn = side == 0 ? 1.0 : -1.0;
  Vector3d rel(sgn * p[0], p[1], p[2]);
  for (int a = 0; a < 3; ++a) rel[a] += random.uniform(-spread, spread);
  return limited_wrist(rig, side, rel);
}

Vector3d random_wrist(int side, const Vector3d& avoid, const SkeletonRig& rig,
                      RandomSource& random) {
  Vector3d w;
  for (int attempt = 0; attempt < 40; ++attempt) {
    w = arm_pose(kArmPoses[std::size_t(random.integer(0, int(kArmPoses.size()) - 1))], side, 0.06,
                 rig, random);
    if ((w - avoid).norm() >= 0.32) break;  // a clear movement between two stops
  }
  return w;
}

// A swing: the path bows out sideways by up to `size` metres, perpendicular to the stroke.
Vector3d random_arc(const Vector3d& from, const Vector3d& to, double size, RandomSource& random) {
  const Vector3d d = to - from;
  if (d.norm() < 1e-6 || size <= 0) return Vector3d::Zero();
  Vector3d r(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  r -= r.dot(d) / d.squaredNorm() * d;
  if (r.norm() < 1e-6) return Vector3d::Zero();
  return r.normalized() * random.uniform(0.0, size);
}

struct Anchor {  // a stop of one part: centred at time t, held for `hold`, at `where`
  double t = 0.0, hold = 0.0;
  Vector3d where = Vector3d::Zero();
  Vector3d velocity = Vector3d::Zero();  // non-zero: a via point the hand passes without stopping
};

// Appends a wrist stroke, shrinking its swing (and its via velocity) until the whole path stays
// within the arm's reach: a clamped target would bend the path and put kinks in the speed.
void add_wrist_stroke(Trajectory& trajectory, double t0, double t1, const Vector3d& to,
                      Vector3d arc, Vector3d velocity, const Vector3d& shoulder, double reach) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const Stroke trial{t0, t1, trajectory.end(), to, arc, trajectory.end_velocity(), velocity};
    bool inside = true;
    for (double u = 0.05; u < 1.0 && inside; u += 0.05)
      inside = (trial.at(t0 + u * (t1 - t0)) - shoulder).norm() < 0.93 * reach;
    if (inside) break;
    arc *= 0.5;
    velocity *= 0.7;
  }
  if (velocity.isZero())
    trajectory.move_to(t0, t1, to, arc);
  else
    trajectory.pass_through(t0, t1, to, velocity, arc);
}

// The speed a sloppy hand keeps through its via point, reduced until both the stroke into it
// and the stroke out of it (to the next stop) stay within reach.
Vector3d fitted_via_velocity(const Stroke& in, const Stroke& out, const Vector3d& shoulder,
                             double reach) {
  Stroke a = in, b = out;
  for (int attempt = 0; attempt < 10; ++attempt) {
    bool inside = true;
    for (double u = 0.05; u < 1.0 && inside; u += 0.05)
      inside = (a.at(a.t0 + u * (a.t1 - a.t0)) - shoulder).norm() < 0.93 * reach &&
               (b.at(b.t0 + u * (b.t1 - b.t0)) - shoulder).norm() < 0.93 * reach;
    if (inside) return a.v1;
    a.v1 *= 0.75;
    b.v0 = a.v1;
  }
  return Vector3d::Zero();
}

struct KeySpec {
  int beat = 0;
  Stance stance;
  std::array<Vector3d, 2> wrist;
  double hold = 0.0;
  std::array<double, 4> jitter{};  // per group
  int sloppy = -1;                 // hand that keeps moving, or -1
};

}  // namespace

const char* segment_kind_key(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::Pickup:
      return "pickup";
    case SegmentKind::Arms:
      return "arms";
    case SegmentKind::Step:
      return "step";
    case SegmentKind::Walk:
      return "walk";
  }
  return "arms";
}

RigPose Choreography::pose_at(double t) const {
  RigPose p;
  p.pelvis = pelvis.at(t);
  if (!bounce.strokes().empty()) p.pelvis += bounce.at(t);
  p.heading = heading.at(t).x();
  for (int s = 0; s < 2; ++s) {
    p.wrist[s] = wrist[s].at(t);
    p.ankle[s] = ankle[s].at(t);
    p.foot_heading[s] = foot_heading[s].at(t).x();
  }
  return p;
}

Choreography plan_choreography(const std::vector<double>& beats, double duration_s,
                               const DanceSettings& settings, const SkeletonRig& rig,
                               RandomSource& random) {
  const int n = int(beats.size());
  const auto period = [&](int i) {
    if (n < 2) return 0.6;
    return i + 1 < n ? beats[i + 1] - beats[i] : beats[n - 1] - beats[n - 2];
  };
  const double ankle_h = rig.ankle_height();
  Stance neutral;
  neutral.height = 0.92;
  std::array<Vector3d, 2> neutral_wrist;
  for (int s = 0; s < 2; ++s)
    neutral_wrist[s] = rig.shoulder_in_body(Side(s)) + Vector3d(s == 0 ? 0.06 : -0.06, 0.03, -0.50);

  Choreography c;
  c.pelvis = Trajectory(pelvis_of(neutral));
  c.heading = Trajectory(Vector3d(neutral.heading, 0, 0));
  for (int s = 0; s < 2; ++s) {
    c.wrist[s] = Trajectory(neutral_wrist[s]);
    c.ankle[s] = Trajectory(ankle_of(neutral, s, ankle_h));
    c.foot_heading[s] = Trajectory(Vector3d(foot_heading_of(neutral, s), 0, 0));
  }
  // The first key pose needs a beat and a half of preparation; with no intro it is beat 1.
  const int k0 = n > 0 && beats[0] >= 1.2 * period(0) ? 0 : 1;
  if (n < k0 + 1) return c;

  // ---- the segments: walks (4 beats, a decoy in the middle) among arm and step phrases ----
  const int total = (n - 1) - k0;
  int walks = settings.decoys >= 0 ? settings.decoys : int(duration_s / 15.0);
  walks = std::clamp(walks, 0, total / 6);
  std::vector<std::pair<SegmentKind, int>> plan;
  const int shortest = settings.phrase_min_beats, longest = settings.phrase_max_beats;
  for (int rest = total - 4 * walks; rest > 0;) {
    int len = rest <= longest ? rest : random.integer(shortest, longest);
    if (rest - len > 0 && rest - len < shortest)
      len = rest - shortest >= shortest ? rest - shortest : rest;
    plan.push_back({len == 1 || random.chance(0.45) ? SegmentKind::Arms : SegmentKind::Step, len});
    rest -= len;
  }
  for (int w = 0; w < walks; ++w)
    plan.insert(plan.begin() + random.integer(0, int(plan.size())), {SegmentKind::Walk, 4});

  // ---- key poses: where every part is at each one ----
  std::vector<KeySpec> keys(plan.size() + 1);
  keys[0].beat = k0;
  keys[0].stance = neutral;
  keys[0].stance.height = random.uniform(0.87, 0.91);
  for (int s = 0; s < 2; ++s) keys[0].wrist[s] = random_wrist(s, neutral_wrist[s], rig, random);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const SegmentKind kind = plan[i].first;
    keys[i + 1].beat = keys[i].beat + plan[i].second;
    Stance next = keys[i].stance;
    if (kind == SegmentKind::Arms) {  // weight shift and knee bend; the feet stay
      next.shift.x() = (next.shift.x() > 0 ? -1.0 : 1.0) * random.uniform(0.02, 0.05);
      next.shift.y() = random.uniform(-0.02, 0.02);
      next.height = random.uniform(0.87, 0.91);
    } else if (kind == SegmentKind::Step) {
      const double angle = random.uniform(-kPi, kPi);
      Vector2d move = random.uniform(0.12, 0.30) * Vector2d(std::cos(angle), std::sin(angle));
      if ((next.centre + move).norm() > kStageRadius) move = -move;
      next.centre += move;
      if (random.chance(0.4)) next.heading += random.uniform(-kPi / 3, kPi / 3);
      next.width = random.uniform(0.18, 0.30);
      next.stagger = random.uniform(-0.14, 0.14);
      next.shift = {random.uniform(-0.04, 0.04), random.uniform(-0.02, 0.02)};
      next.height = random.uniform(0.87, 0.91);
    } else {  // walk forwards (or back, to stay on the stage), the pelvis low and centred
      // The stride is bounded by the leg's reach: at the decoy each ankle is half a walk plus
      // half the stagger from its hip, and the hips are 0.72 m above the ankles.
      Stance& from = keys[i].stance;
      from.shift = Vector2d::Zero();
      from.height = 0.87;
      next = from;
      Vector2d move = random.uniform(0.35, 0.50) * turned(from.heading, {0.0, 1.0});
      if ((next.centre + move).norm() > kStageRadius) move = -move;
      next.centre += move;
    }
    keys[i + 1].stance = next;
    for (int s = 0; s < 2; ++s)
      keys[i + 1].wrist[s] = random_wrist(s, keys[i].wrist[s], rig, random);
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    KeySpec& k = keys[i];
    k.hold = random.uniform(0.0, settings.hold_max_s);
    for (double& j : k.jitter) j = random.normal(settings.jitter_s, 2.5);
    const bool inner = i > 0 && i + 1 < keys.size();
    if (inner && random.chance(settings.sloppy_probability)) {
      k.sloppy = random.integer(0, 1);
      if (keys[i - 1].sloppy == k.sloppy) k.sloppy = 1 - k.sloppy;  // never two in a row
    }
  }

  // ---- trajectories ----
  const double pickup_start = std::max(0.0, beats[k0] - 1.5 * period(k0));
  const auto stop_time = [&](const KeySpec& k, int group) {
    return beats[k.beat] + k.jitter[group];
  };
  // Pelvis and heading: a stop at every key pose.
  c.segments.push_back({SegmentKind::Pickup, -1, k0, pickup_start, beats[k0]});
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const KeySpec& k = keys[i];
    const double t1 = stop_time(k, kCom) - k.hold / 2;
    const double t0 = i == 0 ? pickup_start : stop_time(keys[i - 1], kCom) + keys[i - 1].hold / 2;
    const bool arms = i > 0 && plan[i - 1].first == SegmentKind::Arms;
    const Vector3d dip(0, 0, arms ? -random.uniform(0.0, 0.03) : 0.0);
    c.pelvis.move_to(t0, t1, pelvis_of(k.stance), dip);
    c.heading.move_to(t0, t1, Vector3d(k.stance.heading, 0, 0));
    if (i > 0)
      c.segments.push_back(
          {plan[i - 1].first, keys[i - 1].beat, k.beat, beats[keys[i - 1].beat], beats[k.beat]});
  }
  // Hands: stops at key poses (unless sloppy) and at decoys; off-beat pauses in between.
  std::array<std::vector<Anchor>, 2> anchors;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    for (int s = 0; s < 2; ++s) {
      if (keys[i].sloppy != s) {
        anchors[s].push_back({stop_time(keys[i], s), keys[i].hold, keys[i].wrist[s]});
        continue;
      }
      // The sloppy hand sweeps through its pose at the beat, on its way to the next one.
      Vector3d along = keys[i + 1].wrist[s] - keys[i - 1].wrist[s];
      if (along.norm() < 0.1)
        along = random_arc(keys[i].wrist[s], keys[i].wrist[s] + Vector3d(0, 0, 1), 1.0, random);
      if (along.norm() < 1e-6) along = Vector3d(0, 1, 0);
      // Never straight outwards from the shoulder: the arm could not follow.
      const Vector3d radial = (keys[i].wrist[s] - rig.shoulder_in_body(Side(s))).normalized();
      along -= std::max(0.0, along.dot(radial)) * radial;
      if (along.norm() < 1e-6) along = radial.cross(Vector3d::UnitZ());
      if (along.norm() < 1e-6) along = Vector3d::UnitX();
      anchors[s].push_back({beats[keys[i].beat], 0.0, keys[i].wrist[s],
                            along.normalized() * random.uniform(0.45, 0.7)});
    }
    if (i + 1 < keys.size() && plan[i].first == SegmentKind::Walk) {
      const int beat = keys[i].beat + 2;
      const int forward = random.integer(0, 1);
      const double hold = random.uniform(0.0, settings.hold_max_s);
      for (int s = 0; s < 2; ++s)
        anchors[s].push_back(
            {beats[beat] + random.normal(settings.jitter_s, 2.5), hold,
             arm_pose(s == forward ? kArmForward : kArmBack, s, 0.04, rig, random)});
      c.decoys.push_back({beats[beat], beat, {"left_hand", "right_hand", "feet"}});
    }
  }
  const auto walk_at = [&](double t) {
    for (const DanceSegment& seg : c.segments)
      if (seg.kind == SegmentKind::Walk && t >= seg.start_s - 0.2 && t <= seg.end_s + 0.2)
        return true;
    return false;
  };
  for (int s = 0; s < 2; ++s) {
    double t0 = pickup_start;
    const Vector3d shoulder = rig.shoulder_in_body(Side(s));
    const auto stroke = [&](double from_t, double to_t, const Vector3d& to, const Vector3d& arc,
                            const Vector3d& velocity) {
      add_wrist_stroke(c.wrist[s], from_t, to_t, to, arc, velocity, shoulder, rig.arm_reach());
    };
    for (std::size_t ai = 0; ai < anchors[s].size(); ++ai) {
      Anchor a = anchors[s][ai];
      const double t1 = a.t - a.hold / 2;
      const Vector3d from = c.wrist[s].end();
      if (!a.velocity.isZero() && ai + 1 < anchors[s].size()) {
        // Of the planned sweep and a few other directions, the one the arm can keep fastest.
        const Anchor& next = anchors[s][ai + 1];
        const double speed = a.velocity.norm();
        const Vector3d radial = (a.where - shoulder).normalized();
        const Vector3d d0 = a.velocity / speed;
        Vector3d d1 = radial.cross(d0);
        if (d1.norm() < 1e-6) d1 = radial.cross(Vector3d::UnitZ());
        if (d1.norm() < 1e-6) d1 = Vector3d::UnitX();
        d1.normalize();
        Vector3d best = Vector3d::Zero();
        for (const Vector3d& d : {d0, Vector3d(-d0), d1, Vector3d(-d1)}) {
          const Vector3d v = fitted_via_velocity(
              {t0, t1, from, a.where, Vector3d::Zero(), c.wrist[s].end_velocity(), d * speed},
              {a.t, next.t - next.hold / 2, a.where, next.where, Vector3d::Zero(), d * speed,
               Vector3d::Zero()},
              shoulder, rig.arm_reach());
          if (v.norm() > best.norm() + 1e-9) best = v;
        }
        a.velocity = best;
      }
      const bool via = !a.velocity.isZero() || !c.wrist[s].end_velocity().isZero();
      // One hand may pause for an instant on the half beat: a speed minimum off the beat.
      std::vector<double> half_beats;
      for (int b = 0; b + 1 < n; ++b) {
        const double h = 0.5 * (beats[b] + beats[b + 1]);
        if (h > t0 + 0.4 * period(b) && h < t1 - 0.4 * period(b)) half_beats.push_back(h);
      }
      const bool pause = t0 > pickup_start && !via && !half_beats.empty() && !walk_at(t0) &&
                         !walk_at(t1) && random.chance(settings.pause_probability / 2);
      if (pause) {
        const double tp = half_beats[std::size_t(random.integer(0, int(half_beats.size()) - 1))];
        Vector3d mid = from + (a.where - from) * random.uniform(0.35, 0.65);
        mid += Vector3d(random.uniform(-0.08, 0.08), random.uniform(-0.08, 0.08),
                        random.uniform(-0.08, 0.08));
        stroke(t0, tp, mid, random_arc(from, mid, 0.06, random), Vector3d::Zero());
        stroke(tp, t1, a.where, random_arc(mid, a.where, 0.06, random), Vector3d::Zero());
      } else {
        stroke(t0, t1, a.where, random_arc(from, a.where, via ? 0.05 : 0.12, random), a.velocity);
      }
      t0 = a.t + a.hold / 2;
    }
  }
  // Feet: steps (one or both feet) and walks; nothing in arm phrases.
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    const SegmentKind kind = plan[i].first;
    if (kind == SegmentKind::Arms) continue;
    const KeySpec& a = keys[i];
    const KeySpec& b = keys[i + 1];
    const double t0 = stop_time(a, kFeet) + a.hold / 2;
    const double t1 = stop_time(b, kFeet) - b.hold / 2;
    const auto step = [&](int side, double from_t, double to_t) {
      c.ankle[side].move_to(from_t, to_t, ankle_of(b.stance, side, ankle_h),
                            Vector3d(0, 0, random.uniform(0.04, 0.08)));
      c.foot_heading[side].move_to(from_t, to_t, Vector3d(foot_heading_of(b.stance, side), 0, 0));
    };
    const int first = random.integer(0, 1);
    if (kind == SegmentKind::Walk) {
      const double decoy = beats[a.beat + 2];
      step(first, t0, decoy - random.uniform(0.0, 0.04));
      step(1 - first, decoy + random.uniform(0.02, 0.06), t1);
      continue;
    }
    const double land = plan[i].second >= 2 ? beats[a.beat + plan[i].second / 2] : 0.5 * (t0 + t1);
    const bool both =
        (ankle_of(a.stance, 1 - first, ankle_h) - ankle_of(b.stance, 1 - first, ankle_h)).norm() >
        0.02;
    if (both) {
      step(first, t0, land);
      step(1 - first, land + random.uniform(0.05, 0.12), t1);
    } else {
      step(first, t0, t1);
    }
  }

  // ---- the truth ----
  for (const KeySpec& k : keys) {
    TruthKeyPose t;
    t.time_s = beats[k.beat];
    t.beat_index = k.beat;
    t.hold_s = k.hold;
    for (int g = 0; g < 4; ++g) {
      if (g == k.sloppy) {
        t.sloppy_part = kGroupKeys[g];
        continue;
      }
      double at = stop_time(k, g);
      if (g == kFeet && c.ankle[0].still_at(at - 0.3) && c.ankle[1].still_at(at - 0.3) &&
          c.ankle[0].still_at(at + 0.3) && c.ankle[1].still_at(at + 0.3))
        at = t.time_s;  // the feet stay planted through this key pose
      t.parts.push_back(kGroupKeys[g]);
      t.part_times_s.push_back(at);
    }
    c.key_poses.push_back(std::move(t));
  }
  return c;
}

}  // namespace kp::synth
