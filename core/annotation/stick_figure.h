#pragma once
// A stick figure of the dancer at one frame, seen from the front (the viewer faces the dancer:
// the dancer's left is on the viewer's right), for thumbnails on printed sheets. Horizontal is
// the dancer's right-to-left shoulder line projected on the floor, vertical is up (Z).
#include <optional>
#include <vector>

#include "motion/body_model.h"
#include "motion/motion_clip.h"

namespace kp {

struct StickFigure {
  enum class Side { Centre, Left, Right };
  struct Bone {
    double u1, v1, u2, v2;  // metres: u to the viewer's right, v up, relative to the waist
    Side side;
  };
  std::vector<Bone> bones;
  double min_u = 0, max_u = 0, min_v = 0, max_v = 0;  // bounds of the bones
};

// Null when the frame is outside the clip or nothing can be drawn (gaps everywhere).
std::optional<StickFigure> stick_figure_at(const MotionClip& clip, const BodyModel& body,
                                           int frame);

}  // namespace kp
