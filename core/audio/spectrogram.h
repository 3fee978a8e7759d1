#pragma once
// Short-time Fourier analysis with a Gaussian window (paper section 3.2; docs/method.md),
// fused with the onset function so that a long piece is read once and its full-resolution
// power never has to be stored: the STFT keeps three power rows per thread, hands them to
// onset_sum(), and stores for the UI only the bins below a display limit.
#include <atomic>
#include <vector>

#include "audio/audio_analysis.h"

namespace kp {

class SampleSource;

struct StftSettings {
  int window = 1024;              // samples; the Gaussian's sigma is window / 8
  int hop = 256;                  // samples
  double stored_max_hz = 3000.0;  // bins above this are analysed but not kept (<= 0: keep all)
  int threads = 2;                // worker threads for the frames (the machine has two cores)
  double low_band_hz = 250.0;     // upper edge of the bass band of low_onset
  // When set, the stored bins go here a chunk at a time, in order, and spectrogram.power stays
  // empty (its shape is filled in as always).
  PowerSink power_sink;
};

struct StftResult {
  Spectrogram spectrogram;         // power, bins up to stored_max_hz
  OnsetFunction onset;             // D(t) over ALL bins, latency-corrected times
  std::vector<float> low_power;    // power of each frame below low_band_hz (bass, kick)
  std::vector<float> frame_power;  // total power of each frame (for silence detection)
};

// Frame i is centred at sample i * hop (time i * hop / rate); samples outside the signal are
// zero. The music is read a chunk of about 2 M samples at a time (audio/sample_source.h).
// Non-finite samples are treated as zero. Returns an empty result when cancelled or when the
// audio is empty. Throws std::invalid_argument for a window < 16 or a hop < 1.
StftResult compute_stft_onsets(const SampleSource& audio, const StftSettings& settings,
                               const std::atomic<bool>* cancel = nullptr);
StftResult compute_stft_onsets(const AudioBuffer& audio, const StftSettings& settings,
                               const std::atomic<bool>* cancel = nullptr);

}  // namespace kp
