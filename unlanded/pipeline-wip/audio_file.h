#pragma once
// Reading any format libsndfile decodes (WAV, FLAC, OGG/Vorbis, MP3, AIFF, ...), mixed to mono,
// and writing 16-bit PCM WAV (the synthesizer and tests use it).
#include <string>

#include "audio/audio_buffer.h"
#include "audio/audio_stream.h"

namespace kp {

// Throws FileError when the file cannot be opened or decoded, is empty or has an absurd rate.
AudioBuffer load_audio(const std::string& path);

// The file as a stream (audio/audio_stream.h): decoded a block at a time as the analysis reads
// it. Throws FileError as load_audio does: here for the header, from read() for the data.
std::unique_ptr<AudioStream> open_audio_stream(const std::string& path);

// Writes atomically (temporary file, then rename). Throws FileError on failure.
void write_wav(const std::string& path, const AudioBuffer& audio);

}  // namespace kp
