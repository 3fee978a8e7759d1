#include "synth/styled_music.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "synth/folk_voice.h"
#include "synth/instruments.h"

namespace kp::synth {
namespace {

// The same min'yo pentatonic on D as the original score (music_synth.cpp).
constexpr double kRootHz = 146.83;
constexpr std::array<int, 10> kScale = {0, 3, 5, 7, 10, 12, 15, 17, 19, 22};

double note_hz(int degree, int octave = 0) {
  return kRootHz * std::pow(2.0, kScale[std::size_t(degree)] / 12.0 + octave);
}

}  // namespace

bool uses_styled_score(const MusicSettings& s) {
  return s.style != MusicStyle::Plucked || s.beats_per_bar != 4 || s.subdivision != 2 ||
         s.swing != 0.5 || s.syncopation > 0.0;
}

AudioBuffer synthesize_styled_music(const std::vector<double>& beats, double duration_s,
                                    const MusicSettings& settings, RandomSource& random,
                                    MusicScore* score, std::vector<float>* stereo) {
  const double rate = settings.sample_rate;
  const std::size_t length = std::size_t(std::max(0.0, std::round(duration_s * rate)));
  std::vector<float> strings(length, 0.0f), drums(length, 0.0f);
  const auto sample_of = [&](double t) { return std::size_t(std::max(0.0, std::round(t * rate))); };
  if (!beats.empty() && settings.intro == IntroKind::Drone && beats.front() > 0.5)
    add_drone(strings, rate, 0, sample_of(beats.front() + 2.0), kRootHz / 2, 0.25,
              std::min(1.5, beats.front() / 2));
  MusicScore local;
  MusicScore& s = score ? *score : local;
  s = {};
  const int bar = std::clamp(settings.beats_per_bar, 1, 16);
  const int sub = std::clamp(settings.subdivision, 1, 4);
  const bool folk = settings.style == MusicStyle::FolkVoice;
  const std::size_t n = beats.size();
  const auto period = [&](std::size_t i) {
    return i + 1 < n ? beats[i + 1] - beats[i] : (i > 0 ? beats[i] - beats[i - 1] : 0.5);
  };
  // Positions of the notes between two beats, as fractions of the beat.
  std::vector<double> between;
  if (sub == 2)
    between.push_back(std::clamp(settings.swing, 0.5, 0.8));
  else
    for (int k = 1; k < sub; ++k) between.push_back(double(k) / sub);

  // Syncopation: a weak beat's note moves to the last note before it, accented.
  std::vector<char> anticipated(n, 0);
  for (std::size_t i = 1; i < n; ++i)
    if (i % std::size_t(bar) != 0 && settings.syncopation > 0 &&
        random.chance(settings.syncopation))
      anticipated[i] = 1;
  // Folk: the shamisen rests on some weak beats.
  std::vector<char> rest(n, 0);
  if (folk)
    for (std::size_t i = 1; i + 1 < n; ++i)
      if (i % std::size_t(bar) != 0 && random.chance(0.12)) rest[i] = 1;

  int degree = 4;
  std::vector<VoiceNote> voice;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = beats[i], p = period(i);
    const int in_bar = int(i % std::size_t(bar));
    const double accent = in_bar == 0 ? 1.0 : 0.8;
    degree = std::clamp(degree + random.integer(-2, 2), 0, int(kScale.size()) - 1);
    const int octave = folk ? 1 : 0;  // the shamisen above the voice
    const double ring = folk ? 0.55 : 1.2;
    // The note on the beat (absent when anticipated or resting).
    if (!anticipated[i] && !rest[i]) {
      add_pluck(strings, rate, sample_of(t), note_hz(degree, octave), 0.5 * accent, ring, random);
      s.note_onsets_s.push_back(t);
    }
    // A bass on the downbeat (and the middle of a 4/4 bar) under the plucked style.
    if (!folk && (in_bar == 0 || (bar == 4 && in_bar == 2)))
      add_pluck(strings, rate, sample_of(t), note_hz(0, -1), 0.35, 0.9, random);
    if (settings.drums) {
      const bool kick = in_bar == 0 || (bar == 4 && in_bar == 2);
      if (kick)
        add_kick(drums, rate, sample_of(t), 0.7 * accent);
      else
        add_snare(drums, rate, sample_of(t), bar == 3 ? 0.3 : 0.45, random);
      add_hat(drums, rate, sample_of(t), 0.15, random);
      for (double f : between) add_hat(drums, rate, sample_of(t + f * p), 0.12, random);
    }
    if (i + 1 >= n) continue;
    for (std::size_t k = 0; k < between.size(); ++k) {
      const double off = t + between[k] * p;
      const bool push = k + 1 == between.size() && anticipated[i + 1];
      if (!push && !settings.offbeat_notes) continue;
      const int d = std::clamp(degree + random.integer(-3, 3), 0, int(kScale.size()) - 1);
      const double level = push ? 0.55 : 0.5 * settings.offbeat_level;
      add_pluck(strings, rate, sample_of(off), note_hz(d, octave), level, folk ? 0.45 : 0.8,
                random);
      s.note_onsets_s.push_back(off);
      if (!push) s.offbeat_onsets_s.push_back(off);
    }
  }
  if (folk && n > 1) {
    // The sung line: notes of one to three beats, phrases of about two bars with a breath.
    std::size_t i = 0;
    int sung = 2;
    while (i + 1 < n) {
      const std::size_t beats_long = std::size_t(random.integer(1, 3));
      const std::size_t j = std::min(n - 1, i + beats_long);
      sung = std::clamp(sung + random.integer(-2, 2), 0, int(kScale.size()) - 1);
      // Some notes start late, off the beat, as a singer does.
      const double start =
          beats[i] + (random.chance(0.3) ? random.uniform(0.1, 0.4) * period(i) : 0.0);
      const bool breath = (i / std::size_t(2 * bar)) != (j / std::size_t(2 * bar));
      const double end = beats[j] - (breath ? 0.25 * period(j) : 0.0);
      if (end > start + 0.1) voice.push_back({start, end, note_hz(sung, 0)});
      i = j;
    }
    add_voice(strings, rate, voice, 0.8);
  }
  for (double t : settings.accents) {  // as in the original score (music_synth.cpp)
    add_kick(drums, rate, sample_of(t), 1.0);
    add_snare(drums, rate, sample_of(t), 0.6, random);
  }
  std::sort(s.note_onsets_s.begin(), s.note_onsets_s.end());
  AudioBuffer audio = mix_stems(strings, drums, rate, stereo);
  return audio;
}

}  // namespace kp::synth
