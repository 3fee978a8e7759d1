#pragma once
// The lowest band of the music (below about 100 Hz: a bass line and the kick drum), apart from
// the melody. The STFT cannot give it: its Gaussian window of 1024 samples spreads a 147 Hz note
// over +-55 Hz (one standard deviation), into the bass bins. A low-pass in the time domain can:
// the samples averaged over blocks of 16 (a crude anti-alias filter; the band of interest is far
// below its first null), then a fourth-order Butterworth low-pass at 100 Hz (-13 dB at 147 Hz).
#include <cstddef>
#include <vector>

#include "audio/sample_source.h"

namespace kp {

// The rise of the low band's amplitude at each STFT frame (frame i centred on sample i * hop):
// its RMS over the 20-80 ms after the frame's centre minus that over the 60-10 ms before, at
// least 0; `frames` values.
std::vector<float> low_band_rise(const SampleSource& audio, int hop, std::size_t frames,
                                 double cutoff_hz = 100.0);

}  // namespace kp
