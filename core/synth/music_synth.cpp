#include "synth/music_synth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "synth/instruments.h"
#include "synth/styled_music.h"

namespace kp::synth {
namespace {

// A min'yo (Japanese folk) pentatonic on D: D F G A C, over two octaves.
constexpr double kRootHz = 146.83;
constexpr std::array<int, 10> kScaleSemitones = {0, 3, 5, 7, 10, 12, 15, 17, 19, 22};

double scale_note(int degree) {
  return kRootHz * std::pow(2.0, kScaleSemitones[std::size_t(degree)] / 12.0);
}

}  // namespace

AudioBuffer synthesize_music(const std::vector<double>& beats, double duration_s,
                             const MusicSettings& settings, RandomSource& random, MusicScore* score,
                             std::vector<float>* stereo) {
  if (!(settings.sample_rate >= 8000.0 && settings.sample_rate <= 192000.0))
    throw std::invalid_argument("sample rate must lie between 8000 and 192000 Hz");
  if (uses_styled_score(settings))
    return synthesize_styled_music(beats, duration_s, settings, random, score, stereo);
  const double rate = settings.sample_rate;
  const std::size_t length = std::size_t(std::max(0.0, std::round(duration_s * rate)));
  // Two stems, strings (with the drone) and drums, mixed at the end.
  std::vector<float> out(length, 0.0f), drums(length, 0.0f);
  const auto sample_of = [&](double t) { return std::size_t(std::max(0.0, std::round(t * rate))); };

  if (!beats.empty() && settings.intro == IntroKind::Drone && beats.front() > 0.5) {
    // The drone swells in over the intro and fades under the first bars.
    add_drone(out, rate, 0, sample_of(beats.front() + 2.0), kRootHz / 2, 0.25,
              std::min(1.5, beats.front() / 2));
  }
  MusicScore local;
  MusicScore& s = score ? *score : local;
  s = {};
  int degree = 4;
  const int bar = std::max(1, settings.beats_per_bar);
  for (std::size_t i = 0; i < beats.size(); ++i) {
    const double t = beats[i];
    const double period =
        i + 1 < beats.size() ? beats[i + 1] - t : (i > 0 ? t - beats[i - 1] : 0.5);
    const int in_bar = int(i % std::size_t(bar));
    // A melody that wanders by small steps over the scale.
    degree = std::clamp(degree + random.integer(-2, 2), 0, int(kScaleSemitones.size()) - 1);
    const double accent = in_bar == 0 ? 1.0 : 0.8;
    add_pluck(out, rate, sample_of(t), scale_note(degree), 0.5 * accent, 1.2, random);
    s.note_onsets_s.push_back(t);
    if (settings.drums) {
      if (in_bar % 2 == 0)
        add_kick(drums, rate, sample_of(t), 0.7 * accent);
      else
        add_snare(drums, rate, sample_of(t), 0.45, random);
      add_hat(drums, rate, sample_of(t), 0.15, random);
      add_hat(drums, rate, sample_of(t + period / 2), 0.12, random);
    }
    if (settings.offbeat_notes && i + 1 < beats.size()) {
      const double off = t + period / 2;
      const int d = std::clamp(degree + random.integer(-3, 3), 0, int(kScaleSemitones.size()) - 1);
      add_pluck(out, rate, sample_of(off), scale_note(d), 0.5 * settings.offbeat_level, 0.8,
                random);
      s.note_onsets_s.push_back(off);
      s.offbeat_onsets_s.push_back(off);
    }
  }
  for (double t : settings.accents) {
    add_kick(drums, rate, sample_of(t), 1.0);
    add_snare(drums, rate, sample_of(t), 0.6, random);
  }
  return mix_stems(out, drums, rate, stereo);
}

AudioBuffer mix_stems(const std::vector<float>& out, const std::vector<float>& drums,
                      double sample_rate, std::vector<float>* stereo) {
  AudioBuffer audio;
  audio.sample_rate = sample_rate;
  audio.source_channels = 1;
  const std::size_t length = out.size();
  constexpr float kNear = 1.0f, kFar = 0.75f;
  float peak = 0.0f;
  for (std::size_t i = 0; i < length; ++i)
    peak = std::max({peak, std::abs(kNear * out[i] + kFar * drums[i]),
                     std::abs(kFar * out[i] + kNear * drums[i])});
  const float gain = peak > 0.0f ? 0.9f / peak : 1.0f;
  if (stereo) stereo->resize(2 * length);
  audio.samples.resize(length);
  for (std::size_t i = 0; i < length; ++i) {
    const float left = gain * (kNear * out[i] + kFar * drums[i]);
    const float right = gain * (kFar * out[i] + kNear * drums[i]);
    if (stereo) {
      (*stereo)[2 * i] = left;
      (*stereo)[2 * i + 1] = right;
    }
    audio.samples[i] = 0.5f * (left + right);
  }
  return audio;
}

}  // namespace kp::synth
