#include "audio/audio_stream.h"

#include <algorithm>
#include <cmath>

namespace kp {
namespace {

class BufferStream : public AudioStream {
public:
  BufferStream(const AudioBuffer& audio, std::shared_ptr<const AudioBuffer> owner)
      : audio_(&audio), owner_(std::move(owner)) {}
  double sample_rate() const override { return audio_->sample_rate; }
  int source_channels() const override { return audio_->source_channels; }
  std::size_t size_hint() const override { return audio_->samples.size(); }
  std::size_t read(float* out, std::size_t count) override {
    const std::size_t n = std::min(count, audio_->samples.size() - position_);
    copy_finite(position_, n, out);
    position_ += n;
    return n;
  }
  void read_at(long first, std::size_t count, float* out) override {
    const long size = long(audio_->samples.size());
    for (std::size_t i = 0; i < count; ++i) out[i] = 0.0f;
    const long a = std::clamp(first, 0L, size), b = std::clamp(first + long(count), 0L, size);
    if (a < b) copy_finite(std::size_t(a), std::size_t(b - a), out + (a - first));
  }

private:
  void copy_finite(std::size_t from, std::size_t n, float* out) const {
    const float* x = audio_->samples.data() + from;
    for (std::size_t i = 0; i < n; ++i) out[i] = std::isfinite(x[i]) ? x[i] : 0.0f;
  }
  const AudioBuffer* audio_;
  std::shared_ptr<const AudioBuffer> owner_;  // null when the caller keeps the buffer alive
  std::size_t position_ = 0;
};

}  // namespace

std::unique_ptr<AudioStream> buffer_stream(std::shared_ptr<const AudioBuffer> audio) {
  const AudioBuffer& buffer = *audio;
  return std::make_unique<BufferStream>(buffer, std::move(audio));
}

std::unique_ptr<AudioStream> buffer_stream(const AudioBuffer& audio) {
  return std::make_unique<BufferStream>(audio, nullptr);
}

}  // namespace kp
