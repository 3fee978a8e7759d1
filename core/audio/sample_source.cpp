#include "audio/sample_source.h"

#include <algorithm>
#include <cmath>

namespace kp {
namespace {

class BufferSamples : public SampleSource {
public:
  explicit BufferSamples(std::shared_ptr<const AudioBuffer> audio)
      : SampleSource(audio->sample_rate, long(audio->samples.size()), audio->source_channels),
        audio_(std::move(audio)) {}

  void read(long start, long count, float* out) const override {
    const float* x = audio_->samples.data();
    const long n = frame_count();
    for (long i = 0; i < count; ++i) {
      const long s = start + i;
      const float v = s >= 0 && s < n ? x[s] : 0.0f;
      out[i] = std::isfinite(v) ? v : 0.0f;
    }
  }

private:
  std::shared_ptr<const AudioBuffer> audio_;
};

}  // namespace

std::shared_ptr<const SampleSource> buffer_samples(std::shared_ptr<const AudioBuffer> audio) {
  return std::make_shared<const BufferSamples>(std::move(audio));
}

}  // namespace kp
