#include "skeleton/skeleton_figure.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace kp::ui {

namespace {

bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// CMU ASF segment names carry a bare l/r prefix in lower case ("lhumerus"); "lowerback" and
// "lowerneck" must not count as left, so only these body parts qualify.
bool is_asf_limb(std::string_view rest) {
  static constexpr std::string_view kLimbs[] = {"humerus", "radius", "wrist",    "hand",
                                                "fingers", "thumb",  "femur",    "tibia",
                                                "foot",    "toes",   "clavicle", "hipjoint"};
  return std::find(std::begin(kLimbs), std::end(kLimbs), rest) != std::end(kLimbs);
}

BodySide combine(BodySide a, BodySide b) {
  if (a == b) return a;
  if (a == BodySide::Centre) return b;
  if (b == BodySide::Centre) return a;
  return BodySide::Centre;  // a segment across the body (shoulder to shoulder)
}

// Skeletons: a joint is on the left when it lies on the chain from a left hand/foot up to (not
// including) the joint where that chain meets the right one's, or hangs below such a joint
// (fingers, toes). Exact whatever the joint names are.
void sides_from_hierarchy(const MotionClip& clip, const BodyModel& body,
                          std::vector<BodySide>& side) {
  const int n = clip.point_count();
  auto ancestors = [&](int j) {
    std::vector<int> chain;
    for (int guard = 0; j >= 0 && j < n && guard <= n; ++guard, j = clip.parent[j])
      chain.push_back(j);
    return chain;
  };
  const std::pair<Landmark, Landmark> pairs[] = {{Landmark::LeftHand, Landmark::RightHand},
                                                 {Landmark::LeftFoot, Landmark::RightFoot}};
  std::vector<char> marked(n, 0);
  for (auto [left, right] : pairs) {
    if (!body.has(left) || !body.has(right)) continue;
    const std::vector<int> l = ancestors(body[left].front()), r = ancestors(body[right].front());
    for (const auto& [chain, other, s] :
         {std::tuple{&l, &r, BodySide::Left}, std::tuple{&r, &l, BodySide::Right}}) {
      for (int j : *chain) {
        if (std::find(other->begin(), other->end(), j) != other->end()) break;
        side[j] = s;
        marked[j] = 1;
      }
    }
  }
  // Descendants take their parent's side; parents usually come first, but not always, so repeat
  // until nothing changes.
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < n; ++j) {
      const int p = clip.parent[j];
      // Only centre joints change, once each: ends even on a (malformed) cyclic hierarchy.
      if (p < 0 || p >= n || marked[j] || side[p] == BodySide::Centre ||
          side[j] != BodySide::Centre)
        continue;
      side[j] = side[p];
      changed = true;
    }
  }
}

// Game studio skeletons (Bandai Namco, Unreal) hang the body from a "root motion" joint on the
// floor under the hips: a root with one child, named root or reference. It is not a body part;
// a bone from it would look like a third leg.
bool is_reference_joint(const MotionClip& clip, int j) {
  if (clip.parent[j] >= 0) return false;
  if (std::count(clip.parent.begin(), clip.parent.end(), j) != 1) return false;
  const std::string name = lower(clip.point_names[j]);
  return name.find("root") != std::string::npos || name.find("reference") != std::string::npos;
}

}  // namespace

BodySide side_from_name(std::string_view full) {
  const std::size_t colon = full.rfind(':');  // subject prefix "Dancer:LFHD"
  const std::string_view name = colon == std::string_view::npos ? full : full.substr(colon + 1);
  if (name.empty()) return BodySide::Centre;
  const std::string low = lower(name);
  if (low.find("left") != std::string::npos) return BodySide::Left;
  if (low.find("right") != std::string::npos) return BodySide::Right;
  const auto side_of = [](char c) {
    return c == 'l' ? BodySide::Left : c == 'r' ? BodySide::Right : BodySide::Centre;
  };
  const auto separator = [](char c) { return c == '_' || c == '.' || c == '-' || c == ' '; };
  // "Hand_L", "hand.r"
  if (low.size() >= 3 && separator(low[low.size() - 2])) {
    if (const BodySide s = side_of(low.back()); s != BodySide::Centre) return s;
  }
  // "l_hand", "R.knee"
  if (low.size() >= 3 && separator(low[1])) {
    if (const BodySide s = side_of(low[0]); s != BodySide::Centre) return s;
  }
  // "LFHD", "RShoulder": a capital L/R followed by another capital.
  if (name.size() >= 2 && (name[0] == 'L' || name[0] == 'R') && is_upper(name[1]))
    return side_of(low[0]);
  // "lhumerus", "rfoot" (CMU ASF)
  if (name.size() >= 2 && is_asf_limb(std::string_view(low).substr(1))) return side_of(low[0]);
  return BodySide::Centre;
}

