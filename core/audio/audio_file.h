#pragma once
// Reading any format libsndfile decodes (WAV, FLAC, OGG/Vorbis, MP3, AIFF, ...), mixed to mono,
// and writing 16-bit PCM WAV (the synthesizer and tests use it).
#include <memory>
#include <string>
#include <vector>

#include "audio/audio_buffer.h"

namespace kp {

class SampleSource;

// Throws FileError when the file cannot be opened or decoded, is empty or has an absurd rate.
AudioBuffer load_audio(const std::string& path);

// The file as a SampleSource that decodes a block at a time where it is asked (one that cannot
// seek, or whose length the header does not state, is decoded whole). The same checks and
// FileErrors as load_audio on opening; FileError from a read that cannot seek.
std::shared_ptr<const SampleSource> open_audio_samples(const std::string& path);

// The music file extensions libsndfile decodes (".wav", ".flac", ...), lower case: the file
// dialogs, the studio's file routing and `keypose batch` read this one list.
const std::vector<std::string>& music_file_extensions();

// Writes atomically (temporary file, then rename). Throws FileError on failure.
void write_wav(const std::string& path, const AudioBuffer& audio);

}  // namespace kp
