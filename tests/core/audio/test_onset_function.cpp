// The spectrogram and the onset function D(t) (paper eq. 1-2) against direct computations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "audio/audio_analysis.h"
#include "audio/onset_function.h"
#include "audio/spectrogram.h"
#include "synthetic_music.h"

namespace {

// eq. 1-2 written out as literally as possible, in double.
double literal_d(const std::vector<float>& prev, const std::vector<float>& cur,
                 const std::vector<float>& next) {
  const int bins = int(cur.size());
  double sum = 0.0;
  for (int f = 0; f < bins; ++f) {
    double p = prev[f];
    if (f - 1 >= 0) p = std::max(p, double(prev[f - 1]));
    if (f + 1 < bins) p = std::max(p, double(prev[f + 1]));
    if (std::min(cur[f], next[f]) >= p) sum += std::max(cur[f], next[f]) - p;
  }
  return sum;
}

TEST(OnsetFunction, MatchesTheLiteralEquationsForEverySize) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int bins : {1, 2, 3, 4, 5, 7, 8, 9, 16, 255, 256, 257, 513, 1025}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<float> prev(bins), cur(bins), next(bins);
      // Mostly rising rows so that the condition is met often, but not always.
      for (int f = 0; f < bins; ++f) {
        prev[f] = u(rng);
        cur[f] = prev[f] + u(rng) - 0.3f;
        next[f] = cur[f] + u(rng) - 0.4f;
      }
      const double expected = literal_d(prev, cur, next);
      EXPECT_NEAR(kp::onset_sum(prev.data(), cur.data(), next.data(), bins), expected,
                  1e-5 * (1.0 + expected))
          << bins << " bins";
    }
  }
}

TEST(OnsetFunction, HandWorkedExample) {
  // Bin 0: prev max(1, 0) = 1; cur 3, next 2: min 2 >= 1 -> 3 - 1 = 2.
  // Bin 1: prev max(0, 1, 4) = 4; cur 5, next 6: min 5 >= 4 -> 6 - 4 = 2.
  // Bin 2: prev max(4, 0) = 4; cur 9, next 3: min 3 < 4 -> 0.
  const std::vector<float> prev{1, 0, 4}, cur{3, 5, 9}, next{2, 6, 3};
  EXPECT_FLOAT_EQ(kp::onset_sum(prev.data(), cur.data(), next.data(), 3), 4.0f);
  // Silence and a constant sound have no onsets.
  const std::vector<float> zero{0, 0, 0}, flat{2, 2, 2};
  EXPECT_EQ(kp::onset_sum(zero.data(), zero.data(), zero.data(), 3), 0.0f);
  EXPECT_EQ(kp::onset_sum(flat.data(), flat.data(), flat.data(), 3), 0.0f);
}

kp::AudioBuffer noise_bursts(double rate) {
  kp::testing::PieceSpec s;
  s.rate = rate;
  s.duration_s = 6.0;
  s.bpm_start = s.bpm_end = 120.0;
  return kp::testing::make_piece(s).audio;
}

TEST(Spectrogram, FusedOnsetFunctionEqualsTheOneFromTheStoredSpectrogram) {
  const kp::AudioBuffer audio = noise_bursts(32000);
  kp::StftSettings settings;
  settings.stored_max_hz = 0.0;  // keep every bin
  const kp::StftResult r = kp::compute_stft_onsets(audio, settings);
  ASSERT_EQ(r.spectrogram.bins, 513);
  const kp::OnsetFunction d = kp::onset_function(r.spectrogram, settings.hop, audio.sample_rate);
  ASSERT_EQ(d.values.size(), r.onset.values.size());
  EXPECT_DOUBLE_EQ(d.first_time_s, r.onset.first_time_s);
  double peak = 0.0;
  for (std::size_t i = 0; i < d.values.size(); ++i) {
    EXPECT_NEAR(r.onset.values[i], d.values[i], 1e-6 * (1.0 + d.values[i]));
    peak = std::max(peak, double(d.values[i]));
  }
  EXPECT_GT(peak, 0.01);  // the piece has onsets: the comparison is not between zeros
}

TEST(Spectrogram, OneOrTwoThreadsGiveTheSameResult) {
  const kp::AudioBuffer audio = noise_bursts(44100);
  kp::StftSettings one, two;
  one.threads = 1;
  two.threads = 2;
  const kp::StftResult a = kp::compute_stft_onsets(audio, one),
                       b = kp::compute_stft_onsets(audio, two);
  EXPECT_EQ(a.onset.values, b.onset.values);
  EXPECT_EQ(a.spectrogram.power, b.spectrogram.power);
  EXPECT_EQ(a.low_power, b.low_power);
}

