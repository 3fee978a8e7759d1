#pragma once
// Music read block by block, mixed to mono, so that a long piece never has to be in memory whole
// (an hour at 44.1 kHz is 635 MB of float samples): the STFT and the onset function read it once
// in order; the beats' placement on the waveform then reads a few milliseconds around each beat.
#include <cstddef>
#include <memory>

#include "audio/audio_buffer.h"

namespace kp {

class AudioStream {
public:
  virtual ~AudioStream() = default;
  virtual double sample_rate() const = 0;
  virtual int source_channels() const = 0;
  // The number of samples the source says it holds (0: unknown); only a hint for allocation.
  virtual std::size_t size_hint() const { return 0; }
  // The next up to `count` mono samples into `out`, non-finite ones as 0; returns how many, 0 at
  // the end. Throws FileError when the source cannot be decoded or holds no samples at all.
  virtual std::size_t read(float* out, std::size_t count) = 0;
  // `count` samples from sample `first` on (zeros before 0 and past the end) into `out`, wherever
  // read() has got to; read() then carries on where it was.
  virtual void read_at(long first, std::size_t count, float* out) = 0;
};

// A stream over decoded samples (tests, the synthesizer, callers that hold a buffer anyway): the
// first keeps the buffer alive, the second reads one the caller keeps alive.
std::unique_ptr<AudioStream> buffer_stream(std::shared_ptr<const AudioBuffer> audio);
std::unique_ptr<AudioStream> buffer_stream(const AudioBuffer& audio);

}  // namespace kp
