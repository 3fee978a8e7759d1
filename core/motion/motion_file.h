#pragma once
// Loading any supported capture file into a MotionClip (metres, Z-up, seconds), whatever the
// file's own units and axes. docs/method.md, "Motion": files disagree about up axis
// (Y or Z), units (mm, cm, m, CMU's 1/0.45 inch) and sometimes do not state them at all, so the
// loader reports what it found in the file and what it had to assume, and the caller (the UI)
// can override any of them.
#include <optional>
#include <string>
#include <vector>

#include "motion/motion_clip.h"

namespace kp {

struct MotionLoadOptions {
  std::optional<std::string> up_axis;     // "x", "y" or "z": the file's vertical axis
  std::optional<double> units_to_metres;  // multiply file coordinates by this to get metres
  std::optional<double> frame_rate;       // frames per second (overrides the file's)
  std::string skeleton_path;              // the ASF for an AMC; empty = CMU naming beside it
};

// What the loader found. `*_stated` is true when the file said so itself (a C3D POINT:UNITS, an
// ASF :units section, a CSV comment, a BVH Frame Time); false when it was guessed from the data
// (body height, spread along each axis) or taken from a convention of the format. `*_overridden`
// is true when MotionLoadOptions supplied the value. A stated up axis that the data plainly
// contradicts (the body's extent along it much smaller than along another axis, as in old Phoenix
// files) is replaced by the data's and a note says so.
struct MotionFileInfo {
  std::string format;  // "c3d", "bvh", "asf/amc", "csv", "tsv"
  std::string up_axis = "z";
  bool up_axis_stated = false;
  bool up_axis_overridden = false;
  double units_to_metres = 1.0;
  std::string units_label;  // "mm", "cm", "m", "in/0.45", ... as found or assumed
  bool units_stated = false;
  bool units_overridden = false;
  double frame_rate = 0.0;
  bool frame_rate_stated = false;
  bool frame_rate_overridden = false;
  std::string skeleton_path;       // the ASF actually used (AMC only)
  std::vector<std::string> notes;  // what a careful read skipped or repaired, for the user
};

// Reads path, choosing the reader by extension (.c3d .bvh .amc .csv .tsv .txt, case-insensitive).
// Throws FileError (file, position, reason) on anything it cannot read.
MotionClip load_motion(const std::string& path, const MotionLoadOptions& options = {},
                       MotionFileInfo* info = nullptr);

// The file types load_motion accepts, as lower-case extensions with the dot (".c3d", ...).
const std::vector<std::string>& motion_file_extensions();

}  // namespace kp
