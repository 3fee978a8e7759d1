#include "synth/synthetic_set.h"

#include <algorithm>
#include <array>

namespace kp::synth {

std::vector<SynthSettings> measurement_set(int count, uint64_t first_seed, double duration_s) {
  constexpr std::array<double, 4> kFps = {100.0, 120.0, 150.0, 200.0};
  constexpr std::array<double, 4> kRates = {44100.0, 32000.0, 48000.0, 22050.0};
  std::vector<SynthSettings> set;
  for (int i = 0; i < count; ++i) {
    SynthSettings s;
    s.seed = first_seed + uint64_t(i);
    s.duration_s = duration_s;
    // Tempi spread evenly over the range, in an order that does not follow the frame rates.
    const int spread = count > 1 ? (i * 7) % count : 0;
    s.bpm = 70.0 + 70.0 * (count > 1 ? double(spread) / double(count - 1) : 0.5);
    if (i % 2 == 1) {  // an accelerando of 15% that still ends within the range
      s.bpm = std::min(s.bpm, 140.0 / 1.15);
      s.accelerate_to_bpm = s.bpm * 1.15;
    }
    s.fps = kFps[std::size_t(i) % kFps.size()];
    s.sample_rate = kRates[std::size_t(i / 4) % kRates.size()];
    s.drums = i % 4 != 3;
    s.offbeat_notes = i % 5 != 4;
    s.intro_s = 1.5 * double(i % 3);
    s.intro = i % 2 == 0 ? IntroKind::Drone : IntroKind::Silence;
    s.noise_mm = 0.3 + 0.7 * double((i * 5) % std::max(1, count)) / double(std::max(1, count));
    s.gaps = 2 + i % 5;
    s.dance.decoys = 2 + i % 2;
    s.dance.jitter_s = 0.015;
    s.dance.sloppy_probability = 0.1;
    set.push_back(s);
  }
  return set;
}

}  // namespace kp::synth
