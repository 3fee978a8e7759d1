// Reading real audio: the madmom sample (CC BY-NC-SA 4.0, see shared/data/beat_audio/*/SOURCE.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "audio/audio_file.h"
#include "common/file_error.h"

#include "shared_data.h"

namespace {

const std::string kSample =
    std::string(KP_SHARED_DATA_DIR) + "/beat_audio/madmom_sample/sample.wav";

TEST(AudioFile, ReadsTheMadmomSampleRateAndLength) {
  KP_REQUIRE_SHARED_DATA();
  const kp::AudioBuffer audio = kp::load_audio(kSample);
  EXPECT_EQ(audio.sample_rate, 44100.0);
  EXPECT_EQ(audio.source_channels, 1);
  // 123,481 frames: 2.8 s, as soxi reports for this file.
  EXPECT_EQ(audio.frame_count(), 123481u);
  EXPECT_NEAR(audio.duration_s(), 2.8, 0.001);
}

TEST(AudioFile, MissingFileGivesAFileErrorNamingIt) {
  try {
    kp::load_audio("/nonexistent/dir/music.wav");
    FAIL() << "no exception";
  } catch (const kp::FileError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/music.wav");
    EXPECT_NE(std::string(e.what()).find("music.wav"), std::string::npos);
  }
}

TEST(AudioFile, GarbageFileGivesAFileError) {
  const auto path = std::filesystem::temp_directory_path() / "kp_garbage.wav";
  {
    std::ofstream out(path, std::ios::binary);
    out << "RIFF\x10\x00\x00\x00WAVEjunkjunkjunk";
  }
  EXPECT_THROW(kp::load_audio(path.string()), kp::FileError);
  std::filesystem::remove(path);
}

TEST(AudioFile, WriteThenReadRoundTripsSamples) {
  kp::AudioBuffer audio;
  audio.sample_rate = 32000;
  audio.source_channels = 1;
  for (int i = 0; i < 32000; ++i) audio.samples.push_back(0.5f * float((i % 100) - 50) / 50.0f);
  const auto path = (std::filesystem::temp_directory_path() / "kp_roundtrip.wav").string();
  kp::write_wav(path, audio);
  const kp::AudioBuffer back = kp::load_audio(path);
  ASSERT_EQ(back.frame_count(), audio.frame_count());
  EXPECT_EQ(back.sample_rate, 32000.0);
  for (std::size_t i = 0; i < audio.samples.size(); i += 997)
    EXPECT_NEAR(back.samples[i], audio.samples[i], 1.0 / 32000.0);
  std::filesystem::remove(path);
}

}  // namespace
