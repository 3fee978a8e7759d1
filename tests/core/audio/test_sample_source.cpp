// The music read a block at a time from its file (audio/sample_source.h, open_audio_samples) is
// the music load_audio decodes whole: the same samples wherever they are read (inside, across
// and beyond the ends), the same stereo mix, and the same analysis to the last bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "audio/audio_analysis.h"
#include "audio/audio_file.h"
#include "audio/sample_source.h"
#include "common/file_error.h"
#include "synth/stereo_wav.h"
#include "synthetic_music.h"

namespace kp {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("kp_sample_source_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(SampleSource, ReadsTheSamplesLoadAudioDecodesWhereverAsked) {
  const fs::path dir = fresh_dir("reads");
  const testing::Piece piece =
      testing::make_piece(testing::piece_spec(22050, 100, 100, true, 0.3, 1.0, 3, 12.0));
  const std::string path = (dir / "piece.wav").string();
  write_wav(path, piece.audio);
  const AudioBuffer whole = load_audio(path);
  const std::shared_ptr<const SampleSource> file = open_audio_samples(path);
  ASSERT_EQ(file->frame_count(), long(whole.samples.size()));
  EXPECT_EQ(file->sample_rate(), whole.sample_rate);
  const long n = file->frame_count();
  std::vector<float> got;
  // Inside, in no order (the decoder seeks), across both ends, and wholly outside.
  for (const auto& [start, count] : std::vector<std::pair<long, long>>{{1000, 4096},
                                                                       {0, 1},
                                                                       {n - 10, 10},
                                                                       {-300, 1000},
                                                                       {n - 500, 2000},
                                                                       {n + 5, 64},
                                                                       {70000, 100000},
                                                                       {123, 0}}) {
    file->read(start, count, got);
    ASSERT_EQ(got.size(), std::size_t(count));
    for (long i = 0; i < count; ++i) {
      const long s = start + i;
      const float want = s >= 0 && s < n ? whole.samples[std::size_t(s)] : 0.0f;
      ASSERT_EQ(got[std::size_t(i)], want) << "sample " << s;
    }
  }
}

TEST(SampleSource, StereoIsMixedAsLoadAudioMixesIt) {
  const fs::path dir = fresh_dir("stereo");
  std::vector<float> interleaved;
  for (int i = 0; i < 50000; ++i) {
    interleaved.push_back(0.5f * std::sin(0.01f * float(i)));
    interleaved.push_back(0.25f * std::cos(0.003f * float(i)));
  }
  const std::string path = (dir / "stereo.wav").string();
  synth::write_stereo_wav(path, interleaved, 44100.0);
  const AudioBuffer whole = load_audio(path);
  const auto file = open_audio_samples(path);
  EXPECT_EQ(file->source_channels(), 2);
  std::vector<float> got;
  file->read(0, file->frame_count(), got);
  EXPECT_EQ(got, whole.samples);
}

TEST(SampleSource, AnalysingTheFileGivesWhatAnalysingTheDecodedSamplesGives) {
  const fs::path dir = fresh_dir("analysis");
  // 60 s: more than one chunk of the STFT (2 M samples at 44.1 kHz is 47.5 s).
  const testing::Piece piece =
      testing::make_piece(testing::piece_spec(44100, 112, 112, true, 0.6, 2.0, 5, 60.0));
  const std::string path = (dir / "piece.wav").string();
  write_wav(path, piece.audio);
  const AudioBuffer whole = load_audio(path);
  BeatTrackerParams params;
  const AudioAnalysis from_memory = analyze_audio(whole, params);
  const AudioAnalysis from_file = analyze_audio(*open_audio_samples(path), params);
  ASSERT_FALSE(from_memory.beats.times_s.empty());
  EXPECT_EQ(from_file.onset.values, from_memory.onset.values);
  EXPECT_EQ(from_file.spectrogram.power, from_memory.spectrogram.power);
  EXPECT_EQ(from_file.beats.times_s, from_memory.beats.times_s);
  EXPECT_EQ(from_file.beats.period_s, from_memory.beats.period_s);
}

TEST(SampleSource, AFileThatCannotBeReadSaysWhichAndWhy) {
  const fs::path dir = fresh_dir("bad");
  const std::string path = (dir / "not_audio.wav").string();
  std::ofstream(path) << "RIFF but not really";
  try {
    open_audio_samples(path);
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kp
