#pragma once
// Checks of a beat sequence against the music's metrical structure, for the errors a tempogram
// and its tempo prior make on their own (issue: 3:2 confusions, off-beat phase lock):
//  - triple grouping: a beat grid two subdivisions long over music in threes (6/8 read as 2 of
//    its 3 eighths, or a fast waltz read at every other beat) shows, at the grid's half-period
//    level, accents repeating every 3 half-periods rather than every 2: the beat is then 3/2 of
//    the grid (a compound beat) or 1/2 of it (a fast simple beat in bars of 3), whichever tempo
//    a dance beat is more likely to have;
//  - phase: accompaniment puts its bass on the beat and its chords between (an off-beat may be
//    the louder), so a grid whose midpoints carry clearly more bass than its beats is off by half
//    a period;
//  - phase, where there is no bass: the beats carry the bar (one of every two, three or four is
//    stressed: the downbeat), the off-beats between them are all alike. A grid whose onsets show
//    no bar while its midpoints clearly do is on the off-beats (louder off-beat chords with no
//    drums: a skank, an oom-pah).
// Positions are frames of the onset function.
#include <vector>

namespace kp {

struct MetricalGuardSettings {
  double frame_rate = 0.0;
  double min_bpm = 60.0, max_bpm = 200.0;
  int radius = 1;                 // frames either side of a position searched for its strength
  double fast_beat_bpm = 160.0;   // a simple beat faster than this is less likely than its group
  double grouping_margin = 0.15;  // lag-3 accent correlation must beat lag 2 by this much
  double bass_ratio = 2.0;        // midpoints' bass / beats' bass that means "off by half"
  // Beats' bass / midpoints' bass that means the bass itself is on the beats, so the bar check is
  // not asked (the louder off-beat plucks of a piece with no bass leak 1.8-2.4 times as much into
  // the band at the off-beats as at the beats; a kick on the beat gives 8-17 times).
  double bass_on_beats_ratio = 4.0;
  // A bar pattern is "clear" at this many standard errors (bar_contrast), and the midpoints' must
  // be this many times the beats'.
  double bar_contrast_min = 4.0;
  double bar_contrast_ratio = 3.0;
};

// The factor (1, 0.5 or 1.5) to multiply the beat period by. `strength` is the curve accents
// are read from (the onset novelty with its bass rise); `beats` ascending; `local_period` the
// period (frames) at each frame.
double triple_grouping_factor(const std::vector<float>& strength, const std::vector<double>& beats,
                              const std::vector<double>& local_period,
                              const MetricalGuardSettings& s);

// Where the bass rise falls against the beats: Between when that near the midpoints between the
// beats is bass_ratio times that near the beats, OnBeats when that near the beats is
// bass_on_beats_ratio times that near the midpoints, else (or with no bass at all) Unclear.
enum class BassPhase { Between, OnBeats, Unclear };
BassPhase bass_phase(const std::vector<float>& bass, const std::vector<double>& beats,
                     const MetricalGuardSettings& s);

// How plainly a sequence of accents, one per beat, shows a bar: for bars of 2, 3 and 4 beats,
// how far the strongest place in the bar stands above the others, in standard errors of the
// difference of their means; the largest of the three (0 with fewer than four bars).
double bar_contrast(const std::vector<double>& accent);

// True when the midpoints between the beats show a clear bar pattern and the beats do not (the
// settings' bar_contrast_min and bar_contrast_ratio). For a grid whose bass phase is Unclear.
bool bar_between_beats(const std::vector<float>& strength, const std::vector<double>& beats,
                       const MetricalGuardSettings& s);

// The midpoints between consecutive beats, plus one beyond the last at the same spacing: the
// grid shifted by half a period.
std::vector<double> shifted_by_half(const std::vector<double>& beats);

}  // namespace kp
