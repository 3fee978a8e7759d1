#pragma once
// The music as the analysis asks for it: what it is (an identity; two sources with the same
// identity are the same music) and how to open it, which the analysis does only when its audio
// stage has to run. It then reads the samples a block at a time (audio/sample_source.h) and keeps
// none of them (106 MB for 10 minutes at 44.1 kHz), so thresholds and the offset change without
// reading the file again; only a change the audio stage depends on reads it again, and a
// typed-in tempo, which tracks the music again from its stored onsets (analysis/pipeline.h).
#include <functional>
#include <memory>
#include <string>

#include "audio/sample_source.h"

namespace kp {

struct AudioSource {
  std::string identity;  // e.g. a file's path and modification time; empty: no music
  // Opens the music (audio_file.h: open_audio_samples); throws FileError (naming the file) when
  // it cannot.
  std::function<std::shared_ptr<const SampleSource>()> open;

  explicit operator bool() const { return !identity.empty(); }
};

}  // namespace kp
