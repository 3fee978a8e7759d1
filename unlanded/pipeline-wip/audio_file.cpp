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

class SndfileStream : public AudioStream {
public:
  explicit SndfileStream(const std::string& path) : path_(path) {
    file_ = open_checked(path, info_);
    const int subtype = info_.format & SF_FORMAT_SUBMASK;
    may_be_non_finite_ = subtype == SF_FORMAT_FLOAT || subtype == SF_FORMAT_DOUBLE;
  }
  double sample_rate() const override { return info_.samplerate; }
  int source_channels() const override { return info_.channels; }
  std::size_t size_hint() const override {
    return info_.frames > 0 && info_.frames <= (sf_count_t(1) << 33) ? std::size_t(info_.frames)
                                                                     : 0;
  }
  std::size_t read(float* out, std::size_t count) override {
    std::size_t done = 0;
    while (done < count) {
      const sf_count_t got = decode(out + done, sf_count_t(count - done));
      if (got <= 0) break;
      done += std::size_t(got);
    }
    total_ += done;
    if (done == 0) {
      if (sf_error(file_.get()) != SF_ERR_NO_ERROR && total_ == 0)
        throw FileError(path_, "data",
                        std::string("cannot decode audio: ") + sf_strerror(file_.get()));
      if (total_ == 0) throw FileError(path_, "data", "the file holds no audio samples");
    }
    return done;
  }
  void read_at(long first, std::size_t count, float* out) override {
    std::fill(out, out + count, 0.0f);
    const long from = std::max(first, 0L);
    if (from >= first + long(count)) return;
    if (sf_seek(file_.get(), from, SEEK_SET) < 0) return;  // past the end: zeros
    std::size_t done = std::size_t(from - first);
    while (done < count) {
      const sf_count_t got = decode(out + done, sf_count_t(count - done));
      if (got <= 0) break;
      done += std::size_t(got);
    }
    sf_seek(file_.get(), sf_count_t(total_), SEEK_SET);  // read() carries on where it was
  }

private:
  // Up to `frames` mono samples (mixed, non-finite ones as 0).
  sf_count_t decode(float* out, sf_count_t frames) {
    frames = std::min(frames, kBlock);
    const int channels = info_.channels;
    if (channels > 1) block_.resize(std::size_t(frames) * std::size_t(channels));
    const sf_count_t got = sf_readf_float(file_.get(), channels == 1 ? out : block_.data(), frames);
    if (got <= 0) return got;
    if (channels == 2) {
      for (sf_count_t i = 0; i < got; ++i)
        out[i] = (block_[2 * std::size_t(i)] + block_[2 * std::size_t(i) + 1]) * 0.5f;
    } else if (channels > 2) {
      const float scale = 1.0f / float(channels);
      for (sf_count_t i = 0; i < got; ++i) {
        const float* frame = block_.data() + std::size_t(i) * std::size_t(channels);
        float sum = 0.0f;
        for (int c = 0; c < channels; ++c) sum += frame[c];
        out[i] = sum * scale;
      }
    }
    if (may_be_non_finite_)
      for (sf_count_t i = 0; i < got; ++i)
        if (!std::isfinite(out[i])) out[i] = 0.0f;
    return got;
  }
  static constexpr sf_count_t kBlock = 65536;
  std::string path_;
  SF_INFO info_{};
  SndfileHandle file_;
  bool may_be_non_finite_ = false;
  std::vector<float> block_;
  std::size_t total_ = 0;
};

}  // namespace

std::unique_ptr<AudioStream> open_audio_stream(const std::string& path) {
  return std::make_unique<SndfileStream>(path);
}

AudioBuffer load_audio(const std::string& path) {
  SF_INFO info{};
  SndfileHandle file = open_checked(path, info);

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

}  // namespace kp
