#pragma once
// Gap filling on one point's trajectory, stored as contiguous xyz triples (frame-major), where a
// gap is a run of frames whose x is NaN.
#include <cstdint>
#include <vector>

#include "motion/motion_processing.h"

namespace kp {

struct GapCounts {
  int filled = 0;
  int left_open = 0;
};

// Fills every gap of at most max_gap_frames frames that has valid frames on both sides; marks the
// frames of the other gaps (long, or at the start or end of the take) with 1 in long_gap, which
// has one entry per frame. Returns how many gaps were filled and left open.
GapCounts fill_gaps(float* xyz, int frames, int max_gap_frames, GapFillMethod method,
                    uint8_t* long_gap);

}  // namespace kp
