#pragma once
// Beat times placed on the waveform. D(t) locates an onset only to within a frame (its peak is
// up to a hop early for short sounds, see onset_function.cpp); the key pose rule downstream
// needs a few milliseconds, so each beat moves to the sharpest rise of high-frequency energy
// near it, where one exists.
#include <vector>

#include "audio/sample_source.h"

namespace kp {

// For each time t (s), searches [t - before_s, t + after_s] for the sample n maximising
// E_after(n) / E_before(n), the energy of the differentiated signal in the 4 ms after and
// before n. Moves t there when that rise is at least a factor of 4 (6 dB); otherwise leaves it.
// Reads only the few milliseconds around each time.
void refine_to_attacks(const SampleSource& audio, double before_s, double after_s,
                       std::vector<double>& times_s);

}  // namespace kp
