#pragma once
// Writes a MotionClip as a C3D file (c3d.org specification) that other readers accept (py-c3d's
// and ezc3d's consistency checks hold; tests/core/motion/c3d_spec_reading.h reads it
// independently): Intel processor type, float point data, millimetres, POINT:LABELS /
// DESCRIPTIONS / RATE / SCALE / UNITS / DATA_START; no analog data, so header word 10 and
// ANALOG:RATE are 0; the clip's events in the EVENT group (and the header's event block for the
// first 18). Valid points have residual 0.0, gaps (NaN) are invalid points (residual -1). The
// frames keep the source's numbers (clip.first_frame: header words 4-5 and
// TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD, which also hold more than 65,535 frames), and
// SOURCE:FILE / SOURCE:FRAMES record the source file's name and that frame range. When the
// clip's source is a C3D file, its SUBJECTS, SEG and EVENT_CONTEXT groups are carried over
// (FORCE_PLATFORM is not: it belongs with analog data). The file is written atomically; throws
// FileError on failure.
#include <string>

#include "motion/motion_clip.h"

namespace kp {

void write_c3d(const std::string& path, const MotionClip& clip);

}  // namespace kp
