#pragma once
// A two-channel 16-bit WAV for the synthesizer's stereo option (kp::write_wav writes mono).
#include <string>
#include <vector>

namespace kp::synth {

// `interleaved` holds left, right, left, right... Written atomically; throws FileError.
void write_stereo_wav(const std::string& path, const std::vector<float>& interleaved,
                      double sample_rate);

}  // namespace kp::synth
