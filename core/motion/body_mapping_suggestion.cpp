// Suggested body mappings: name tables, then geometry (see the header for the rules).
#include "motion/body_mapping_suggestion.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

namespace kp {

namespace {

using L = Landmark;

float median(std::vector<float> v) {
  if (v.empty()) return NAN;
  const auto mid = v.begin() + long(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

float percentile(std::vector<float> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::size_t(std::clamp(q, 0.0, 1.0) * double(v.size() - 1))];
}

// What the geometry knows of one marker over the sampled frames.
struct MarkerStats {
  int point = -1;
  float height = NAN;  // median height over the floor, as a fraction of the body's height
  float side = 0.0f;   // median offset along the left axis from the trunk's centre, metres
  float centre_distance = 0.0f;  // median horizontal distance from the trunk's centre, metres
  float rise = 0.0f;             // 95th percentile of (height - waist height), metres
  float rise_range = 0.0f;       // 95th - 5th percentile of (height - waist height), metres
  float height_spread = 0.0f;    // 90th - 10th percentile of the height, metres
};

}  // namespace

void suggest_from_geometry(const MotionClip& clip, const std::string& subject,
                           MappingSuggestion& suggestion) {
  std::vector<int> points;
  for (int p = 0; p < clip.point_count(); ++p)
    if (subject_of_label(clip.point_names[std::size_t(p)]) == subject &&
        !label_without_subject(clip.point_names[std::size_t(p)]).empty())
      points.push_back(p);
  if (points.size() < 5 || clip.frame_count < 1) return;

  // Frames: up to 400, evenly spaced. A marker counts when it is seen in 30 % of them.
  std::vector<int> frames;
  const int step = std::max(1, clip.frame_count / 400);
  for (int f = 0; f < clip.frame_count; f += step) frames.push_back(f);
  std::vector<int> seen;
  std::vector<float> heights;
  for (int p : points) {
    std::vector<float> z;
    for (int f : frames)
      if (clip.valid(f, p)) z.push_back(clip.position(f, p).z());
    if (z.size() >= 0.3 * double(frames.size())) {
      seen.push_back(p);
      heights.push_back(median(z));
    }
  }
  if (seen.size() < 5) return;
  const float floor = *std::min_element(heights.begin(), heights.end());
  const float top = *std::max_element(heights.begin(), heights.end());
  const float body_height = top - floor;
  if (body_height < 0.8f) return;  // not a standing body
  auto relative = [&](float z) { return (z - floor) / body_height; };

  // Two markers on one rigid part (a foot, the pelvis, the head) keep their distance: within
  // 3 cm between the 10th and 90th percentile over the frames.
  auto rigid = [&](int a, int b) {
    std::vector<float> d;
    for (int f : frames)
      if (clip.valid(f, a) && clip.valid(f, b))
        d.push_back((clip.position(f, a) - clip.position(f, b)).norm());
    if (d.size() < 10) return false;
    return percentile(d, 0.5) < 0.35f && percentile(d, 0.9) - percentile(d, 0.1) < 0.03f;
  };
  // The groups of `ids` that move as one (union of rigid pairs).
  auto rigid_groups = [&](const std::vector<int>& ids) {
    std::vector<int> group(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) group[i] = int(i);
    auto root = [&](int i) {
      while (group[std::size_t(i)] != i) i = group[std::size_t(i)];
      return i;
    };
    for (std::size_t i = 0; i < ids.size(); ++i)
      for (std::size_t j = i + 1; j < ids.size(); ++j)
        if (rigid(ids[i], ids[j])) group[std::size_t(root(int(j)))] = root(int(i));
    std::vector<std::vector<int>> out;
    std::vector<int> index(ids.size(), -1);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const int r = root(int(i));
      if (index[std::size_t(r)] < 0) index[std::size_t(r)] = int(out.size()), out.emplace_back();
      out[std::size_t(index[std::size_t(r)])].push_back(ids[i]);
    }
    return out;
  };
  auto median_height = [&](int p) {
    for (std::size_t i = 0; i < seen.size(); ++i)
      if (seen[i] == p) return relative(heights[i]);
    return NAN;
  };

