#pragma once
// A suggested body mapping for a capture: the name tables first (body_name_tables.h), then the
// geometry for what they leave unmapped (markers named Channel101...). The geometry reads a
// standing body from the markers' heights over the floor and their side from the body's width
// axis, with forward (and so left) taken from the feet (a toe is ahead of its ankle) or else the
// walking direction. A body shorter than 1.2 m is legs only (a gait trial): only its feet are
// suggested. The rules:
//   head      the markers near the top of the body (median height >= 90 % of it) and near its
//             middle (shoulder markers of a body without head markers are not);
//   feet      the markers near the floor (<= 12 %), each rigid group (one foot) by its side;
//   shoulders per side, the highest marker above 70 % of the height away from the middle;
//   waist     the markers of the pelvis band (45-65 %) that keep their height and move as one;
//   hands     per side, the marker above 30 % whose height over the waist varies most.
// (Markers "move as one" when their distances stay within 3 cm.)
// A suggestion is for a person to check (the mapping dialog, `keypose mapping`): it is never
// applied to an analysis without being accepted.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "motion/body_mapping.h"
#include "motion/motion_clip.h"

namespace kp {

struct MappingSuggestion {
  BodyMapping mapping;
  // Per landmark, where its labels come from: "names: Vicon Plug-in Gait / CMU markers",
  // "geometry: ...", or empty when not found.
  std::array<std::string, kLandmarkCount> source;
  std::vector<Landmark> missing;  // required landmarks neither way found
  bool from_names_only = false;   // every required landmark came from a name table
};

// For one subject (its prefix, "" for labels without one); null: the subject the name tables
// map best, else the one with the most markers.
MappingSuggestion suggest_body_mapping(const MotionClip& clip,
                                       const std::string* subject = nullptr);

// What `keypose mapping` prints: the mapping (a valid mapping file as it stands) with, for the
// person who edits it, the file's labels per subject, where each landmark came from and what is
// still missing.
nlohmann::json suggestion_to_json(const MotionClip& clip, const MappingSuggestion& suggestion);

// The geometric part alone, for the landmarks suggestion.mapping does not have yet (clip in metres,
// Z up). Fills suggestion.mapping and suggestion.source for what it finds.
void suggest_from_geometry(const MotionClip& clip, const std::string& subject,
                           MappingSuggestion& suggestion);

}  // namespace kp
