#pragma once
// What an offset estimate says (analysis/offset_estimation.h computes it): the best mapping of
// the clocks, the runner-up and how clearly the best wins. A derived result: it records the
// search that made it, and applying it is the user's decision.
#include "analysis/time_mapping.h"

namespace kp {

struct OffsetSearch {
  double centre_s = 0.0;       // the range is centre +- range_s
  double range_s = 3.0;        // at least 3 s either way
  double max_drift_ppm = 600;  // 0: offset only
  bool operator==(const OffsetSearch&) const = default;
};

struct OffsetCandidate {
  TimeMapping mapping;
  double score = 0.0;      // correlation of the stops with the onsets, relative to the best (1)
  int stops_on_beats = 0;  // stops within 40 ms of a music beat under this mapping
  bool operator==(const OffsetCandidate&) const = default;
};

struct OffsetEstimate {
  bool found = false;  // false: too few stops or no music beats to line them up with
  OffsetCandidate best;
  OffsetCandidate second;  // the best candidate at least a quarter beat from `best`
  int stops = 0;           // stops considered
  // 0..1: 1 - second's score / best's, scaled so that an even race is 0 and a clear win 1.
  double confidence = 0.0;
  bool operator==(const OffsetEstimate&) const = default;
};

}  // namespace kp