  // The trunk's centre per frame: the centroid of the markers at 45-85 % of the height.
  std::vector<int> trunk;
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (const float r = relative(heights[i]); r >= 0.45f && r <= 0.85f) trunk.push_back(seen[i]);
  if (trunk.size() < 3) return;
  std::vector<Eigen::Vector2f> centre(frames.size(), Eigen::Vector2f::Constant(NAN));
  std::vector<Eigen::Vector2f> forward(frames.size(), Eigen::Vector2f::Constant(NAN));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    int n = 0;
    for (int p : trunk)
      if (clip.valid(frames[k], p)) sum += clip.position(frames[k], p).head<2>(), ++n;
    if (n >= 3) centre[k] = sum / float(n);
  }
  // Which way the body faces, per frame. From the feet when they have toes: in each foot's
  // markers (a rigid group near the floor) the one farthest from the ankle (the group's highest)
  // is the toe, ahead of the ankle.
  std::vector<int> low;
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (relative(heights[i]) <= 0.12f) low.push_back(seen[i]);
  std::vector<std::pair<int, int>> ankle_toe;
  for (const std::vector<int>& foot : rigid_groups(low)) {
    if (foot.size() < 2) continue;
    const int ankle = *std::max_element(foot.begin(), foot.end(), [&](int a, int b) {
      return median_height(a) < median_height(b);
    });
    int toe = -1;
    float farthest = 0.08f;  // a toe is well ahead of the ankle
    for (int p : foot) {
      if (p == ankle) continue;
      std::vector<float> d;
      for (int f : frames)
        if (clip.valid(f, p) && clip.valid(f, ankle))
          d.push_back((clip.position(f, p) - clip.position(f, ankle)).head<2>().norm());
      if (const float md = median(d); md > farthest) farthest = md, toe = p;
    }
    if (toe >= 0) ankle_toe.emplace_back(ankle, toe);
  }
  for (std::size_t k = 0; k < frames.size() && !ankle_toe.empty(); ++k) {
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    for (auto [ankle, toe] : ankle_toe)
      if (clip.valid(frames[k], ankle) && clip.valid(frames[k], toe))
        sum += (clip.position(frames[k], toe) - clip.position(frames[k], ankle))
                   .head<2>()
                   .normalized();
    if (sum.norm() > 0.5f) forward[k] = sum.normalized();
  }
  // Otherwise from the trunk: its width axis (the main horizontal axis of its markers), forward
  // perpendicular to it in the walking direction. (A dancer who mostly walks backwards comes out
  // mirrored this way: the dialog shows the sides for a person to check.)
  if (ankle_toe.empty()) {
    std::vector<Eigen::Vector2f> across(frames.size(), Eigen::Vector2f::Constant(NAN));
    Eigen::Vector2f previous = Eigen::Vector2f::Zero();
    for (std::size_t k = 0; k < frames.size(); ++k) {
      if (!centre[k].allFinite()) continue;
      Eigen::Matrix2f cov = Eigen::Matrix2f::Zero();
      for (int p : trunk)
        if (clip.valid(frames[k], p)) {
          const Eigen::Vector2f d = clip.position(frames[k], p).head<2>() - centre[k];
          cov += d * d.transpose();
        }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> eig(cov);
      Eigen::Vector2f axis = eig.eigenvectors().col(1);  // the larger eigenvalue: across the body
      if (previous.squaredNorm() > 0 && axis.dot(previous) < 0) axis = -axis;
      previous = axis;
      across[k] = Eigen::Vector2f(-axis.y(), axis.x());
    }
    double walked = 0.0;
    for (std::size_t k = 1; k < frames.size(); ++k)
      if (centre[k].allFinite() && centre[k - 1].allFinite() && across[k].allFinite())
        walked += double((centre[k] - centre[k - 1]).dot(across[k]));
    for (std::size_t k = 0; k < frames.size(); ++k)
      forward[k] = (walked >= 0 ? 1.0f : -1.0f) * across[k];
  }

