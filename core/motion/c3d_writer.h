#pragma once
// Writes a MotionClip as a C3D file (c3d.org specification): Intel processor type, float point
// data, no analog data, millimetres, POINT:LABELS / RATE / SCALE / UNITS / DATA_START, the clip's
// events in the EVENT group (and the header's event block for the first 18). Gaps (NaN) are
// written as invalid points (residual -1). More than 65,535 frames go in TRIAL:ACTUAL_START_FIELD
// / ACTUAL_END_FIELD. The file is written atomically; throws FileError on failure.
#include <string>

#include "motion/motion_clip.h"

namespace kp {

void write_c3d(const std::string& path, const MotionClip& clip);

}  // namespace kp
