#pragma once
// What the 3D view and the thumbnails draw of a clip: the segments of the stick figure, each
// point's side of the body (left red, right green) and the landmarks whose trails are drawn.
// Built once per clip; drawing a frame then only reads it.
//
// Figure points are the clip's points followed by the body model's landmarks (each the mean of
// its points, e.g. the four head markers), so that a segment can join either: index
// point_count + int(Landmark) is a landmark.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "motion/body_model.h"
#include "motion/motion_clip.h"

namespace kp::ui {

enum class BodySide : std::uint8_t { Centre, Left, Right };

struct FigureSegment {
  int a = 0, b = 0;  // figure point indices
  BodySide side = BodySide::Centre;
};

struct SkeletonFigure {
  int point_count = 0;  // of the clip; landmark l is figure point point_count + int(l)
  std::array<std::vector<int>, kLandmarkCount> landmarks;  // clip points averaged per landmark
  std::vector<FigureSegment> segments;
  std::vector<BodySide> side;        // per figure point (clip points then landmarks)
  std::vector<std::uint8_t> hidden;  // per clip point: 1 = not drawn (a floor reference joint)
  bool from_hierarchy = false;       // segments are the clip's parent links (BVH, ASF/AMC)

  int figurePointCount() const { return point_count + kLandmarkCount; }
  int landmarkIndex(Landmark l) const { return point_count + int(l); }
  bool hasLandmark(Landmark l) const { return !landmarks[int(l)].empty(); }

  // Segments from the hierarchy when the clip has one, else the body model's landmark stick
  // figure (a marker set's markers stay points). Sides from the hierarchy (the branch a joint is
  // on below the hand's or foot's junction with the other side) or else from the point's name.
  static SkeletonFigure build(const MotionClip& clip, const BodyModel& body);
};

// The side a point's name states: "LeftHand", "LFHD", "lhumerus", "Hand_L", "Dancer:RKNE"...
// Centre when the name says nothing.
BodySide side_from_name(std::string_view name);

// The side of a landmark (LeftElbow is left, Waist and Head are centre).
BodySide landmark_side(Landmark l);

}  // namespace kp::ui