  std::vector<MarkerStats> stats;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    MarkerStats s;
    s.point = seen[i];
    s.height = relative(heights[i]);
    std::vector<float> side, distance, z;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      if (!centre[k].allFinite() || !forward[k].allFinite() || !clip.valid(frames[k], s.point))
        continue;
      const Eigen::Vector3f p = clip.position(frames[k], s.point);
      const Eigen::Vector2f d = p.head<2>() - centre[k];
      const Eigen::Vector2f left(-forward[k].y(), forward[k].x());  // up x forward
      side.push_back(d.dot(left));
      distance.push_back(d.norm());
      z.push_back(p.z());
    }
    if (side.empty()) continue;
    s.side = median(side);
    s.centre_distance = median(distance);
    s.height_spread = percentile(z, 0.9) - percentile(z, 0.1);
    stats.push_back(s);
  }

  // Shorter than a standing adult's shoulders: legs only (a gait trial); only the feet are sure.
  const bool legs_only = body_height < 1.2f;

  BodyMapping& m = suggestion.mapping;
  std::vector<char> used(std::size_t(clip.point_count()), 0);
  for (const auto& labels : m.labels)
    for (const std::string& label : labels)
      for (int p : points)
        if (label_without_subject(clip.point_names[std::size_t(p)]) == label)
          used[std::size_t(p)] = 1;
  auto label = [&](int p) { return label_without_subject(clip.point_names[std::size_t(p)]); };
  auto assign = [&](L l, const std::vector<int>& ids, const char* why) {
    if (ids.empty() || m.has(l)) return;
    for (int p : ids) {
      m.labels[std::size_t(l)].push_back(label(p));
      used[std::size_t(p)] = 1;
    }
    suggestion.source[std::size_t(l)] = std::string("geometry: ") + why;
  };
  auto free_markers = [&](auto predicate) {
    std::vector<const MarkerStats*> out;
    for (const MarkerStats& s : stats)
      if (!used[std::size_t(s.point)] && predicate(s)) out.push_back(&s);
    return out;
  };

  // Head: near the top, above the trunk.
  if (!legs_only) {
    std::vector<int> ids;
    for (const MarkerStats* s : free_markers([](const MarkerStats& s) {
           return s.height >= 0.9f && std::abs(s.side) < 0.12f && s.centre_distance < 0.3f;
         }))
      ids.push_back(s->point);
    assign(L::Head, ids, "the markers at the top of the body");
  }
  // Feet: near the floor, whole rigid groups (one foot's markers) by the side of their middle.
  {
    std::vector<int> floor_markers;
    for (const MarkerStats* st :
         free_markers([](const MarkerStats& s) { return s.height <= 0.12f; }))
      floor_markers.push_back(st->point);
    std::vector<int> feet[2];  // left, right
    for (const std::vector<int>& group : rigid_groups(floor_markers)) {
      float side = 0.0f;
      for (int p : group)
        for (const MarkerStats& st : stats)
          if (st.point == p) side += st.side / float(group.size());
      if (std::abs(side) < 0.02f) continue;
      std::vector<int>& foot = feet[side > 0 ? 0 : 1];
      foot.insert(foot.end(), group.begin(), group.end());
    }
    if (feet[0].empty() || feet[1].empty()) {  // no two rigid feet: marker by marker
      feet[0].clear(), feet[1].clear();
      for (int p : floor_markers)
        for (const MarkerStats& st : stats)
          if (st.point == p && std::abs(st.side) >= 0.02f) feet[st.side > 0 ? 0 : 1].push_back(p);
    }
    if (!m.has(L::LeftFoot)) assign(L::LeftFoot, feet[0], "the markers near the floor on the left");
    if (!m.has(L::RightFoot))
      assign(L::RightFoot, feet[1], "the markers near the floor on the right");
  }
  // Shoulders: per side, the highest marker of the upper trunk away from the middle.
  for (bool left : {true, false}) {
    const L shoulder = left ? L::LeftShoulder : L::RightShoulder;
    if (m.has(shoulder) || legs_only) continue;
    const auto candidates = free_markers([&](const MarkerStats& s) {
      return s.height >= 0.7f && (left ? s.side > 0.08f : s.side < -0.08f) &&
             s.centre_distance < 0.35f;
    });
    const auto best = std::max_element(
        candidates.begin(), candidates.end(),
        [](const MarkerStats* a, const MarkerStats* b) { return a->height < b->height; });
    if (best != candidates.end())
      assign(shoulder, {(*best)->point},
             left ? "the highest marker of the upper trunk on the left"
                  : "the highest marker of the upper trunk on the right");
  }
  // Waist: the pelvis band, the markers that keep their height (the hands do not).
  std::vector<int> waist;
  if (!m.has(L::Waist) && !legs_only) {
    std::vector<int> band;
    for (const MarkerStats* s : free_markers([&](const MarkerStats& s) {
           return s.height >= 0.45f && s.height <= 0.65f && s.centre_distance < 0.25f &&
                  s.height_spread < 0.06f * body_height;
         }))
      band.push_back(s->point);
    // The pelvis moves as one; a hand resting at the hip does not stay with it.
    for (const std::vector<int>& group : rigid_groups(band))
      if (group.size() > waist.size()) waist = group;
    assign(L::Waist, waist, "the pelvis band's markers that move as one");
  }
  // Hands: the arm's end, whose height over the waist varies most and rises above it.
  std::vector<float> waist_z(frames.size(), NAN);
  {
    std::vector<int> ids;
    for (const std::string& name : m.labels[std::size_t(L::Waist)])
      for (int p : points)
        if (label(p) == name) ids.push_back(p);
    for (std::size_t k = 0; k < frames.size() && !ids.empty(); ++k) {
      float sum = 0;
      int n = 0;
      for (int p : ids)
        if (clip.valid(frames[k], p)) sum += clip.position(frames[k], p).z(), ++n;
      if (n == int(ids.size())) waist_z[k] = sum / float(n);
    }
  }
  for (MarkerStats& s : stats) {
    std::vector<float> over;
    for (std::size_t k = 0; k < frames.size(); ++k)
      if (std::isfinite(waist_z[k]) && clip.valid(frames[k], s.point))
        over.push_back(clip.position(frames[k], s.point).z() - waist_z[k]);
    if (over.size() < 10) continue;
    s.rise = percentile(over, 0.95);
    s.rise_range = s.rise - percentile(over, 0.05);
  }
  for (bool left : {true, false}) {
    const L hand = left ? L::LeftHand : L::RightHand;
    if (m.has(hand) || legs_only) continue;
    const auto candidates = free_markers([&](const MarkerStats& s) {
      return s.height >= 0.3f && s.height < 0.9f && (left ? s.side > 0.05f : s.side < -0.05f) &&
             s.rise_range > 0.05f * body_height;
    });
    const auto best = std::max_element(
        candidates.begin(), candidates.end(),
        [](const MarkerStats* a, const MarkerStats* b) { return a->rise_range < b->rise_range; });
    if (best != candidates.end())
      assign(hand, {(*best)->point},
             left ? "the left marker whose height over the waist varies most"
                  : "the right marker whose height over the waist varies most");
  }
}

