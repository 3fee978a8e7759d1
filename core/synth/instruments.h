#pragma once
// The voices of the built-in synthesizer. Each one adds a note into a mono buffer starting at an
// exact sample, so a note's onset is where the score says it is.
#include <cstddef>
#include <vector>

#include "synth/synth_random.h"

namespace kp::synth {

// A plucked string by the Karplus-Strong algorithm (Karplus & Strong 1983, "Digital synthesis of
// plucked-string and drum timbres", Computer Music Journal 7(2)), with a first-order all-pass for
// the fractional part of the delay (Jaffe & Smith 1983) so the pitch is right at any sample rate.
void add_pluck(std::vector<float>& out, double sample_rate, std::size_t start, double frequency_hz,
               double amplitude, double ring_s, RandomSource& random);

// A kick drum: a sine falling from 150 to 50 Hz with an exponential decay, and a short click.
void add_kick(std::vector<float>& out, double sample_rate, std::size_t start, double amplitude);
// A snare: a noise burst through a one-pole high-pass over a short 190 Hz tone.
void add_snare(std::vector<float>& out, double sample_rate, std::size_t start, double amplitude,
               RandomSource& random);
// A closed hi-hat: differentiated noise with a 25 ms decay.
void add_hat(std::vector<float>& out, double sample_rate, std::size_t start, double amplitude,
             RandomSource& random);
// A drone (root, fifth, octave) over [start, end) that swells in and out over `fade_s`, with no
// attack: it fills an intro without putting onsets in it.
void add_drone(std::vector<float>& out, double sample_rate, std::size_t start, std::size_t end,
               double frequency_hz, double amplitude, double fade_s);

}  // namespace kp::synth
