#include "synth/phrase_choreography.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "synth/stance.h"

namespace kp::synth {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kStageRadius = 1.5;  // a phrase that would leave this circle is danced mirrored
constexpr int kFeet = 2, kCom = 3;
constexpr std::array<const char*, 4> kGroupKeys = {"left_hand", "right_hand", "feet", "com"};
// Movements of different classes differ by at least this much (metres, summed over the start and
// end wrist positions of both hands), and so does a movement from its own mirror image.
constexpr double kDistinctWrists = 0.45;

// The phrase dancer's vocabulary of arm poses: wrist targets relative to the LEFT shoulder in the
// body frame (x left, y forward, z up; mirrored for the right hand).
constexpr std::array<std::array<double, 3>, 9> kPoses = {{{0.12, 0.10, 0.45},
                                                          {0.45, 0.05, 0.25},
                                                          {0.50, 0.10, 0.00},
                                                          {-0.10, 0.40, -0.05},
                                                          {0.08, 0.38, 0.28},
                                                          {0.02, 0.32, -0.33},
                                                          {0.10, 0.04, -0.46},
                                                          {-0.28, 0.30, -0.10},
                                                          {0.30, 0.30, 0.10}}};
// Where every phrase starts and ends: both hands low in front (symmetric).
constexpr std::array<double, 3> kHomePose = {0.05, 0.22, -0.40};

Vector3d mirrored(const Vector3d& v) {
  return {-v.x(), v.y(), v.z()};
}

// A pose of one side's wrist, relative to the Hips joint in the body frame, within reach.
Vector3d wrist_target(const std::array<double, 3>& p, int side, double spread,
                      const SkeletonRig& rig, RandomSource& random) {
  const double sgn = side == 0 ? 1.0 : -1.0;
  Vector3d rel(sgn * p[0], p[1], p[2]);
  for (int a = 0; a < 3; ++a) rel[a] += random.uniform(-spread, spread);
  rel.y() = std::max(rel.y(), -0.14);
  const double d = rel.norm(), reach = rig.arm_reach();
  if (d > 0.88 * reach) rel *= 0.88 * reach / d;
  if (d < 0.22) rel *= 0.22 / std::max(d, 1e-6);
  return rig.shoulder_in_body(Side(side)) + rel;
}

Vector3d home_wrist(int side, const SkeletonRig& rig) {
  const double sgn = side == 0 ? 1.0 : -1.0;
  return rig.shoulder_in_body(Side(side)) +
         Vector3d(sgn * kHomePose[0], kHomePose[1], kHomePose[2]);
}

// One movement of a phrase, as danced unmirrored. Everything that makes two occurrences the same
// movement is fixed here; only the stop timing and the holds vary between occurrences.
struct Move {
  SegmentKind kind = SegmentKind::Arms;
  int beats = 2;
  std::array<Vector3d, 2> wrist_from, wrist_to;  // body frame, relative to the Hips joint
  std::array<Vector3d, 2> arc{Vector3d::Zero(), Vector3d::Zero()};
  double dip = 0.0;                    // the pelvis sinks this much mid-movement (arm movements)
  Vector2d travel = Vector2d::Zero();  // centre moves by this, in the body frame at the start
  double turn = 0.0;                   // heading change (rad)
  double width = 0.22, stagger = 0.0;  // the stance it ends in
  Vector2d shift = Vector2d::Zero();
  double height = 0.89;
  int first_foot = 0;
  std::array<double, 2> lift{0.06, 0.06};
  double second_foot_delay = 0.08;
};

struct Phrase {
  std::vector<Move> moves;
  int beats() const {
    int b = 0;
    for (const Move& m : moves) b += m.beats;
    return b;
  }
};

double wrist_distance(const Move& a, const Move& b, bool mirror_b) {
  double d = 0.0;
  for (int s = 0; s < 2; ++s) {
    const int t = mirror_b ? 1 - s : s;
    const auto m = [&](const Vector3d& v) { return mirror_b ? mirrored(v) : v; };
    d += (a.wrist_from[s] - m(b.wrist_from[t])).norm() + (a.wrist_to[s] - m(b.wrist_to[t])).norm();
  }
  return d;
}

bool distinct(const Move& m, const std::vector<Phrase>& library, const std::vector<Move>& same) {
  if (wrist_distance(m, m, true) < kDistinctWrists) return false;  // its mirror looks the same
  const auto far = [&](const Move& other) {
    return wrist_distance(m, other, false) >= kDistinctWrists &&
           wrist_distance(m, other, true) >= kDistinctWrists;
  };
  for (const Phrase& p : library)
    for (const Move& other : p.moves)
      if (!far(other)) return false;
  return std::all_of(same.begin(), same.end(), far);
}

// The swing of a wrist stroke: sideways of the stroke by up to `size`, halved until the whole
// path stays within the arm's reach.
Vector3d fitted_arc(const Vector3d& from, const Vector3d& to, const Vector3d& shoulder,
                    double reach, double size, RandomSource& random) {
  const Vector3d d = to - from;
  Vector3d r(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  if (d.norm() < 1e-6) return Vector3d::Zero();
  r -= r.dot(d) / d.squaredNorm() * d;
  if (r.norm() < 1e-6) return Vector3d::Zero();
  Vector3d arc = r.normalized() * random.uniform(0.3 * size, size);
  for (int attempt = 0; attempt < 8; ++attempt) {
    const Stroke trial{0.0, 1.0, from, to, arc, Vector3d::Zero(), Vector3d::Zero()};
    bool inside = true;
    for (double u = 0.05; u < 1.0 && inside; u += 0.05)
      inside = (trial.at(u) - shoulder).norm() < 0.93 * reach;
    if (inside) return arc;
    arc *= 0.5;
  }
  return Vector3d::Zero();
}

Phrase make_phrase(const std::vector<Phrase>& library, const DanceSettings& settings,
                   const PhraseSettings& phrases, const SkeletonRig& rig, RandomSource& random) {
  Phrase phrase;
  const int count = random.integer(phrases.moves_min, phrases.moves_max);
  const int shortest = std::max(2, settings.phrase_min_beats);
  const int longest = std::max(shortest, settings.phrase_max_beats);
  std::array<Vector3d, 2> from{home_wrist(0, rig), home_wrist(1, rig)};
  bool stepped = false;
  for (int i = 0; i < count; ++i) {
    const bool last = i + 1 == count;
    Move m;
    m.beats = random.integer(shortest, longest);
    m.kind = random.chance(0.5) ? SegmentKind::Arms : SegmentKind::Step;
    if (last && stepped) m.kind = SegmentKind::Step;  // only a step restores the home stance
    m.wrist_from = from;
    for (int attempt = 0; attempt < 60; ++attempt) {
      for (int s = 0; s < 2; ++s) {
        m.wrist_to[s] =
            last ? home_wrist(s, rig)
                 : wrist_target(kPoses[std::size_t(random.integer(0, int(kPoses.size()) - 1))], s,
                                0.05, rig, random);
      }
      const bool clear =
          (m.wrist_to[0] - from[0]).norm() >= 0.32 && (m.wrist_to[1] - from[1]).norm() >= 0.32;
      if (clear && distinct(m, library, phrase.moves)) break;
    }
    for (int s = 0; s < 2; ++s)
      m.arc[s] = fitted_arc(from[s], m.wrist_to[s], rig.shoulder_in_body(Side(s)), rig.arm_reach(),
                            0.12, random);
    if (m.kind == SegmentKind::Arms) {
      m.dip = random.uniform(0.0, 0.03);
      m.shift = {random.sign() * random.uniform(0.02, 0.05), random.uniform(-0.02, 0.02)};
      m.height = random.uniform(0.87, 0.91);
      m.width = -1.0;  // the feet stay: the stance keeps its width and stagger
    } else {
      stepped = true;
      const double angle = random.uniform(-kPi, kPi);
      m.travel = random.uniform(0.12, 0.30) * Vector2d(std::cos(angle), std::sin(angle));
      if (random.chance(0.5)) m.turn = random.sign() * random.uniform(kPi / 6, kPi / 3);
      m.width = random.uniform(0.18, 0.30);
      m.stagger = random.uniform(-0.14, 0.14);
      m.shift = {random.uniform(-0.04, 0.04), random.uniform(-0.02, 0.02)};
      m.height = random.uniform(0.87, 0.91);
      m.first_foot = random.integer(0, 1);
      for (double& l : m.lift) l = random.uniform(0.04, 0.08);
      m.second_foot_delay = random.uniform(0.05, 0.12);
    }
    if (last) {  // back to the home stance, wherever the phrase has taken the dancer
      m.shift = Vector2d::Zero();
      m.height = 0.89;
      if (m.kind == SegmentKind::Step) m.width = 0.22, m.stagger = 0.0;
    }
    from = m.wrist_to;
    phrase.moves.push_back(m);
  }
  return phrase;
}

Stance after(const Stance& st, const Move& m, bool mirror) {
  const double sgn = mirror ? -1.0 : 1.0;
  Stance next = st;
  next.centre += turned(st.heading, {sgn * m.travel.x(), m.travel.y()});
  next.heading += sgn * m.turn;
  if (m.width > 0) {
    next.width = m.width;
    next.stagger = sgn * m.stagger;
  }
  next.shift = {sgn * m.shift.x(), m.shift.y()};
  next.height = m.height;
  return next;
}

struct Occurrence {
  int phrase = 0;
  bool mirror = false;
};

struct Key {
  int beat = 0;
  Stance stance;
  std::array<Vector3d, 2> wrist;
  double hold = 0.0;
  std::array<double, 4> jitter{};
  const Move* move = nullptr;  // the movement that arrives here (null for the first key pose)
  bool mirror = false;
  int phrase = 0, move_index = 0;
};

std::string class_label(int index) {
  std::string label;
  for (int i = index;; i = i / 26 - 1) {  // A..Z, AA, AB, ...
    label.insert(label.begin(), char('A' + i % 26));
    if (i < 26) break;
  }
  return label;
}

}  // namespace

std::string structure_string(const std::vector<TruthPrimitive>& primitives) {
  std::string s;
  for (const TruthPrimitive& p : primitives) {
    if (!s.empty()) s += ' ';
    s += p.label;
    if (p.mirrored) s += '\'';
  }
  return s;
}

Choreography plan_phrase_choreography(const std::vector<double>& beats,
                                      const DanceSettings& settings, const PhraseSettings& phrases,
                                      const SkeletonRig& rig, RandomSource& random,
                                      std::vector<TruthPrimitive>& primitives) {
  primitives.clear();
  const int n = int(beats.size());
  const auto period = [&](int i) {
    if (n < 2) return 0.6;
    return i + 1 < n ? beats[i + 1] - beats[i] : beats[n - 1] - beats[n - 2];
  };
  const double ankle_h = rig.ankle_height();
  Stance home;
  home.height = 0.89;
  std::array<Vector3d, 2> rest_wrist;  // arms hanging, before the dance starts
  for (int s = 0; s < 2; ++s)
    rest_wrist[s] = rig.shoulder_in_body(Side(s)) + Vector3d(s == 0 ? 0.06 : -0.06, 0.03, -0.50);

  Choreography c;
  c.pelvis = Trajectory(pelvis_of(home));
  c.heading = Trajectory(Vector3d(home.heading, 0, 0));
  for (int s = 0; s < 2; ++s) {
    c.wrist[s] = Trajectory(rest_wrist[s]);
    c.ankle[s] = Trajectory(ankle_of(home, s, ankle_h));
    c.foot_heading[s] = Trajectory(Vector3d(foot_heading_of(home, s), 0, 0));
  }
  const int k0 = n > 0 && beats[0] >= 1.2 * period(0) ? 0 : 1;
  if (n < k0 + 1) return c;

  // ---- the library of phrases, then the order they are danced in ----
  std::vector<Phrase> library;
  for (int p = 0; p < std::max(1, phrases.phrase_count); ++p)
    library.push_back(make_phrase(library, settings, phrases, rig, random));
  std::vector<Occurrence> order;
  std::vector<int> danced(library.size(), 0);
  {
    int beat = k0;
    Stance at = home;
    for (;;) {
      std::vector<int> fitting;
      for (std::size_t p = 0; p < library.size(); ++p)
        if (beat + library[p].beats() <= n - 1) fitting.push_back(int(p));
      if (fitting.empty()) break;
      // Phrases danced less often so far are likelier, so every phrase recurs.
      double total = 0.0;
      for (int p : fitting) total += 1.0 / (1.0 + danced[std::size_t(p)]);
      double pick = random.uniform(0.0, total);
      int chosen = fitting.back();
      for (int p : fitting) {
        pick -= 1.0 / (1.0 + danced[std::size_t(p)]);
        if (pick < 0) {
          chosen = p;
          break;
        }
      }
      bool mirror = danced[std::size_t(chosen)] > 0 && random.chance(phrases.mirror_probability);
      const auto end_of = [&](bool m) {
        Stance st = at;
        for (const Move& move : library[std::size_t(chosen)].moves) st = after(st, move, m);
        return st;
      };
      Stance end = end_of(mirror);
      if (end.centre.norm() > kStageRadius && danced[std::size_t(chosen)] > 0 &&
          end_of(!mirror).centre.norm() < end.centre.norm()) {
        mirror = !mirror;
        end = end_of(mirror);
      }
      order.push_back({chosen, mirror});
      ++danced[std::size_t(chosen)];
      beat += library[std::size_t(chosen)].beats();
      at = end;
    }
  }

  // ---- key poses ----
  std::vector<Key> keys(1);
  keys[0].beat = k0;
  keys[0].stance = home;
  for (int s = 0; s < 2; ++s) keys[0].wrist[s] = home_wrist(s, rig);
  for (const Occurrence& o : order) {
    const Phrase& phrase = library[std::size_t(o.phrase)];
    for (std::size_t m = 0; m < phrase.moves.size(); ++m) {
      const Move& move = phrase.moves[m];
      Key k;
      k.beat = keys.back().beat + move.beats;
      k.stance = after(keys.back().stance, move, o.mirror);
      for (int s = 0; s < 2; ++s)
        k.wrist[s] = o.mirror ? mirrored(move.wrist_to[1 - s]) : move.wrist_to[s];
      k.move = &move;
      k.mirror = o.mirror;
      k.phrase = o.phrase;
      k.move_index = int(m);
      keys.push_back(k);
    }
  }
  for (Key& k : keys) {
    k.hold = random.uniform(0.0, settings.hold_max_s);
    for (double& j : k.jitter) j = random.normal(settings.jitter_s, 2.5);
  }

  // ---- trajectories ----
  const double pickup_start = std::max(0.0, beats[k0] - 1.5 * period(k0));
  const auto stop_time = [&](const Key& k, int group) { return beats[k.beat] + k.jitter[group]; };
  c.segments.push_back({SegmentKind::Pickup, -1, k0, pickup_start, beats[k0]});
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Key& k = keys[i];
    const double t1 = stop_time(k, kCom) - k.hold / 2;
    const double t0 = i == 0 ? pickup_start : stop_time(keys[i - 1], kCom) + keys[i - 1].hold / 2;
    const double dip = k.move ? -k.move->dip : 0.0;
    c.pelvis.move_to(t0, t1, pelvis_of(k.stance), Vector3d(0, 0, dip));
    c.heading.move_to(t0, t1, Vector3d(k.stance.heading, 0, 0));
    if (i > 0)
      c.segments.push_back(
          {k.move->kind, keys[i - 1].beat, k.beat, beats[keys[i - 1].beat], beats[k.beat]});
  }
  for (int s = 0; s < 2; ++s) {
    double t0 = pickup_start;
    for (const Key& k : keys) {
      Vector3d arc = Vector3d::Zero();
      if (k.move) arc = k.mirror ? mirrored(k.move->arc[1 - s]) : k.move->arc[s];
      c.wrist[s].move_to(t0, stop_time(k, s) - k.hold / 2, k.wrist[s], arc);
      t0 = stop_time(k, s) + k.hold / 2;
    }
  }
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    const Key& a = keys[i];
    const Key& b = keys[i + 1];
    if (b.move->kind != SegmentKind::Step) continue;
    const Move& m = *b.move;
    const double t0 = stop_time(a, kFeet) + a.hold / 2;
    const double t1 = stop_time(b, kFeet) - b.hold / 2;
    const auto step = [&](int side, double from_t, double to_t) {
      const double lift = m.lift[std::size_t(b.mirror ? 1 - side : side)];
      c.ankle[side].move_to(from_t, to_t, ankle_of(b.stance, side, ankle_h), Vector3d(0, 0, lift));
      c.foot_heading[side].move_to(from_t, to_t, Vector3d(foot_heading_of(b.stance, side), 0, 0));
    };
    const int first = b.mirror ? 1 - m.first_foot : m.first_foot;
    const double land = beats[a.beat + m.beats / 2];
    const bool both =
        (ankle_of(a.stance, 1 - first, ankle_h) - ankle_of(b.stance, 1 - first, ankle_h)).norm() >
        0.02;
    if (both) {
      step(first, t0, land);
      step(1 - first, land + m.second_foot_delay, t1);
    } else {
      step(first, t0, t1);
    }
  }

  // ---- the truth ----
  std::map<int, int> labels;  // phrase * 64 + move -> class index, in order of first appearance
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Key& k = keys[i];
    TruthKeyPose t;
    t.time_s = beats[k.beat];
    t.beat_index = k.beat;
    t.hold_s = k.hold;
    for (int g = 0; g < 4; ++g) {
      double at = stop_time(k, g);
      if (g == kFeet && c.ankle[0].still_at(at - 0.3) && c.ankle[1].still_at(at - 0.3) &&
          c.ankle[0].still_at(at + 0.3) && c.ankle[1].still_at(at + 0.3))
        at = t.time_s;  // the feet stay planted through this key pose
      t.parts.push_back(kGroupKeys[std::size_t(g)]);
      t.part_times_s.push_back(at);
    }
    c.key_poses.push_back(std::move(t));
    if (i == 0) continue;
    const int key = k.phrase * 64 + k.move_index;
    const auto [it, added] = labels.emplace(key, int(labels.size()));
    TruthPrimitive p;
    p.first_beat = keys[i - 1].beat;
    p.last_beat = k.beat;
    p.start_s = beats[p.first_beat];
    p.end_s = beats[p.last_beat];
    p.label = class_label(it->second);
    p.mirrored = k.mirror;
    p.phrase = k.phrase;
    p.move = k.move_index;
    primitives.push_back(p);
  }
  return c;
}

}  // namespace kp::synth
