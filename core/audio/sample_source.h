#pragma once
// The music's mono samples, read a block at a time: from memory (a decoded AudioBuffer) or from
// the file itself (audio_file.h: decoded block by block, never held whole). The analysis reads
// the music through this, so an hour of 44.1 kHz music (635 MB as floats) costs it a few
// megabytes of blocks; only what the later stages need is kept (docs/architecture.md).
#include <memory>
#include <vector>

#include "audio/audio_buffer.h"

namespace kp {

class SampleSource {
public:
  virtual ~SampleSource() = default;
  double sample_rate() const { return sample_rate_; }
  long frame_count() const { return frames_; }
  int source_channels() const { return channels_; }
  double duration_s() const { return sample_rate_ > 0 ? double(frames_) / sample_rate_ : 0.0; }

  // Samples [start, start + count) into out[0..count): the mono mix, zero outside
  // [0, frame_count()) and wherever a sample is not finite. Safe to call from one thread at a
  // time; throws FileError when the file cannot be read.
  virtual void read(long start, long count, float* out) const = 0;

  // The same into a vector (resized to count).
  void read(long start, long count, std::vector<float>& out) const {
    out.resize(std::size_t(count));
    read(start, count, out.data());
  }

protected:
  SampleSource(double sample_rate, long frames, int channels)
      : sample_rate_(sample_rate), frames_(frames), channels_(channels) {}

private:
  double sample_rate_;
  long frames_;
  int channels_;
};

// Samples held in memory (generated music, tests); shares the buffer.
std::shared_ptr<const SampleSource> buffer_samples(std::shared_ptr<const AudioBuffer> audio);

}  // namespace kp
