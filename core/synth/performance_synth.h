#pragma once
// A whole synthetic performance: music with known beats, a dancer's motion (39 Plug-in Gait
// markers and a 21-joint skeleton) with known key poses and decoys, and the settings that made
// it. Deterministic per seed: the same settings give the same files, byte for byte.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "audio/audio_buffer.h"
#include "motion/bvh_document.h"
#include "motion/motion_clip.h"
#include "synth/choreography.h"
#include "synth/music_synth.h"
#include "synth/phrase_choreography.h"
#include "synth/second_dancer.h"
#include "synth/tempo_map.h"

namespace kp::synth {

struct SynthSettings {
  uint64_t seed = 1;
  double duration_s = 30.0;
  double bpm = 100.0;
  std::optional<double> accelerate_to_bpm;  // linear from bpm at the first beat to this at the end
  std::string tempo_map;                    // "TIME:BPM,..." (overrides bpm and accelerate)
  double fps = 120.0;
  double sample_rate = 44100.0;
  double intro_s = 2.0;  // time before the first beat
  IntroKind intro = IntroKind::Drone;
  bool drums = true;
  bool offbeat_notes = true;
  double offbeat_level = 0.6;
  bool stereo = false;    // music.wav in two channels (strings left, drums right)
  double noise_mm = 0.0;  // s.d. of white noise on every marker coordinate
  int gaps = 0;           // missing-marker stretches (NaN) in the C3D
  double gap_min_s = 0.03, gap_max_s = 0.15;
  double offset_s = 0.0;   // audio time = offset + motion time * (1 + drift)
  double drift_ppm = 0.0;  // the capture clock running fast (+) or slow (-)
  // The music accents the beats of the key poses (music_synth.h, MusicSettings::accents): the
  // dancer's stops then tell one beat from the next, as in a folk dance whose drum marks them.
  bool accent_key_poses = false;
  // Harder material (synth/styled_music.h, synth/rubato.h; bench/README.md "Harder sets"); these
  // defaults change nothing.
  MusicStyle style = MusicStyle::Plucked;
  int beats_per_bar = 4;     // 2, 3 or 4
  int subdivision = 2;       // notes per beat; 3 is compound time (6/8 = 2 beats of 3)
  double swing = 0.5;        // where the off-beat falls in the beat (2/3: triplet swing)
  double syncopation = 0.0;  // chance that a weak beat's note is anticipated
  double rubato = 0.0;       // size of the tempo's expressive wandering (0.08: about 8 %)
  DanceSettings dance;       // dance.continuous: a dancer who rarely stops
  // A choreography of repeated phrases instead (truth: each primitive's movement class).
  std::optional<PhraseSettings> phrases;
  // The same choreography danced by another body with known timing errors at the key poses.
  std::optional<SecondDancerSettings> second_dancer;
};

// Throws std::invalid_argument naming the first setting out of its range.
void validate(const SynthSettings& settings);
TempoMap tempo_map_of(const SynthSettings& settings);

struct TruthGap {
  std::string marker;
  int first_frame = 0, frame_count = 0;
  double start_s = 0.0, end_s = 0.0;  // motion clock
};

struct Performance {
  SynthSettings settings;
  TempoMap tempo;
  std::vector<double> beats_audio_s;  // audio clock (the music's own)
  std::vector<double> beats_s;        // motion clock
  MusicScore score;                   // audio clock
  AudioBuffer music;                  // the mono mix (what load_audio gives for the file)
  std::vector<float> music_stereo;    // interleaved left/right when settings.stereo, else empty
  Choreography dance;                 // audio clock
  MotionClip markers;                 // 39 markers with noise and gaps
  MotionClip joints;                  // 21 joints, clean, with the skeleton's parents
  BvhDocument bvh;                    // the same skeleton, Y-up centimetres
  std::vector<TruthGap> gaps;
  std::vector<double> key_pose_com_speed;  // m/s of the true centre of mass at each key pose
  std::vector<double> decoy_com_speed;     // ... and at each decoy (it keeps moving)
  std::vector<TruthPrimitive> primitives;  // with settings.phrases: the classes (audio clock)
  // With settings.second_dancer: how late (+) each key pose is danced, s; the key poses'
  // part_times_s include it, their time_s stays the beat they belong to.
  std::vector<double> timing_errors_s;

  // The two clocks: audio = offset + motion * (1 + drift_ppm / 1e6).
  double motion_time(double audio_time) const {
    return (audio_time - settings.offset_s) / (1.0 + settings.drift_ppm * 1e-6);
  }
  double audio_time(double motion_time) const {
    return settings.offset_s + motion_time * (1.0 + settings.drift_ppm * 1e-6);
  }
};

Performance synthesize_performance(const SynthSettings& settings);

enum class MotionFormat { C3d, Bvh, Both };

struct WrittenFiles {
  std::string directory, music, c3d, bvh, truth;  // "" when not written
};

// Writes music.wav, motion.c3d and/or motion.bvh, and truth.json into `directory` (created when
// missing). Throws FileError when a file cannot be written.
WrittenFiles write_performance(const Performance& performance, const std::string& directory,
                               MotionFormat format);

}  // namespace kp::synth
