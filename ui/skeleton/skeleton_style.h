#pragma once
// The colours of the skeleton, shared by the GL view and the QPainter thumbnails so that both
// agree. Left red and right green (Vicon, Mokka; docs/architecture.md), always with a shape or
// letter too: left markers are discs, right markers squares, and hands and feet carry an L or R
// label.
#include <QColor>

#include "skeleton/skeleton_figure.h"

namespace kp::ui {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  QColor toQColor() const { return QColor::fromRgbF(r, g, b, a); }
};

namespace skeleton_colours {
inline constexpr Rgba kBackground{0.12f, 0.13f, 0.15f, 1.0f};
inline constexpr Rgba kGrid{0.28f, 0.30f, 0.33f, 1.0f};
inline constexpr Rgba kGridAxis{0.42f, 0.44f, 0.48f, 1.0f};
inline constexpr Rgba kLeft{0.90f, 0.22f, 0.20f, 1.0f};
inline constexpr Rgba kRight{0.20f, 0.78f, 0.25f, 1.0f};
inline constexpr Rgba kCentre{0.88f, 0.88f, 0.86f, 1.0f};
inline constexpr Rgba kCentreOfMass{0.98f, 0.76f, 0.10f, 1.0f};
}  // namespace skeleton_colours

inline Rgba side_colour(BodySide side) {
  switch (side) {
    case BodySide::Left:
      return skeleton_colours::kLeft;
    case BodySide::Right:
      return skeleton_colours::kRight;
    case BodySide::Centre:
      break;
  }
  return skeleton_colours::kCentre;
}

}  // namespace kp::ui
