#pragma once
// A second dancer performing the same choreography: a body of other proportions (the movements
// are retargeted: steps and heights follow the legs, wrist paths about the shoulders follow the
// arms) and a timing error of known size at every key pose (the whole body arrives early or late
// by the same amount; between key poses the dancer's clock runs linearly to catch up).
#include <vector>

#include "synth/choreography.h"
#include "synth/skeleton_rig.h"
#include "synth/synth_random.h"

namespace kp::synth {

struct SecondDancerSettings {
  BodyProportions body{1.08, 1.12, 1.05};
  double timing_error_s = 0.03;  // s.d. of the error at each key pose (truncated at 2 s.d.)
};

// The dance as the second dancer moves it, on the choreography's own clock.
Choreography retarget_choreography(const Choreography& dance, const SkeletonRig& from,
                                   const SkeletonRig& to);

// The second dancer's clock: the choreography time her body is at, at each moment of the music.
// Around each key pose (a quarter beat either side, where she stops) the map is a pure shift by
// that key pose's error, so every stop moves by exactly the error; between them it is linear.
class DancerClock {
public:
  DancerClock() = default;  // the identity
  DancerClock(const std::vector<double>& key_pose_times_s, const std::vector<double>& errors_s,
              const std::vector<double>& beats_s);
  double choreography_time(double t) const;  // t on the music's clock

private:
  std::vector<double> own_, choreography_;  // knots, both ascending
};

// The errors, one per key pose: deterministic for a given random source.
std::vector<double> key_pose_timing_errors(std::size_t key_poses,
                                           const SecondDancerSettings& settings,
                                           RandomSource& random);

}  // namespace kp::synth
