#pragma once
// The built-in synthesizer's score: plucked-string notes on every beat (and, if asked, on the
// off-beats), drums (kick, snare, hi-hat) or none, and an intro of silence or a drone before the
// first beat. Every note starts on its exact sample, so the beat times are known exactly.
#include <string>
#include <vector>

#include "audio/audio_buffer.h"
#include "synth/synth_random.h"

namespace kp::synth {

enum class IntroKind { Silence, Drone };
// Plucked: the original score (strings on the beats, off-beat notes, drums or none). FolkVoice: a
// sung line over a shamisen (synth/styled_music.h).
enum class MusicStyle { Plucked, FolkVoice };

struct MusicSettings {
  double sample_rate = 44100.0;
  bool drums = true;
  bool offbeat_notes = true;   // plucked notes on the half beats as well
  double offbeat_level = 0.6;  // their loudness relative to the notes on the beat
  IntroKind intro = IntroKind::Drone;
  int beats_per_bar = 4;
  // Extra hits (a deep drum and a clap, as a taiko marks a folk dance's stops), ascending seconds;
  // empty for none. Rendered after everything else, so a piece without them is unchanged.
  std::vector<double> accents = {};
  // Harder material (synth/styled_music.h); these defaults give the original score.
  MusicStyle style = MusicStyle::Plucked;
  int subdivision = 2;  // notes per beat: 2 (simple metre) or 3 (compound, as 6/8)
  double swing = 0.5;   // where the off-beat falls in the beat: 0.5 straight, 2/3 triplet swing
  double syncopation = 0.0;  // chance that a weak beat's note is anticipated by the off-beat
};

struct MusicScore {
  std::vector<double> note_onsets_s;     // every plucked note (beats and off-beats), ascending
  std::vector<double> offbeat_onsets_s;  // the off-beat notes alone
};

// Renders `duration_s` seconds of music whose beats are `beats` (ascending, seconds). The mix
// peaks at 0.9 of full scale. With `stereo` (interleaved left, right), the strings lean left and
// the drums right, and the returned mono buffer is exactly (left + right) / 2, the mix a reader
// of the stereo file makes. Throws std::invalid_argument for a sample rate outside 8-192 kHz.
AudioBuffer synthesize_music(const std::vector<double>& beats, double duration_s,
                             const MusicSettings& settings, RandomSource& random,
                             MusicScore* score = nullptr, std::vector<float>* stereo = nullptr);

}  // namespace kp::synth
