#pragma once
// How each key pose status looks, wherever a key pose is drawn: the PDF key pose sheet
// (core/annotation/key_pose_sheet.cpp), the timeline's key pose lane
// (ui/timeline/key_pose_lane.cpp) and the gallery's thumbnails (ui/skeleton/key_pose_thumbnail.cpp)
// all read this one table, so a status has the same colour and mark on paper and on screen.
//
// Every status has its own shape as well as its colour, so it reads in black and white and for
// colour-blind eyes. The colours stay clear of red and green, which mean the dancer's left and
// right in the stick figures and the timeline.
#include <cstdint>
#include <string_view>

#include "annotation/annotation_document.h"

namespace kp {

struct StatusRgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const StatusRgb&) const = default;
};

enum class StatusMarkShape { Ring, Disc, Diamond, Cross, Square };

struct KeyPoseStatusStyle {
  KeyPoseStatus status;
  StatusRgb colour;  // the mark's outline (a cross: its strokes), a thumbnail's frame
  StatusRgb fill;    // inside the mark (unused by the cross)
  StatusMarkShape shape;
  std::string_view symbol;  // the shape as one character, for text and the docs (UTF-8)
  char letter;              // one ASCII character, where only plain text will do
};

// Indexed by KeyPoseStatus.
inline constexpr KeyPoseStatusStyle kKeyPoseStatusStyles[kKeyPoseStatusCount] = {
    {KeyPoseStatus::Detected, {200, 130, 0}, {255, 255, 255}, StatusMarkShape::Ring, "\u25CB", 'D'},
    {KeyPoseStatus::Accepted, {20, 70, 200}, {20, 70, 200}, StatusMarkShape::Disc, "\u25CF", 'A'},
    {KeyPoseStatus::Moved,
     {120, 40, 180},
     {190, 150, 230},
     StatusMarkShape::Diamond,
     "\u25C6",
     'M'},
    {KeyPoseStatus::Rejected,
     {120, 120, 120},
     {120, 120, 120},
     StatusMarkShape::Cross,
     "\u2715",
     'R'},
    {KeyPoseStatus::Added, {0, 130, 150}, {150, 220, 230}, StatusMarkShape::Square, "\u25A0", '+'},
};

constexpr bool status_styles_in_enum_order() {
  for (int i = 0; i < kKeyPoseStatusCount; ++i)
    if (int(kKeyPoseStatusStyles[i].status) != i) return false;
  return true;
}
static_assert(status_styles_in_enum_order(), "kKeyPoseStatusStyles is indexed by KeyPoseStatus");

inline const KeyPoseStatusStyle& key_pose_status_style(KeyPoseStatus status) {
  return kKeyPoseStatusStyles[int(status)];
}

}  // namespace kp
