// Body model detection: the clip's points are grouped by subject prefix ("Dancer:LFHD" belongs to
// subject "Dancer"), and every naming convention is tried on every subject; the first that maps
// all required landmarks wins. Otherwise the closest attempt's missing landmarks are reported.
#include "motion/body_model.h"

#include <map>

#include "common/file_error.h"
#include "motion/body_mapping.h"
#include "motion/body_name_tables.h"

namespace kp {

namespace {

constexpr std::string_view kLandmarkKeys[kLandmarkCount] = {
    "left_hand",      "right_hand", "left_foot",  "right_foot",  "waist",      "left_shoulder",
    "right_shoulder", "head",       "left_elbow", "right_elbow", "left_wrist", "right_wrist",
    "left_hip",       "right_hip",  "left_knee",  "right_knee",  "left_ankle", "right_ankle",
    "left_toe",       "right_toe",  "neck",       "head_top"};

std::string subject_of(const std::string& name) {
  const std::size_t colon = name.find_last_of(':');
  return colon == std::string::npos ? std::string() : name.substr(0, colon);
}

using NameIndex = std::map<std::string, int>;  // normalised name -> point index

bool apply(const NamingConvention& convention, const NameIndex& names, BodyModel& model) {
  bool complete = true;
  for (const LandmarkNames& entry : convention.landmarks) {
    std::vector<int>& slot = model.points[int(entry.landmark)];
    for (const auto& alternative : entry.alternatives) {
      std::vector<int> found;
      for (std::string_view n : alternative) {
        const auto it = names.find(std::string(n));
        if (it == names.end()) break;
        found.push_back(it->second);
      }
      if (found.size() == alternative.size()) {
        slot = found;
        break;
      }
    }
  }
  for (int l = 0; l < kRequiredLandmarkCount; ++l) complete = complete && !model.points[l].empty();
  return complete;
}

std::vector<Landmark> missing_required(const BodyModel& m) {
  std::vector<Landmark> missing;
  for (int l = 0; l < kRequiredLandmarkCount; ++l)
    if (m.points[l].empty()) missing.push_back(Landmark(l));
  return missing;
}

std::string missing_text(const std::vector<Landmark>& missing) {
  std::string text;
  for (Landmark l : missing) text += (text.empty() ? "" : ", ") + std::string(landmark_key(l));
  return text;
}

void add_chain(BodyModel& m, std::initializer_list<Landmark> chain) {
  int previous = -1;
  for (Landmark l : chain) {
    if (!m.has(l)) continue;
    if (previous >= 0 && m.points[previous] != m.points[int(l)])
      m.landmark_bones.emplace_back(Landmark(previous), l);
    previous = int(l);
  }
}

void build_stick_figure(const MotionClip& clip, BodyModel& m) {
  m.bones.clear();
  for (int i = 0; i < int(clip.parent.size()) && i < clip.point_count(); ++i)
    if (clip.parent[std::size_t(i)] >= 0) m.bones.emplace_back(clip.parent[std::size_t(i)], i);
  m.landmark_bones.clear();
  using L = Landmark;
  const L top = m.has(L::Neck) ? L::Neck : L::LeftShoulder;
  add_chain(m, {L::HeadTop, L::Head, top});
  add_chain(m, {top, L::LeftShoulder, L::LeftElbow, L::LeftWrist, L::LeftHand});
  add_chain(m, {top, L::RightShoulder, L::RightElbow, L::RightWrist, L::RightHand});
  if (!m.has(L::Neck)) add_chain(m, {L::LeftShoulder, L::RightShoulder});
  add_chain(m, {top, L::Waist});
  add_chain(m, {L::Waist, L::LeftHip, L::LeftKnee, L::LeftAnkle, L::LeftFoot, L::LeftToe});
  add_chain(m, {L::Waist, L::RightHip, L::RightKnee, L::RightAnkle, L::RightFoot, L::RightToe});
}

// Detection without the final check: the best attempt over subjects and conventions.
BodyModel best_attempt(const MotionClip& clip, const std::string* only_subject, bool& complete) {
  std::map<std::string, NameIndex> subjects;
  for (int i = 0; i < clip.point_count(); ++i) {
    const std::string& name = clip.point_names[std::size_t(i)];
    const std::string subject = subject_of(name);
    if (only_subject && subject != *only_subject) continue;
    subjects[subject].emplace(normalised_point_name(name), i);
  }
  BodyModel best;
  std::size_t best_missing = kRequiredLandmarkCount + 1;
  complete = false;
  for (const NamingConvention& convention : naming_conventions()) {
    for (const auto& [subject, names] : subjects) {
      BodyModel m;
      m.convention = std::string(convention.name);
      if (!subject.empty()) m.convention += " (subject " + subject + ")";
      if (apply(convention, names, m)) {
        complete = true;
        return m;
      }
      const std::size_t missing = missing_required(m).size();
      if (missing < best_missing) best_missing = missing, best = m;
    }
  }
  return best;
}

std::string conventions_tried() {
  std::string text;
  for (const NamingConvention& c : naming_conventions())
    text += (text.empty() ? "" : "; ") + std::string(c.name);
  return text;
}

}  // namespace

std::string_view landmark_key(Landmark l) {
  return kLandmarkKeys[int(l)];
}

Eigen::Vector3f BodyModel::landmark_position(const MotionClip& clip, int frame, Landmark l) const {
  const std::vector<int>& ids = points[int(l)];
  if (ids.empty()) return Eigen::Vector3f::Constant(NAN);
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int id : ids) sum += clip.position(frame, id);
  return sum / float(ids.size());
}

BodyModel BodyModel::best_match(const MotionClip& clip, const std::string* subject) {
  bool complete = false;
  BodyModel m = best_attempt(clip, subject, complete);
  if (missing_required(m).size() == std::size_t(kRequiredLandmarkCount)) m.convention.clear();
  build_stick_figure(clip, m);
  return m;
}

void BodyModel::rebuild_figure(const MotionClip& clip) {
  build_stick_figure(clip, *this);
}

BodyModel BodyModel::detect(const MotionClip& clip) {
  bool complete = false;
  BodyModel m = best_attempt(clip, nullptr, complete);
  if (!complete) {
    const std::vector<Landmark> missing = missing_required(m);
    throw BodyModelError("cannot find " + missing_text(missing) + " among the " +
                             std::to_string(clip.point_count()) + " point names (tried: " +
                             conventions_tried() + "); give a JSON mapping file",
                         missing);
  }
  build_stick_figure(clip, m);
  return m;
}

BodyModel BodyModel::from_json(const std::string& path, const MotionClip& clip) {
  const BodyMapping mapping = read_body_mapping(path);
  BodyModel m;
  try {
    m = body_from_mapping(mapping, clip);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, "", e.what());
  }
  m.convention = "mapping file";
  const std::vector<Landmark> missing = missing_required(m);
  if (!missing.empty())
    throw BodyModelError(path + ": the mapping leaves " + missing_text(missing) + " unmapped",
                         missing);
  return m;
}

}  // namespace kp
