// The music reader (libsndfile underneath, any of its formats: the content decides) on any bytes.
#include <cmath>

#include "audio/audio_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = kp::fuzz::write_input("fuzz.wav", kp::fuzz::as_text(data, size));
  return kp::fuzz::expect_file_error_only([&] {
    const kp::AudioBuffer audio = kp::load_audio(path);
    kp::fuzz::require(audio.sample_rate > 0 && std::isfinite(audio.sample_rate),
                      "a positive sample rate");
  });
}
