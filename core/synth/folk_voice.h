#pragma once
// A sung line for the folk arrangement (synth/styled_music.h): a harmonic tone with a slow
// attack, vibrato and portamento between notes, so that its note changes give little or no
// onset; the rhythm must come from the shamisen under it.
#include <vector>

namespace kp::synth {

struct VoiceNote {
  double start_s = 0.0, end_s = 0.0;  // the note sounds over [start, end)
  double frequency_hz = 0.0;
};

// Adds the notes (ascending, non-overlapping) into `out`. Consecutive notes closer than 50 ms
// are sung legato: the pitch glides over 90 ms and the voice does not breathe between them.
void add_voice(std::vector<float>& out, double sample_rate, const std::vector<VoiceNote>& notes,
               double amplitude);

}  // namespace kp::synth
