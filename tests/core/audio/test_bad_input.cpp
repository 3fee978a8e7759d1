// Unusable audio gives an empty beat list or one clear error, never a crash or a hang.
#include <gtest/gtest.h>

#include <sndfile.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "audio/audio_analysis.h"
#include "audio/audio_file.h"
#include "common/file_error.h"
#include "synthetic_music.h"

namespace {

namespace fs = std::filesystem;

kp::AudioBuffer buffer(double rate, std::vector<float> samples) {
  kp::AudioBuffer a;
  a.sample_rate = rate;
  a.source_channels = 1;
  a.samples = std::move(samples);
  return a;
}

void expect_no_beats(const kp::AudioBuffer& audio, const char* what) {
  for (auto mode : {kp::BeatTrackerParams::Mode::Default, kp::BeatTrackerParams::Mode::Paper}) {
    kp::BeatTrackerParams p;
    p.mode = mode;
    const kp::AudioAnalysis a = kp::analyze_audio(audio, p);
    EXPECT_TRUE(a.beats.times_s.empty()) << what << ", mode " << int(mode);
    EXPECT_EQ(a.beats.confidence.size(), a.beats.times_s.size());
    EXPECT_EQ(a.beats.local_period_s.size(), a.beats.times_s.size());
  }
}

TEST(AudioBadInput, EmptyZeroRateSilentTinyAndNonFiniteGiveNoBeats) {
  expect_no_beats(buffer(44100, {}), "empty");
  expect_no_beats(buffer(0, std::vector<float>(44100, 0.1f)), "zero rate");
  expect_no_beats(buffer(std::numeric_limits<double>::quiet_NaN(), std::vector<float>(100, 0.1f)),
                  "NaN rate");
  expect_no_beats(buffer(44100, std::vector<float>(30 * 44100, 0.0f)), "30 s of silence");
  expect_no_beats(buffer(44100, std::vector<float>(100, 0.5f)), "100 samples");
  expect_no_beats(buffer(8000, {1.0f}), "one sample");
  expect_no_beats(
      buffer(44100, std::vector<float>(10 * 44100, std::numeric_limits<float>::quiet_NaN())),
      "all NaN");
  expect_no_beats(
      buffer(44100, std::vector<float>(10 * 44100, std::numeric_limits<float>::infinity())),
      "all inf");
}

TEST(AudioBadInput, AFewNonFiniteSamplesInMusicAreIgnored) {
  kp::testing::PieceSpec s;
  s.duration_s = 12.0;
  auto piece = kp::testing::make_piece(s);
  for (std::size_t i = 1000; i < piece.audio.samples.size(); i += 7919)
    piece.audio.samples[i] =
        (i % 2) ? std::numeric_limits<float>::quiet_NaN() : -std::numeric_limits<float>::infinity();
  const kp::AudioAnalysis a = kp::analyze_audio(piece.audio, {});
  for (float v : a.onset.values) ASSERT_TRUE(std::isfinite(v));
  for (float v : a.spectrogram.power) ASSERT_TRUE(std::isfinite(v));
  EXPECT_NEAR(a.beats.bpm, 100.0, 1.0);
}

TEST(AudioBadInput, AbsurdParametersAreRejectedWithAClearMessage) {
  const kp::AudioBuffer audio = buffer(44100, std::vector<float>(44100, 0.0f));
  auto reason = [&](kp::BeatTrackerParams p) {
    try {
      kp::analyze_audio(audio, p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  kp::BeatTrackerParams p;
  p.window = 4;
  EXPECT_NE(reason(p).find("window"), std::string::npos);
  p = {};
  p.hop = 0;
  EXPECT_NE(reason(p).find("hop"), std::string::npos);
  p = {};
  p.min_bpm = 150;
  p.max_bpm = 100;
  EXPECT_NE(reason(p).find("tempo"), std::string::npos);
  p = {};
  p.min_bpm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(reason(p).find("tempo"), std::string::npos);
}

TEST(AudioBadInput, CancellingGivesAnEmptyResultAndProgressEndsAtOne) {
  kp::testing::PieceSpec s;
  s.duration_s = 10.0;
  const auto piece = kp::testing::make_piece(s);
  std::atomic<bool> cancel{true};
  const kp::AudioAnalysis cancelled = kp::analyze_audio(piece.audio, {}, {}, &cancel);
  EXPECT_TRUE(cancelled.beats.times_s.empty());
  EXPECT_TRUE(cancelled.onset.values.empty());
  std::vector<double> progress;
  cancel = false;
  const kp::AudioAnalysis done = kp::analyze_audio(
      piece.audio, {}, [&](double f) { progress.push_back(f); }, &cancel);
  EXPECT_FALSE(done.beats.times_s.empty());
  ASSERT_GE(progress.size(), 2u);
  EXPECT_EQ(progress.front(), 0.0);
  EXPECT_EQ(progress.back(), 1.0);
  for (std::size_t i = 1; i < progress.size(); ++i) EXPECT_GE(progress[i], progress[i - 1]);
}

fs::path temp_file(const char* name) {
  return fs::temp_directory_path() / name;
}

// Writes interleaved frames (frames.size() / channels of them) in the given libsndfile format.
void write_sound_file(const fs::path& path, int rate, int channels, int format,
                      const std::vector<float>& frames) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(f, nullptr) << path;
  if (!frames.empty())
    sf_writef_float(f, frames.data(), sf_count_t(frames.size() / std::size_t(channels)));
  sf_close(f);
}

TEST(AudioBadInput, EmptyAndTruncatedFilesGiveAFileErrorOrTheSamplesThatExist) {
  // A WAV header with no frames.
  const auto empty = temp_file("kp_audio_empty.wav");
  write_sound_file(empty, 44100, 2, SF_FORMAT_WAV | SF_FORMAT_PCM_16, {});
  EXPECT_THROW(kp::load_audio(empty.string()), kp::FileError);
  // A 2-second stereo WAV cut in the middle of its data: its header promises more frames.
  const auto whole = temp_file("kp_audio_whole.wav"), cut = temp_file("kp_audio_cut.wav");
  write_sound_file(whole, 32000, 2, SF_FORMAT_WAV | SF_FORMAT_PCM_16,
                   std::vector<float>(2 * 64000, 0.25f));
  const auto size = fs::file_size(whole);
  fs::copy_file(whole, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, size / 2);
  const kp::AudioBuffer partial = kp::load_audio(cut.string());
  EXPECT_GT(partial.frame_count(), 20000u);
  EXPECT_LT(partial.frame_count(), 40000u);
  EXPECT_EQ(partial.source_channels, 2);
  EXPECT_NEAR(partial.samples[100], 0.25f, 1e-3f);
  // Cut inside the header: not audio at all.
  fs::resize_file(cut, 20);
  EXPECT_THROW(kp::load_audio(cut.string()), kp::FileError);
  for (const auto& p : {empty, whole, cut}) fs::remove(p);
}

TEST(AudioBadInput, MultichannelFilesAreMixedToMono) {
  const auto path = temp_file("kp_audio_6ch.wav");
  std::vector<float> frames(6 * 1000);
  for (int i = 0; i < 1000; ++i)
    for (int c = 0; c < 6; ++c)
      frames[6 * i + c] = (c == 5 && i == 10) ? std::numeric_limits<float>::quiet_NaN() : 0.1f * c;
  write_sound_file(path, 48000, 6, SF_FORMAT_WAV | SF_FORMAT_FLOAT, frames);
  const kp::AudioBuffer a = kp::load_audio(path.string());
  EXPECT_EQ(a.source_channels, 6);
  ASSERT_EQ(a.frame_count(), 1000u);
  EXPECT_NEAR(a.samples[0], 0.25f, 1e-6f);  // (0 + 0.1 + ... + 0.5) / 6
  EXPECT_EQ(a.samples[10], 0.0f);           // a NaN in a float file is replaced, not spread
  fs::remove(path);
}

}  // namespace
