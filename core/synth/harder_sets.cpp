#include "synth/harder_sets.h"

#include <algorithm>
#include <array>

namespace kp::synth {
namespace {

constexpr std::array<double, 4> kFps = {100.0, 120.0, 150.0, 200.0};
constexpr std::array<double, 4> kRates = {44100.0, 32000.0, 48000.0, 22050.0};

// i-th of `count` values spread evenly over [lo, hi], in an order unrelated to i's other uses.
double spread(int i, int count, double lo, double hi) {
  if (count <= 1) return 0.5 * (lo + hi);
  const int k = (i * 7 + 3) % count;
  return lo + (hi - lo) * double(k) / double(count - 1);
}

SynthSettings common(int i, int count, uint64_t first_seed, double duration_s) {
  SynthSettings s;
  s.seed = first_seed + uint64_t(i);
  s.duration_s = duration_s;
  s.fps = kFps[std::size_t(i) % kFps.size()];
  s.sample_rate = kRates[std::size_t(i / 3) % kRates.size()];
  s.intro_s = 1.5 + 1.5 * double(i % 2);
  s.intro = (i / 2) % 2 == 0 ? IntroKind::Drone : IntroKind::Silence;
  s.noise_mm = 0.3 + 0.7 * double((i * 5) % std::max(1, count)) / double(std::max(1, count));
  s.gaps = 2 + i % 3;
  s.dance.jitter_s = 0.015;
  (void)count;
  return s;
}

// The i-th continuous dancer of the harder sets (synth/continuous_dance.h), its tempo spread over
// [min_bpm, max_bpm], over music by i % 4: plucked with drums, plucked without, a folk voice
// without drums, a waltz.
SynthSettings continuous_dancer(int i, int count, uint64_t first_seed, double duration_s,
                                double min_bpm, double max_bpm) {
  SynthSettings s = common(i, count, first_seed, duration_s);
  s.bpm = spread(i, count, min_bpm, max_bpm);
  s.dance.continuous = true;
  s.dance.decoys = 0;
  s.dance.stop_every_beats = 8;
  s.dance.phrase_min_beats = 2;
  s.dance.phrase_max_beats = 4;
  s.dance.hold_max_s = 0.45;
  switch (i % 4) {
    case 0:
      break;
    case 1:
      s.drums = false;
      break;
    case 2:
      s.style = MusicStyle::FolkVoice;
      s.drums = false;
      s.offbeat_level = 0.7;
      break;
    case 3:
      s.beats_per_bar = 3;
      s.dance.stop_every_beats = 6;
      break;
  }
  return s;
}

}  // namespace

const char* harder_music_kind(int index) {
  static constexpr std::array<const char*, 8> kKinds = {
      "loud off-beats", "loud off-beats, no drums", "syncopated", "swing", "3/4", "6/8, no drums",
      "folk voice",     "folk voice, rubato"};
  return kKinds[std::size_t(index) % kKinds.size()];
}

std::vector<SynthSettings> harder_music_set(int count, uint64_t first_seed, double duration_s) {
  std::vector<SynthSettings> set;
  for (int i = 0; i < count; ++i) {
    SynthSettings s = common(i, count, first_seed, duration_s);
    s.bpm = spread(i, count, 70.0, 140.0);
    switch (i % 8) {
      case 0:  // reggae/ska-like: chords on the off-beats, louder than the beat
      case 1:
        s.offbeat_level = 1.5 + 0.5 * double(i % 3) / 2.0;
        s.drums = i % 8 == 0;
        s.bpm = spread(i, count, 95.0, 140.0);
        break;
      case 2:
        s.syncopation = 0.5;
        break;
      case 3:
        s.swing = 0.62 + 0.05 * double(i % 2);
        break;
      case 4:  // a waltz
        s.beats_per_bar = 3;
        s.bpm = spread(i, count, 80.0, 170.0);
        break;
      case 5:  // 6/8: two dotted-quarter beats a bar, three notes to each
        s.beats_per_bar = 2;
        s.subdivision = 3;
        s.drums = false;
        s.bpm = spread(i, count, 62.0, 95.0);
        break;
      case 6:
      case 7:
        s.style = MusicStyle::FolkVoice;
        s.drums = false;
        s.beats_per_bar = i % 16 < 8 ? 4 : 2;
        s.offbeat_level = 0.7;
        s.bpm = spread(i, count, 70.0, 125.0);
        if (i % 8 == 7) s.rubato = 0.06 + 0.04 * double(i % 3) / 2.0;
        break;
    }
    set.push_back(s);
  }
  return set;
}

std::vector<SynthSettings> continuous_dance_set(int count, uint64_t first_seed, double duration_s) {
  std::vector<SynthSettings> set;
  for (int i = 0; i < count; ++i)
    set.push_back(continuous_dancer(i, count, first_seed, duration_s, 80.0, 130.0));
  return set;
}

std::vector<SynthSettings> seldom_stopping_set(int count, uint64_t first_seed, double duration_s) {
  std::vector<SynthSettings> set;
  for (int i = 0; i < count; ++i) {
    SynthSettings s = continuous_dancer(i, count, first_seed, duration_s, 110.0, 140.0);
    s.dance.stop_every_beats = s.beats_per_bar == 3 ? 24 : 32;
    s.dance.dip_min = 0.25;
    s.dance.dip_max = 0.5;
    s.dance.jitter_s = 0.025;
    s.dance.bounce_m = 0.015 + 0.02 * double(i % 3) / 2.0;
    set.push_back(s);
  }
  return set;
}

}  // namespace kp::synth
