// The audio stages (spectrogram, onsets, tempo, beats) fed arbitrary samples: silence, one
// sample, NaN, infinities, full-scale square waves, extreme sample rates. A stage may refuse its
// input with an exception (reported by the command line and the application); memory errors,
// undefined behaviour, hangs and non-finite beat times are bugs.
//
// Input layout: [rate][mode][samples...]: rate picks from kRates; mode says how bytes become
// samples (raw floats, 8-bit PCM, or a short pattern repeated into a longer signal).
#include <cmath>
#include <cstring>
#include <memory>

#include "analysis/pipeline.h"
#include "fuzz_input.h"

namespace {

constexpr double kRates[] = {44100.0, 48000.0, 22050.0, 8000.0, 1.0,     100.0,   192000.0, 32000.0,
                             11025.0, 4000.0,  1e6,     50.0,   16000.0, 96000.0, 3.0,      1024.0};
constexpr std::size_t kMaxSamples = std::size_t(1) << 17;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const uint8_t rate = data[0], mode = data[1];
  data += 2;
  size -= 2;
  auto audio = std::make_shared<kp::AudioBuffer>();
  audio->sample_rate = kRates[rate % std::size(kRates)];
  audio->source_channels = 1;
  std::size_t n = 0;
  switch (mode & 3) {
    case 0:
      n = size / 4;
      break;
    case 1:
      n = size;
      break;
    default:
      n = size == 0 ? 0 : std::size_t(1 + (mode >> 2)) * 2048;
      break;
  }
  n = std::min(n, kMaxSamples);
  audio->samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if ((mode & 3) == 0)
      std::memcpy(&audio->samples[i], data + i * 4, 4);
    else if ((mode & 3) == 1)
      audio->samples[i] = float(int8_t(data[i])) / 128.0f;
    else
      audio->samples[i] = float(int8_t(data[i % size])) / 128.0f;
  }
  kp::AnalysisInputs inputs;
  inputs.audio = audio;
  inputs.offset_s = (mode & 0x40) ? -0.25 : 0.0;
  try {
    const kp::AnalysisResult result = kp::analyze(inputs, kp::Parameters());
    for (const double t : result.beats.times_s)
      kp::fuzz::require(std::isfinite(t), "beat times are finite");
    kp::fuzz::require(std::isfinite(result.beats.period_s), "the beat period is finite");
  } catch (const std::exception&) {
    // a stage refused the input with a message: reported, not a crash
  }
  return 0;
}
