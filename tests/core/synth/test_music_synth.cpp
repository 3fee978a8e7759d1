// The built-in synthesizer: notes start on their exact samples at every sample rate, the intro
// has no onsets, the plucked string has the pitch asked for, and the WAV reads back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "audio/audio_file.h"
#include "synth/instruments.h"
#include "synth/music_synth.h"
#include "synth/stereo_wav.h"
#include "synth/tempo_map.h"

namespace kp::synth {
namespace {

// Energy of the first difference (an attack is broadband) over [from, from + length).
double attack_energy(const std::vector<float>& x, std::ptrdiff_t from, std::ptrdiff_t length) {
  double e = 0.0;
  for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(from, 1);
       i < std::min<std::ptrdiff_t>(from + length, std::ptrdiff_t(x.size())); ++i) {
    const double d = double(x[std::size_t(i)]) - x[std::size_t(i - 1)];
    e += d * d;
  }
  return e;
}

struct Case {
  double sample_rate;
  bool drums;
  bool accelerate;
};

class MusicAtRate : public ::testing::TestWithParam<Case> {};

TEST_P(MusicAtRate, EveryBeatStartsANoteOnItsSample) {
  const Case c = GetParam();
  const TempoMap map =
      c.accelerate ? TempoMap::ramp(90.0, 130.0, 1.0, 20.0) : TempoMap::constant(117.0);
  const auto beats = map.beat_times(1.0, 19.0);
  MusicSettings settings;
  settings.sample_rate = c.sample_rate;
  settings.drums = c.drums;
  settings.intro = IntroKind::Silence;
  RandomSource random(11);
  MusicScore score;
  const AudioBuffer audio = synthesize_music(beats, 20.0, settings, random, &score);
  ASSERT_EQ(audio.samples.size(), std::size_t(std::lround(20.0 * c.sample_rate)));
  EXPECT_EQ(audio.sample_rate, c.sample_rate);

  // Silence until the first beat's sample, sound from it on.
  const auto first =
      std::find_if(audio.samples.begin(), audio.samples.end(), [](float v) { return v != 0.0f; });
  EXPECT_EQ(first - audio.samples.begin(), std::lround(beats[0] * c.sample_rate));

  // At every beat the broadband energy jumps: 3 ms after the beat's sample against 3 ms before.
  const auto w = std::ptrdiff_t(0.003 * c.sample_rate);
  for (std::size_t k = 1; k < beats.size(); ++k) {
    const auto at = std::ptrdiff_t(std::lround(beats[k] * c.sample_rate));
    const double before = attack_energy(audio.samples, at - w, w);
    const double after = attack_energy(audio.samples, at, w);
    EXPECT_GT(after, 4.0 * before) << "beat " << k << " at " << beats[k] << " s";
    // ... and it is not one sample late: the jump starts exactly there.
    EXPECT_GT(attack_energy(audio.samples, at, 2), 4.0 * attack_energy(audio.samples, at - 2, 2))
        << "beat " << k;
  }
  // Off-beat notes sit half way between beats.
  ASSERT_EQ(score.offbeat_onsets_s.size(), beats.size() - 1);
  for (std::size_t k = 0; k + 1 < beats.size(); ++k)
    EXPECT_NEAR(score.offbeat_onsets_s[k], 0.5 * (beats[k] + beats[k + 1]), 1e-12);
  const float peak = *std::max_element(audio.samples.begin(), audio.samples.end(),
                                       [](float a, float b) { return std::abs(a) < std::abs(b); });
  EXPECT_LE(std::abs(peak), 0.9f);
  EXPECT_GT(std::abs(peak), 0.5f);
}

INSTANTIATE_TEST_SUITE_P(Rates, MusicAtRate,
                         ::testing::Values(Case{22050, true, false}, Case{32000, false, false},
                                           Case{44100, true, true}, Case{48000, false, true},
                                           Case{96000, true, false}));

TEST(MusicSynth, DroneIntroHasNoOnsetsBeforeTheFirstBeat) {
  const auto beats = TempoMap::constant(100.0).beat_times(4.0, 11.0);
  MusicSettings settings;
  settings.intro = IntroKind::Drone;
  RandomSource random(3);
  const AudioBuffer audio = synthesize_music(beats, 12.0, settings, random);
  const double rate = audio.sample_rate;
  const auto w = std::ptrdiff_t(0.005 * rate);
  double intro_max = 0.0, intro_rms = 0.0;
  for (std::ptrdiff_t at = 0; at + w < std::ptrdiff_t(3.9 * rate); at += w)
    intro_max = std::max(intro_max, attack_energy(audio.samples, at, w));
  for (std::ptrdiff_t i = std::ptrdiff_t(1.5 * rate); i < std::ptrdiff_t(3.5 * rate); ++i)
    intro_rms += double(audio.samples[std::size_t(i)]) * audio.samples[std::size_t(i)];
  EXPECT_GT(intro_rms, 0.0) << "the drone is audible";
  std::vector<double> at_beats;
  for (double b : beats) at_beats.push_back(attack_energy(audio.samples, std::lround(b * rate), w));
  std::sort(at_beats.begin(), at_beats.end());
  EXPECT_LT(intro_max, 0.02 * at_beats[at_beats.size() / 2]);
}

TEST(MusicSynth, PluckedStringHasTheRequestedPitchAtAnyRate) {
  for (double rate : {22050.0, 32000.0, 44100.0, 48000.0}) {
    for (double f : {146.83, 220.0, 440.0}) {
      std::vector<float> x(std::size_t(rate * 0.5), 0.0f);
      RandomSource random(5);
      add_pluck(x, rate, 0, f, 0.5, 1.0, random);
      // The autocorrelation peak near the expected period, refined by a parabola.
      const auto r = [&](int lag) {
        double s = 0.0;
        for (std::size_t i = std::size_t(0.05 * rate); i + std::size_t(lag) < x.size(); ++i)
          s += double(x[i]) * x[i + std::size_t(lag)];
        return s;
      };
      const int expected = int(rate / f);
      int best = expected - 3;
      for (int lag = expected - 3; lag <= expected + 3; ++lag)
        if (r(lag) > r(best)) best = lag;
      const double a = r(best - 1), b = r(best), c = r(best + 1);
      const double period = best + 0.5 * (a - c) / (a - 2 * b + c);
      EXPECT_NEAR(rate / period, f, f * 0.003) << rate << " Hz, " << f << " Hz";
    }
  }
}

TEST(MusicSynth, WavFileReadsBackWithItsRateAndLength) {
  const auto beats = TempoMap::constant(120.0).beat_times(0.5, 4.0);
  MusicSettings settings;
  settings.sample_rate = 32000;
  RandomSource random(8);
  const AudioBuffer audio = synthesize_music(beats, 4.5, settings, random);
  const auto path = (std::filesystem::temp_directory_path() / "kp_synth_music.wav").string();
  write_wav(path, audio);
  const AudioBuffer back = load_audio(path);
  EXPECT_EQ(back.sample_rate, 32000.0);
  ASSERT_EQ(back.samples.size(), audio.samples.size());
  for (std::size_t i = 0; i < audio.samples.size(); i += 97)
    EXPECT_NEAR(back.samples[i], audio.samples[i], 1.0 / 32000.0);
  std::filesystem::remove(path);
}

TEST(MusicSynth, StereoFileMixesToTheMonoBufferWhenRead) {
  const auto beats = TempoMap::constant(100.0).beat_times(0.5, 5.0);
  RandomSource random(4);
  std::vector<float> stereo;
  const AudioBuffer mono = synthesize_music(beats, 6.0, MusicSettings{}, random, nullptr, &stereo);
  ASSERT_EQ(stereo.size(), 2 * mono.samples.size());
  float peak = 0.0f;
  double difference = 0.0;
  for (std::size_t i = 0; i < mono.samples.size(); ++i) {
    EXPECT_FLOAT_EQ(mono.samples[i], 0.5f * (stereo[2 * i] + stereo[2 * i + 1]));
    peak = std::max({peak, std::abs(stereo[2 * i]), std::abs(stereo[2 * i + 1])});
    difference += std::abs(stereo[2 * i] - stereo[2 * i + 1]);
  }
  EXPECT_NEAR(peak, 0.9f, 1e-4f);
  EXPECT_GT(difference / double(mono.samples.size()), 0.005);  // two different channels
  const auto path = (std::filesystem::temp_directory_path() / "kp_synth_stereo.wav").string();
  write_stereo_wav(path, stereo, mono.sample_rate);
  const AudioBuffer back = load_audio(path);
  EXPECT_EQ(back.source_channels, 2);
  ASSERT_EQ(back.samples.size(), mono.samples.size());
  for (std::size_t i = 0; i < mono.samples.size(); i += 31)
    EXPECT_NEAR(back.samples[i], mono.samples[i], 1e-4);
  std::filesystem::remove(path);
}

TEST(MusicSynth, RejectsAbsurdSampleRates) {
  RandomSource random(1);
  EXPECT_THROW(synthesize_music({0.5}, 1.0, MusicSettings{.sample_rate = 1000}, random),
               std::invalid_argument);
}

}  // namespace
}  // namespace kp::synth
