#pragma once
// The music as the analysis asks for it: what it is (an identity; two sources with the same
// identity are the same music) and how to decode it, which the analysis does only when its audio
// stage has to run. So a caller can let go of the decoded samples once they are analysed (106 MB
// for 10 minutes at 44.1 kHz) and still change thresholds or the offset without reading the file
// again; only a change the audio stage depends on decodes it again.
#include <functional>
#include <memory>
#include <string>

#include "audio/audio_buffer.h"
#include "audio/audio_stream.h"

namespace kp {

struct AudioSource {
  std::string identity;  // e.g. a file's path and modification time; empty: no music
  // Opens the music as a stream, read block by block (preferred: a long piece is never in memory
  // whole), or decodes it whole. Either throws FileError (naming the file) when it cannot.
  std::function<std::unique_ptr<AudioStream>()> open;
  std::function<std::shared_ptr<const AudioBuffer>()> decode;

  explicit operator bool() const { return !identity.empty(); }
};

}  // namespace kp