nlohmann::json suggestion_to_json(const MotionClip& clip, const MappingSuggestion& suggestion) {
  nlohmann::json j = body_mapping_to_json(suggestion.mapping);
  nlohmann::json subjects = nlohmann::json::object();
  for (const CaptureSubject& s : capture_subjects(clip)) {
    nlohmann::json labels = nlohmann::json::array();
    for (int p : s.points)
      labels.push_back(label_without_subject(clip.point_names[std::size_t(p)]));
    subjects[s.prefix] = std::move(labels);
  }
  j["subjects"] = std::move(subjects);
  nlohmann::json sources = nlohmann::json::object();
  for (int l = 0; l < kLandmarkCount; ++l)
    if (!suggestion.source[std::size_t(l)].empty())
      sources[std::string(landmark_key(Landmark(l)))] = suggestion.source[std::size_t(l)];
  j["sources"] = std::move(sources);
  nlohmann::json missing = nlohmann::json::array();
  for (Landmark l : suggestion.missing) missing.push_back(std::string(landmark_key(l)));
  j["missing"] = std::move(missing);
  return j;
}

MappingSuggestion suggest_body_mapping(const MotionClip& clip, const std::string* subject) {
  std::string chosen;
  if (subject) {
    chosen = *subject;
  } else {
    const BodyModel best = BodyModel::best_match(clip);
    std::size_t most = 0;
    for (const CaptureSubject& s : capture_subjects(clip))
      if (s.points.size() > most) most = s.points.size(), chosen = s.prefix;
    for (int l = 0; l < kRequiredLandmarkCount; ++l)
      if (best.has(Landmark(l))) {
        chosen = subject_of_label(clip.point_names[std::size_t(best.points[std::size_t(l)][0])]);
        break;
      }
  }
  MappingSuggestion suggestion;
  const BodyModel named = BodyModel::best_match(clip, &chosen);
  suggestion.mapping = mapping_of_body(named, clip);
  suggestion.mapping.subject = chosen;
  for (int l = 0; l < kLandmarkCount; ++l)
    if (named.has(Landmark(l))) suggestion.source[std::size_t(l)] = "names: " + named.convention;
  suggestion.from_names_only = suggestion.mapping.missing_required().empty();
  if (!suggestion.from_names_only) suggest_from_geometry(clip, chosen, suggestion);
  suggestion.missing = suggestion.mapping.missing_required();
  return suggestion;
}

}  // namespace kp
