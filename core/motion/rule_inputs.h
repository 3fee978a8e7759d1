#pragma once
// Which landmarks each speed curve of the method needs (docs/method.md, "Motion: speeds"): a hand's
// speed is measured in the body frame (waist, both shoulders, head) and needs the hand; a foot
// needs the foot; the centre of mass needs every required landmark. A partial body (a gait trial's
// legs, an upper-body model of one arm) is analysed with the curves it has; this says exactly which
// curves it lacks and why.
#include <array>
#include <string>
#include <vector>

#include "motion/body_model.h"
#include "motion/speed_curves.h"

namespace kp {

// Per part (kAllParts order), the landmarks it needs that the body lacks; empty = available.
std::array<std::vector<Landmark>, kPartCount> missing_rule_inputs(const BodyModel& body);

// "left_hand (needs left_hand, head); com (needs ...)", empty when nothing is missing.
std::string missing_rule_inputs_text(const std::array<std::vector<Landmark>, kPartCount>& missing);

}  // namespace kp
