#include "audio/audio_file.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "audio/huge_pages.h"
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
    throw FileError(path, "header",
                    "unsupported sample rate " + std::to_string(info.samplerate) + " Hz");
  if (info.channels < 1 || info.channels > kMaxChannels)
    throw FileError(path, "header", "unsupported channel count " + std::to_string(info.channels));

  AudioBuffer audio;
  audio.sample_rate = info.samplerate;
  audio.source_channels = info.channels;
  const int channels = info.channels;
  // Only float and double files can hold NaN or infinity; a corrupt one must not poison the FFT.
  const int subtype = info.format & SF_FORMAT_SUBMASK;
  const bool may_be_non_finite = subtype == SF_FORMAT_FLOAT || subtype == SF_FORMAT_DOUBLE;
  // The frame count in the header may be wrong for truncated or streamed files: read in blocks
  // until the decoder stops, and trust the header only for a first allocation of bounded size.
  constexpr sf_count_t kBlockFrames = 65536;
  constexpr sf_count_t kMaxTrustedFrames = sf_count_t(1) << 30;
  std::vector<float> block(std::size_t(kBlockFrames) * std::size_t(channels));
  std::vector<float> tail(static_cast<std::size_t>(kBlockFrames));
  std::vector<float>& out = audio.samples;
  if (info.frames > 0 && info.frames <= kMaxTrustedFrames)
    resize_with_huge_pages(out, std::size_t(info.frames));
  std::size_t used = 0;
  const float scale = 1.0f / float(channels);
  for (;;) {
    // Whole blocks inside the header's count are decoded in place; the last partial block, and
    // anything past a wrong count, go through `tail`.
    const bool in_place = used + std::size_t(kBlockFrames) <= out.size();
    float* dest = in_place ? out.data() + used : tail.data();
    const sf_count_t got =
        sf_readf_float(file.get(), channels == 1 ? dest : block.data(), kBlockFrames);
    if (got <= 0) break;
    if (channels == 2) {
      for (sf_count_t i = 0; i < got; ++i)
        dest[i] = (block[2 * std::size_t(i)] + block[2 * std::size_t(i) + 1]) * 0.5f;
    } else if (channels > 2) {
      for (sf_count_t i = 0; i < got; ++i) {
        const float* frame = block.data() + std::size_t(i) * channels;
        float sum = 0.0f;
        for (int c = 0; c < channels; ++c) sum += frame[c];
        dest[i] = sum * scale;
      }
    }
    if (may_be_non_finite)
      for (sf_count_t i = 0; i < got; ++i)
        if (!std::isfinite(dest[i])) dest[i] = 0.0f;
    if (!in_place) {
      const std::size_t fit = std::min(std::size_t(got), out.size() - used);
      std::copy(dest, dest + fit, out.begin() + std::ptrdiff_t(used));
      out.insert(out.end(), dest + fit, dest + got);
    }
    used += std::size_t(got);
  }
  if (used < out.size()) {  // truncated: the header promised more
    out.resize(used);
    if (used < out.capacity() / 2) out.shrink_to_fit();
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
    if (!file)
      throw FileError(path, "", std::string("cannot write audio: ") + sf_strerror(nullptr));
    // Clip rather than wrap when the mix exceeds full scale.
    sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
    const sf_count_t n = sf_count_t(audio.samples.size());
    if (sf_writef_float(file.get(), audio.samples.data(), n) != n)
      throw FileError(path, "", std::string("cannot write audio: ") + sf_strerror(file.get()));
  });
}

const std::vector<std::string>& music_file_extensions() {
  static const std::vector<std::string> extensions = {".wav", ".flac", ".ogg", ".oga", ".mp3",
                                                      ".aif", ".aiff", ".au",  ".opus"};
  return extensions;
}

}  // namespace kp
