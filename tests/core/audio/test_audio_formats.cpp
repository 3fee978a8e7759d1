// The formats README.md promises (WAV, FLAC, OGG/Vorbis, MP3, AIFF), written here with libsndfile
// and read back through load_audio: the same beats come out of each.
#include <gtest/gtest.h>

#include <sndfile.h>

#include <filesystem>

#include "audio/audio_analysis.h"
#include "audio/audio_file.h"
#include "eval/beat_metrics.h"
#include "synthetic_music.h"

namespace {

namespace fs = std::filesystem;

struct Format {
  const char* extension;
  int format;
  bool lossless;
};

TEST(AudioFormats, EveryFormatGivesTheSameBeats) {
  const auto piece =
      kp::testing::make_piece(kp::testing::piece_spec(32000, 108, 108, true, 0.5, 1.0, 3, 15.0));
  for (const Format& f : {Format{"wav", SF_FORMAT_WAV | SF_FORMAT_PCM_24, true},
                          Format{"flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, true},
                          Format{"aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_16, true},
                          Format{"ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, false},
                          Format{"mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, false}}) {
    const fs::path path =
        fs::temp_directory_path() / (std::string("kp_format_test.") + f.extension);
    SF_INFO info{};
    info.samplerate = 32000;
    info.channels = 2;
    info.format = f.format;
    SNDFILE* out = sf_open(path.c_str(), SFM_WRITE, &info);
    ASSERT_NE(out, nullptr) << f.extension << ": " << sf_strerror(nullptr);
    std::vector<float> frames(2 * piece.audio.samples.size());
    for (std::size_t i = 0; i < piece.audio.samples.size(); ++i)
      frames[2 * i] = frames[2 * i + 1] = piece.audio.samples[i];
    sf_writef_float(out, frames.data(), sf_count_t(piece.audio.samples.size()));
    sf_close(out);

    const kp::AudioBuffer audio = kp::load_audio(path.string());
    EXPECT_EQ(audio.sample_rate, 32000.0) << f.extension;
    EXPECT_EQ(audio.source_channels, 2) << f.extension;
    // Lossy codecs may pad the start and end by up to a few frames of the codec.
    EXPECT_NEAR(double(audio.frame_count()), double(piece.audio.samples.size()),
                f.lossless ? 0.0 : 4096.0)
        << f.extension;
    const kp::AudioAnalysis a = kp::analyze_audio(audio, {});
    EXPECT_GE(kp::beat_f_measure(piece.beats, a.beats.times_s), 0.97) << f.extension;
    EXPECT_NEAR(a.beats.bpm, 108.0, 1.08) << f.extension;
    fs::remove(path);
  }
}

}  // namespace
