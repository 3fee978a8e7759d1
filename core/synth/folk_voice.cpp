#include "synth/folk_voice.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kp::synth {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kGlide_s = 0.09;
constexpr double kLegatoGap_s = 0.05;

// Harmonic amplitudes of a bright, nasal voice (a formant near the 3rd-4th harmonics).
constexpr double kHarmonics[8] = {1.0, 0.55, 0.7, 0.6, 0.3, 0.18, 0.1, 0.06};

}  // namespace

void add_voice(std::vector<float>& out, double sample_rate, const std::vector<VoiceNote>& notes,
               double amplitude) {
  if (notes.empty() || out.empty()) return;
  double norm = 0.0;
  for (double h : kHarmonics) norm += h;
  // Phrases: runs of legato notes. Within a phrase the phase runs on, the pitch glides.
  std::size_t first = 0;
  while (first < notes.size()) {
    std::size_t last = first;
    while (last + 1 < notes.size() && notes[last + 1].start_s - notes[last].end_s < kLegatoGap_s)
      ++last;
    const double t0 = notes[first].start_s, t1 = notes[last].end_s;
    const std::size_t a = std::size_t(std::max(0.0, std::round(t0 * sample_rate)));
    const std::size_t b = std::min(out.size(), std::size_t(std::max(0.0, t1 * sample_rate)));
    double phase = 0.0;
    std::size_t k = first;
    for (std::size_t i = a; i < b; ++i) {
      const double t = double(i) / sample_rate;
      while (k < last && t >= notes[k + 1].start_s) ++k;
      // Pitch: glide from the previous note over the first kGlide_s of each note.
      double f = notes[k].frequency_hz;
      if (k > first && t - notes[k].start_s < kGlide_s) {
        const double u = (t - notes[k].start_s) / kGlide_s;
        const double s = u * u * (3.0 - 2.0 * u);
        f = notes[k - 1].frequency_hz *
            std::pow(notes[k].frequency_hz / notes[k - 1].frequency_hz, s);
      }
      // Vibrato after the note has settled.
      const double since = t - notes[k].start_s;
      const double depth = std::clamp((since - 0.2) / 0.3, 0.0, 1.0) * 0.35;  // semitones
      f *= std::pow(2.0, depth * std::sin(kTwoPi * 5.5 * t) / 12.0);
      phase += kTwoPi * f / sample_rate;
      if (phase > 1e4) phase = std::fmod(phase, kTwoPi);
      // A breath swells in over 150 ms and fades over 200 ms.
      const double env =
          std::clamp((t - t0) / 0.15, 0.0, 1.0) * std::clamp((t1 - t) / 0.2, 0.0, 1.0);
      double v = 0.0;
      for (int h = 0; h < 8; ++h)
        if ((h + 1) * f < 0.45 * sample_rate) v += kHarmonics[h] * std::sin((h + 1) * phase);
      out[i] += float(amplitude * env * v / norm);
    }
    first = last + 1;
  }
}

}  // namespace kp::synth
