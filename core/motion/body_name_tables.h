#pragma once
// Built-in name tables for the body model: for each naming convention, and for each landmark, the
// alternatives tried in order; an alternative is a set of names whose points are averaged.
#include <string_view>
#include <vector>

#include "motion/body_model.h"

namespace kp {

struct LandmarkNames {
  Landmark landmark;
  std::vector<std::vector<std::string_view>> alternatives;  // normalised names (see below)
};

struct NamingConvention {
  std::string_view name;
  std::vector<LandmarkNames> landmarks;
};

// Every built-in convention, most specific first.
const std::vector<NamingConvention>& naming_conventions();

// A name as the tables hold it: subject prefix ("Dancer:", "mixamorig:") removed, lower case,
// without '_', '-', '.' and blanks. "Dancer:L_FHD" -> "lfhd".
std::string normalised_point_name(std::string_view name);

}  // namespace kp
