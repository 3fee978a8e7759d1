#pragma once
// Step 7 of the method (paper 4.2): where each part stops. Hands and CoM: slow regions of the
// speed curve separated by real motion. Feet: movements long enough to be steps, and their start
// and stop times. Every threshold is a fraction of the part's own reference speed (a percentile
// of its speed distribution), floored by a noise level, so slow and fast dances need no tuning.
#include <array>
#include <vector>

#include "analysis/analysis_result.h"
#include "analysis/parameters.h"
#include "motion/speed_curves.h"

namespace kp {

enum class RuleVariant { Default, Paper };
RuleVariant rule_variant(const Parameters& parameters);

// Each part's reference speed (m/s): the given percentile of its valid speeds.
struct SpeedScale {
  std::array<double, kPartCount> reference{};
};
SpeedScale speed_scale(const SpeedCurves& speeds, double percentile);

// Thresholds in m/s for each part (feet: stop_speed is the moving speed, peak_speed unused).
std::array<PartThresholds, kPartCount> part_thresholds(const SpeedScale& scale,
                                                       const Parameters& parameters);

// Stops of a hand or the CoM, in time order, disjoint.
// Paper: local minima below `stop`; minima with no speed above `peak` between them are one stop,
// represented by its lowest minimum (an instant).
// Default: the spans where the part is still (the flat bottom of a minimum-jerk stop, or a long
// stillness): from the speed falling below `stop` until it rises above 1.25 × `stop`
// (hysteresis against noise); time_s is the slowest frame, [start_s, end_s] the whole span.
void find_stops(const SpeedCurves& speeds, Part part, const PartThresholds& thresholds,
                RuleVariant variant, std::vector<Candidate>& out);

// One foot's movements: runs faster than `moving` whose travelled distance exceeds
// `min_distance`. Appends a Start and a Stop candidate per movement, and (when `still` is not
// null) marks still[frame] = 0 for every frame of such a movement.
void find_foot_events(const SpeedCurves& speeds, Part foot, double moving, double min_distance,
                      std::vector<Candidate>& out, std::vector<uint8_t>* still);

// Runs where still[frame] != 0 (and every curve is valid), as Still candidates.
void still_runs(const SpeedCurves& speeds, const std::vector<uint8_t>& still,
                std::vector<Candidate>& out);

}  // namespace kp
