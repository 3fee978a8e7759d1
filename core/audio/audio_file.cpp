#include "audio/audio_file.h"

#include <sndfile.h>

#include <cmath>
#include <memory>
#include <vector>

#include "common/atomic_file.h"
#include "common/file_error.h"

namespace kp {
namespace {

struct SndfileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};
using SndfileHandle = std::unique_ptr<SNDFILE, SndfileCloser>;

constexpr double kMinRate = 1000.0;
constexpr double kMaxRate = 768000.0;
constexpr int kMaxChannels = 256;

}  // namespace

AudioBuffer load_audio(const std::string& path) {
  SF_INFO info{};
  SndfileHandle file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) throw FileError(path, "", std::string("cannot read audio: ") + sf_strerror(nullptr));
  if (info.samplerate < kMinRate || info.samplerate > kMaxRate)
    throw FileError(path, "header", "unsupported sample rate " + std::to_string(info.samplerate) + " Hz");
  if (info.channels < 1 || info.channels > kMaxChannels)
    throw FileError(path, "header", "unsupported channel count " + std::to_string(info.channels));

  AudioBuffer audio;
  audio.sample_rate = info.samplerate;
  audio.source_channels = info.channels;
  const int channels = info.channels;
  // The frame count in the header may be wrong for truncated or streamed files: read in blocks
  // until the decoder stops, and never trust the header for the allocation size.
  constexpr sf_count_t kBlockFrames = 65536;
  std::vector<float> block(std::size_t(kBlockFrames) * channels);
  if (info.frames > 0 && info.frames < (sf_count_t(1) << 31)) audio.samples.reserve(std::size_t(info.frames));
  const float scale = 1.0f / float(channels);
  for (;;) {
    const sf_count_t got = sf_readf_float(file.get(), block.data(), kBlockFrames);
    if (got <= 0) break;
    for (sf_count_t i = 0; i < got; ++i) {
      float sum = 0.0f;
      const float* frame = block.data() + std::size_t(i) * channels;
      for (int c = 0; c < channels; ++c) sum += frame[c];
      float mono = sum * scale;
      if (!std::isfinite(mono)) mono = 0.0f;  // a corrupt float file must not poison the FFT
      audio.samples.push_back(mono);
    }
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR && audio.samples.empty())
    throw FileError(path, "data", std::string("cannot decode audio: ") + sf_strerror(file.get()));
  if (audio.samples.empty()) throw FileError(path, "data", "the file holds no audio samples");
  return audio;
}

void write_wav(const std::string& path, const AudioBuffer& audio) {
  write_file_atomically(path, [&](const std::string& tmp) {
    SF_INFO info{};
    info.samplerate = int(std::lround(audio.sample_rate));
    info.channels = 1;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SndfileHandle file(sf_open(tmp.c_str(), SFM_WRITE, &info));
    if (!file) throw FileError(path, "", std::string("cannot write audio: ") + sf_strerror(nullptr));
    // Clip rather than wrap when the mix exceeds full scale.
    sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
    const sf_count_t n = sf_count_t(audio.samples.size());
    if (sf_writef_float(file.get(), audio.samples.data(), n) != n)
      throw FileError(path, "", std::string("cannot write audio: ") + sf_strerror(file.get()));
  });
}

}  // namespace kp