BodySide landmark_side(Landmark l) {
  switch (l) {
    case Landmark::LeftHand:
    case Landmark::LeftFoot:
    case Landmark::LeftShoulder:
    case Landmark::LeftElbow:
    case Landmark::LeftWrist:
    case Landmark::LeftHip:
    case Landmark::LeftKnee:
    case Landmark::LeftAnkle:
    case Landmark::LeftToe:
      return BodySide::Left;
    case Landmark::RightHand:
    case Landmark::RightFoot:
    case Landmark::RightShoulder:
    case Landmark::RightElbow:
    case Landmark::RightWrist:
    case Landmark::RightHip:
    case Landmark::RightKnee:
    case Landmark::RightAnkle:
    case Landmark::RightToe:
      return BodySide::Right;
    default:
      return BodySide::Centre;
  }
}

SkeletonFigure SkeletonFigure::build(const MotionClip& clip, const BodyModel& body) {
  SkeletonFigure f;
  const int n = clip.point_count();
  f.point_count = n;
  f.side.assign(std::size_t(n + kLandmarkCount), BodySide::Centre);
  f.hidden.assign(std::size_t(n), 0);
  for (int l = 0; l < kLandmarkCount; ++l) {
    for (int p : body.points[l])
      if (p >= 0 && p < n) f.landmarks[l].push_back(p);
    f.side[n + l] = landmark_side(Landmark(l));
  }

  f.from_hierarchy =
      int(clip.parent.size()) == n && n > 0 &&
      std::any_of(clip.parent.begin(), clip.parent.end(), [](int p) { return p >= 0; });
  if (f.from_hierarchy) {
    sides_from_hierarchy(clip, body, f.side);
    // Names can still place joints the hand/foot chains do not reach (e.g. an eye).
    for (int j = 0; j < n; ++j)
      if (f.side[j] == BodySide::Centre) f.side[j] = side_from_name(clip.point_names[j]);
    for (int j = 0; j < n; ++j) f.hidden[j] = is_reference_joint(clip, j);
    for (int j = 0; j < n; ++j) {
      const int p = clip.parent[j];
      if (p >= 0 && p < n && !f.hidden[p])
        f.segments.push_back({p, j, combine(f.side[p], f.side[j])});
    }
    return f;
  }

  for (int j = 0; j < n; ++j) f.side[j] = side_from_name(clip.point_names[j]);
  for (int j = 0; j < n; ++j)  // a marker averaged into a one-sided landmark is on that side
    if (f.side[j] == BodySide::Centre)
      for (int l = 0; l < kLandmarkCount; ++l)
        if (landmark_side(Landmark(l)) != BodySide::Centre &&
            std::find(f.landmarks[l].begin(), f.landmarks[l].end(), j) != f.landmarks[l].end())
          f.side[j] = landmark_side(Landmark(l));
  for (auto [a, b] : body.landmark_bones) {
    if (!f.hasLandmark(a) || !f.hasLandmark(b)) continue;
    f.segments.push_back(
        {f.landmarkIndex(a), f.landmarkIndex(b), combine(landmark_side(a), landmark_side(b))});
  }
  if (f.segments.empty())  // no landmark figure: fall back on the marker set's table
    for (auto [a, b] : body.bones)
      if (a >= 0 && a < n && b >= 0 && b < n)
        f.segments.push_back({a, b, combine(f.side[a], f.side[b])});
  return f;
}

}  // namespace kp::ui
