#include "audio/audio_file.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "audio/huge_pages.h"
#include "audio/sample_source.h"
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

constexpr sf_count_t kMaxTrustedFrames = sf_count_t(1) << 30;

// The file opened, its rate and channel count checked; FileError otherwise.
SndfileHandle open_checked(const std::string& path, SF_INFO& info) {
  SndfileHandle file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) throw FileError(path, "", std::string("cannot read audio: ") + sf_strerror(nullptr));
  if (info.samplerate < kMinRate || info.samplerate > kMaxRate)
    throw FileError(path, "header",
                    "unsupported sample rate " + std::to_string(info.samplerate) + " Hz");
  if (info.channels < 1 || info.channels > kMaxChannels)
    throw FileError(path, "header", "unsupported channel count " + std::to_string(info.channels));
  return file;
}

// frames interleaved samples of `channels` channels into their mono mix (in place is fine for
// one channel), non-finite samples as zero.
void mix_down(const float* in, sf_count_t frames, int channels, float* out) {
  // A sample whose magnitude is not at most FLT_MAX (NaN or infinite) becomes zero; written as a
  // select, not a branch, so that the loops vectorise (this runs over every sample of the music).
  const auto finite_or_zero = [](float v) {
    return std::fabs(v) <= std::numeric_limits<float>::max() ? v : 0.0f;
  };
  if (channels == 1) {
    for (sf_count_t i = 0; i < frames; ++i) out[i] = finite_or_zero(in[i]);
  } else if (channels == 2) {
    for (sf_count_t i = 0; i < frames; ++i)
      out[i] = finite_or_zero((in[2 * std::size_t(i)] + in[2 * std::size_t(i) + 1]) * 0.5f);
  } else {
    const float scale = 1.0f / float(channels);
    for (sf_count_t i = 0; i < frames; ++i) {
      const float* frame = in + std::size_t(i) * std::size_t(channels);
      float sum = 0.0f;
      for (int c = 0; c < channels; ++c) sum += frame[c];
      out[i] = finite_or_zero(sum * scale);
    }
  }
}

// The music read from its file a block at a time (sample_source.h): seeks to where it is asked
// and decodes only that. A read that meets the end of the data early (a file cut short after
// its header was written) leaves zeros, as load_audio stops there.
class FileSamples : public SampleSource {
public:
  FileSamples(std::string path, SndfileHandle file, const SF_INFO& info)
      : SampleSource(info.samplerate, long(info.frames), info.channels),
        path_(std::move(path)),
        file_(std::move(file)) {}

  void read(long start, long count, float* out) const override {
    // Only what the decoder does not write is zeroed: before the music, after it, and after a
    // read that ends early.
    const long first = std::max(start, 0L), last = std::min(start + count, frame_count());
    if (first >= last) {
      std::fill(out, out + count, 0.0f);
      return;
    }
    std::fill(out, out + (first - start), 0.0f);
    std::fill(out + (last - start), out + count, 0.0f);
    const std::lock_guard lock(mutex_);
    if (position_ != first) {
      if (sf_seek(file_.get(), first, SEEK_SET) < 0)
        throw FileError(path_, "data",
                        std::string("cannot seek in the audio: ") + sf_strerror(file_.get()));
      position_ = first;
    }
    const int channels = source_channels();
    constexpr long kBlock = 16384;
    block_.resize(std::size_t(kBlock) * std::size_t(channels));
    for (long at = first; at < last;) {
      const long want = std::min(kBlock, last - at);
      const sf_count_t got = sf_readf_float(file_.get(), block_.data(), want);
      if (got <= 0) {
        position_ = -1;  // where the decoder stopped is not known: seek next time
        std::fill(out + (at - start), out + (last - start), 0.0f);
        return;
      }
      mix_down(block_.data(), got, channels, out + (at - start));
      at += long(got);
      position_ = at;
    }
  }

private:
  std::string path_;
  SndfileHandle file_;
  mutable std::mutex mutex_;
  mutable std::vector<float> block_;  // interleaved samples of one read
  mutable long position_ = 0;         // where the decoder is
};

}  // namespace

std::shared_ptr<const SampleSource> open_audio_samples(const std::string& path) {
  SF_INFO info{};
  SndfileHandle file = open_checked(path, info);
  // A file that cannot seek, or whose header does not say how long it is, is decoded whole.
  if (!info.seekable || info.frames <= 0 || info.frames > kMaxTrustedFrames)
    return buffer_samples(std::make_shared<const AudioBuffer>(load_audio(path)));
  return std::make_shared<const FileSamples>(path, std::move(file), info);
}

AudioBuffer load_audio(const std::string& path) {
  SF_INFO info{};
  SndfileHandle file = open_checked(path, info);

  AudioBuffer audio;
  audio.sample_rate = info.samplerate;
  audio.source_channels = info.channels;
  const int channels = info.channels;
  // The frame count in the header may be wrong for truncated or streamed files: read in blocks
  // until the decoder stops, and trust the header only for a first allocation of bounded size.
  constexpr sf_count_t kBlockFrames = 65536;
  std::vector<float> block(std::size_t(kBlockFrames) * std::size_t(channels));
  std::vector<float> tail(static_cast<std::size_t>(kBlockFrames));
  std::vector<float>& out = audio.samples;
  if (info.frames > 0 && info.frames <= kMaxTrustedFrames)
    resize_with_huge_pages(out, std::size_t(info.frames));
  std::size_t used = 0;
  for (;;) {
    // Whole blocks inside the header's count are decoded in place; the last partial block, and
    // anything past a wrong count, go through `tail`.
    const bool in_place = used + std::size_t(kBlockFrames) <= out.size();
    float* dest = in_place ? out.data() + used : tail.data();
    const sf_count_t got =
        sf_readf_float(file.get(), channels == 1 ? dest : block.data(), kBlockFrames);
    if (got <= 0) break;
    mix_down(channels == 1 ? dest : block.data(), got, channels, dest);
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