// A piece longer than the STFT's read chunk (2 M samples): a sink hears every stored frame once,
// in order and in chunks, with the values the stored spectrogram has; the rest is unchanged.
TEST(Spectrogram, ASinkGetsThePowerInOrderedChunksAndNothingIsStored) {
  const kp::AudioBuffer audio = noise_bursts(400000);  // 6 s: 2.4 M samples
  const kp::StftResult whole = kp::compute_stft_onsets(audio, {});
  kp::StftSettings streamed;
  std::vector<float> power;
  int chunks = 0;
  streamed.power_sink = [&](const kp::Spectrogram& shape, const kp::PowerChunk& chunk) {
    EXPECT_EQ(std::size_t(chunk.first) * std::size_t(shape.bins), power.size());
    EXPECT_GT(chunk.count, 0);
    EXPECT_EQ(shape.frames, whole.spectrogram.frames);
    EXPECT_EQ(shape.bins, whole.spectrogram.bins);
    power.insert(power.end(), chunk.power, chunk.power + chunk.count * shape.bins);
    ++chunks;
  };
  const kp::StftResult r = kp::compute_stft_onsets(audio, streamed);
  EXPECT_GE(chunks, 2);
  EXPECT_TRUE(r.spectrogram.power.empty());
  EXPECT_EQ(power, whole.spectrogram.power);
  EXPECT_EQ(r.onset.values, whole.onset.values);
  EXPECT_EQ(r.low_power, whole.low_power);
}

TEST(Spectrogram, FrameTimeIsTheWindowCentre) {
  // A click exactly at the centre of frame 40: that frame has the most power, its neighbours
  // (a hop either side) equal, smaller amounts.
  for (double rate : {22050.0, 48000.0}) {
    kp::AudioBuffer audio;
    audio.sample_rate = rate;
    audio.samples.assign(256 * 100, 0.0f);
    audio.samples[256 * 40] = 1.0f;
    const kp::StftResult r = kp::compute_stft_onsets(audio, {});
    ASSERT_EQ(r.spectrogram.frames, 100);
    EXPECT_DOUBLE_EQ(r.spectrogram.frame_time(40), 256.0 * 40 / rate);
    EXPECT_DOUBLE_EQ(r.spectrogram.frame_rate, rate / 256.0);
    auto total = [&](int frame) { return r.frame_power[std::size_t(frame)]; };
    EXPECT_GT(total(40), total(39));
    EXPECT_GT(total(40), total(41));
    EXPECT_NEAR(total(39), total(41), 1e-4 * total(40));
  }
}

TEST(Spectrogram, StoresBinsUpToTheDisplayLimitAndAFullScaleSineNearOne) {
  kp::AudioBuffer audio;
  audio.sample_rate = 44100;
  for (int i = 0; i < 44100; ++i)
    audio.samples.push_back(float(std::sin(2 * M_PI * 1000.0 * i / 44100.0)));
  kp::StftSettings settings;
  settings.stored_max_hz = 3000.0;
  const kp::StftResult r = kp::compute_stft_onsets(audio, settings);
  EXPECT_NEAR(r.spectrogram.bin_hz, 44100.0 / 1024, 1e-9);
  EXPECT_EQ(r.spectrogram.bins, int(3000.0 / r.spectrogram.bin_hz) + 1);
  EXPECT_EQ(r.spectrogram.power.size(), std::size_t(r.spectrogram.frames) * r.spectrogram.bins);
  // The middle frame's peak is the 1 kHz bin (23.2), with power near 1.
  const int mid = r.spectrogram.frames / 2;
  int arg = 0;
  for (int f = 0; f < r.spectrogram.bins; ++f)
    if (r.spectrogram.at(mid, f) > r.spectrogram.at(mid, arg)) arg = f;
  EXPECT_EQ(arg, 23);
  EXPECT_GT(r.spectrogram.at(mid, arg), 0.5f);
  EXPECT_LT(r.spectrogram.at(mid, arg), 1.05f);
}

TEST(Spectrogram, RejectsAbsurdSettings) {
  kp::AudioBuffer audio;
  audio.sample_rate = 8000;
  audio.samples.assign(1000, 0.0f);
  kp::StftSettings s;
  s.window = 8;
  EXPECT_THROW(kp::compute_stft_onsets(audio, s), std::invalid_argument);
  s.window = 1024;
  s.hop = 0;
  EXPECT_THROW(kp::compute_stft_onsets(audio, s), std::invalid_argument);
}

}  // namespace
