#pragma once
// The body model: which points of a clip are the hands, feet, waist, shoulders and head the
// method needs (docs/method.md), plus the joints a segment centre-of-mass model wants when the
// file has them, and a stick figure to draw. Found from name tables of common marker sets and
// skeletons, or from a JSON mapping file for anything else.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "motion/motion_clip.h"

namespace kp {

// Required landmarks first (kRequiredLandmarkCount), then optional joints used by the de Leva
// segment model of the centre of mass and by the stick figure.
enum class Landmark : int {
  LeftHand = 0,
  RightHand,
  LeftFoot,
  RightFoot,
  Waist,
  LeftShoulder,
  RightShoulder,
  Head,
  // optional
  LeftElbow,
  RightElbow,
  LeftWrist,
  RightWrist,
  LeftHip,
  RightHip,
  LeftKnee,
  RightKnee,
  LeftAnkle,
  RightAnkle,
  LeftToe,
  RightToe,
  Neck,
  HeadTop,
};
inline constexpr int kRequiredLandmarkCount = 8;
inline constexpr int kLandmarkCount = 22;

// "left_hand", "waist", ... (the keys of the JSON mapping file).
std::string_view landmark_key(Landmark l);

// Thrown when required landmarks cannot be found; missing() lists them, and what() says which
// naming conventions were tried, so the user knows what to put in a mapping file.
class BodyModelError : public std::runtime_error {
public:
  BodyModelError(const std::string& what, std::vector<Landmark> missing)
      : std::runtime_error(what), missing_(std::move(missing)) {}
  const std::vector<Landmark>& missing() const { return missing_; }

private:
  std::vector<Landmark> missing_;
};

struct BodyModel {
  // Each landmark is the mean of the listed point indices (several markers, e.g. the four head
  // markers or the four pelvis markers). Empty = not available (optional landmarks only).
  std::array<std::vector<int>, kLandmarkCount> points;
  std::string convention;  // "Vicon Plug-in Gait", "CMU BVH", "Mixamo", ..., "mapping file"
  // Stick figure as pairs of point indices: a skeleton's parent links, or a marker set's table.
  std::vector<std::pair<int, int>> bones;
  // Stick figure between landmarks (always filled with the available landmarks): head-neck,
  // shoulders, arms, waist-hips, legs. Draw with landmark_position().
  std::vector<std::pair<Landmark, Landmark>> landmark_bones;

  const std::vector<int>& operator[](Landmark l) const { return points[int(l)]; }
  bool has(Landmark l) const { return !points[int(l)].empty(); }

  // Mean of the landmark's points at frame; NaN when any of them is in a gap (or none mapped).
  Eigen::Vector3f landmark_position(const MotionClip& clip, int frame, Landmark l) const;

  // Tries every built-in name table (Vicon Plug-in Gait, CMU BVH and ASF, Mixamo, Bandai Namco,
  // MoCap Toolbox / Qualisys, generic joint names), ignoring subject prefixes ("Dancer:LFHD"),
  // case and separators. Throws BodyModelError listing the required landmarks it could not map.
  static BodyModel detect(const MotionClip& clip);

  // The name tables' best attempt without the final check: all the landmarks they find in the
  // subject (every subject when null; "" = labels without a prefix), perhaps not all the required
  // ones (a partial body, e.g. legs only). Never throws.
  static BodyModel best_match(const MotionClip& clip, const std::string* subject = nullptr);

  // A JSON mapping file (docs/body-mapping.md; read_body_mapping + body_from_mapping); labels are
  // matched like detect() does (prefixes, case). Landmarks not in the file are detected as above.
  // Throws FileError for an unreadable or malformed file or an unknown label, BodyModelError for
  // missing required landmarks.
  static BodyModel from_json(const std::string& path, const MotionClip& clip);

  // Rebuilds `bones` and `landmark_bones` after `points` changed.
  void rebuild_figure(const MotionClip& clip);
};

}  // namespace kp
