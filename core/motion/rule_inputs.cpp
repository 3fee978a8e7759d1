#include "motion/rule_inputs.h"

namespace kp {

std::array<std::vector<Landmark>, kPartCount> missing_rule_inputs(const BodyModel& body) {
  using L = Landmark;
  std::array<std::vector<Landmark>, kPartCount> missing;
  auto need = [&](Part part, std::initializer_list<Landmark> landmarks) {
    for (Landmark l : landmarks)
      if (!body.has(l)) missing[std::size_t(part)].push_back(l);
  };
  need(Part::LeftHand, {L::LeftHand, L::Waist, L::LeftShoulder, L::RightShoulder, L::Head});
  need(Part::RightHand, {L::RightHand, L::Waist, L::LeftShoulder, L::RightShoulder, L::Head});
  need(Part::LeftFoot, {L::LeftFoot});
  need(Part::RightFoot, {L::RightFoot});
  need(Part::Com, {L::LeftHand, L::RightHand, L::LeftFoot, L::RightFoot, L::Waist, L::LeftShoulder,
                   L::RightShoulder, L::Head});
  return missing;
}

std::string missing_rule_inputs_text(const std::array<std::vector<Landmark>, kPartCount>& missing) {
  std::string text;
  for (Part p : kAllParts) {
    const std::vector<Landmark>& m = missing[std::size_t(p)];
    if (m.empty()) continue;
    if (!text.empty()) text += "; ";
    text += std::string(part_key(p)) + " (needs ";
    for (std::size_t i = 0; i < m.size(); ++i)
      text += (i ? ", " : "") + std::string(landmark_key(m[i]));
    text += ")";
  }
  return text;
}

}  // namespace kp
