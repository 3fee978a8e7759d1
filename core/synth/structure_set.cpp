#include "synth/structure_set.h"

#include <algorithm>
#include <array>

namespace kp::synth {

std::vector<SynthSettings> phrase_set(int count, uint64_t first_seed, PhraseSetKind kind,
                                      double duration_s) {
  constexpr std::array<double, 4> kFps = {120.0, 100.0, 200.0, 150.0};
  std::vector<SynthSettings> set;
  for (int i = 0; i < count; ++i) {
    SynthSettings s;
    s.seed = first_seed + uint64_t(i);
    s.duration_s = duration_s;
    const int spread = count > 1 ? (i * 3) % count : 0;
    s.bpm = 80.0 + 50.0 * (count > 1 ? double(spread) / double(count - 1) : 0.5);
    if (kind == PhraseSetKind::Drifting) {
      s.bpm = std::min(s.bpm, 130.0 / 1.15);
      s.accelerate_to_bpm = s.bpm * 1.15;
    }
    s.fps = kFps[std::size_t(i) % kFps.size()];
    s.sample_rate = 22050.0;
    s.intro_s = 1.5 + 0.5 * double(i % 3);
    s.noise_mm = 0.3 + 0.7 * double(i % 4) / 3.0;
    s.gaps = 2 + i % 3;
    s.dance.jitter_s = 0.015;
    s.dance.phrase_min_beats = 2;
    s.dance.phrase_max_beats = 4;
    PhraseSettings phrases;
    phrases.phrase_count = 3 + i % 2;
    phrases.moves_min = 2;
    phrases.moves_max = 3;
    phrases.mirror_probability = 0.35;
    s.phrases = phrases;
    set.push_back(s);
  }
  return set;
}

std::vector<std::pair<SynthSettings, SynthSettings>> comparison_set(int count, uint64_t first_seed,
                                                                    double duration_s) {
  std::vector<std::pair<SynthSettings, SynthSettings>> pairs;
  for (const SynthSettings& a : phrase_set(count, first_seed, PhraseSetKind::Steady, duration_s)) {
    SynthSettings b = a;
    b.second_dancer = SecondDancerSettings{};
    pairs.push_back({a, b});
  }
  return pairs;
}

}  // namespace kp::synth
