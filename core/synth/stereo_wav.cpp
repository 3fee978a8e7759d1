#include "synth/stereo_wav.h"

#include <sndfile.h>

#include <cmath>

#include "common/atomic_file.h"
#include "common/file_error.h"

namespace kp::synth {

void write_stereo_wav(const std::string& path, const std::vector<float>& interleaved,
                      double sample_rate) {
  write_file_atomically(path, [&](const std::string& tmp) {
    SF_INFO info{};
    info.samplerate = int(std::lround(sample_rate));
    info.channels = 2;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* file = sf_open(tmp.c_str(), SFM_WRITE, &info);
    if (!file)
      throw FileError(path, "", std::string("cannot write audio: ") + sf_strerror(nullptr));
    const sf_count_t frames = sf_count_t(interleaved.size() / 2);
    const bool ok = sf_writef_float(file, interleaved.data(), frames) == frames;
    const std::string reason = ok ? "" : sf_strerror(file);
    sf_close(file);
    if (!ok) throw FileError(path, "", "cannot write audio: " + reason);
  });
}

}  // namespace kp::synth
