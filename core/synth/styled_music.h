#pragma once
// Harder music for the beat tracker than the original score of music_synth.cpp: metres of 2, 3
// and 4 beats, compound time (6/8: three notes to the beat), swing, syncopation (a weak beat's
// note anticipated by an off-beat), off-beats louder than the beats, and a folk arrangement of a
// sung line over a shamisen with no drums. A MusicSettings that asks for none of these renders
// the original score, note for note (music_synth.cpp), so that existing seeds keep their files.
#include <vector>

#include "audio/audio_buffer.h"
#include "synth/music_synth.h"
#include "synth/synth_random.h"

namespace kp::synth {

// True when `settings` asks for anything the original score does not have.
bool uses_styled_score(const MusicSettings& settings);

// The styled score (see music_synth.h for the arguments). Deterministic for a random source.
AudioBuffer synthesize_styled_music(const std::vector<double>& beats, double duration_s,
                                    const MusicSettings& settings, RandomSource& random,
                                    MusicScore* score, std::vector<float>* stereo);

// The final mix of the two stems (strings with the drone or voice, and drums), shared with the
// original score: peak at 0.9 of full scale; strings lean left and drums right in stereo.
AudioBuffer mix_stems(const std::vector<float>& strings, const std::vector<float>& drums,
                      double sample_rate, std::vector<float>* stereo);

}  // namespace kp::synth
