#pragma once
// The five speed curves the method works on (docs/method.md): both hands in the body-centred
// frame, both feet and the centre of mass in the world frame. m/s, one value per motion frame.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace kp {

enum class Part : int { LeftHand = 0, RightHand, LeftFoot, RightFoot, Com };
inline constexpr int kPartCount = 5;
inline constexpr std::array<Part, kPartCount> kAllParts = {
    Part::LeftHand, Part::RightHand, Part::LeftFoot, Part::RightFoot, Part::Com};

inline constexpr std::string_view part_key(Part p) {
  constexpr std::array<std::string_view, kPartCount> keys = {"left_hand", "right_hand", "left_foot",
                                                             "right_foot", "com"};
  return keys[int(p)];
}

struct SpeedCurve {
  std::vector<float> speed;    // m/s
  std::vector<uint8_t> valid;  // 0 inside a long (unfilled) gap: no candidate may come from there
};

struct SpeedCurves {
  double frame_rate = 0.0;
  double start_time_s = 0.0;  // motion-clock time of sample 0
  int frame_count = 0;
  std::array<SpeedCurve, kPartCount> parts;

  const SpeedCurve& operator[](Part p) const { return parts[int(p)]; }
  SpeedCurve& operator[](Part p) { return parts[int(p)]; }
  double time(int frame) const { return start_time_s + frame / frame_rate; }
};

}  // namespace kp
