#pragma once
// Bars over the beats: the meter (2, 3 or 4 beats to the bar) and which beats are downbeats,
// from how the beats' accents repeat. A bar's first beat is where the bass and the kick fall, and
// where the onsets are strongest; a 3/4 bar repeats every three beats, a 4/4 one every four with
// a weaker accent on its third beat, a 2/4 one every two.
#include <vector>

namespace kp {

struct MeterEstimate {
  int meter = 0;            // 2, 3 or 4; 0 when there are too few beats to tell
  int first_downbeat = 0;   // index of the first beat that starts a bar
  double confidence = 0.0;  // in [0, 1]: how much better the chosen meter explains the accents
  std::vector<double> periodicity;  // accent autocorrelation at lags 2, 3, 4 (for reports)
};

// `accent` has one value per beat (larger: more of a downbeat's evidence). Needs 12 beats.
MeterEstimate estimate_meter(const std::vector<double>& accent);

// The accent of each beat: the bass band's rise (weight `bass_weight`) plus the onset strength at
// the beat, each the largest value within +-radius frames and scaled to unit median.
std::vector<double> beat_accents(const std::vector<double>& beat_frames,
                                 const std::vector<float>& onset, const std::vector<float>& bass,
                                 int radius, double bass_weight = 1.0);

// The bars a master marked: the beat nearest `marked_s` starts a bar, and so does every
// `meter`-th beat before and after it (`beats` sorted; empty when there are none or meter < 1).
// A mark before the first beat or after the last counts on at the period there.
std::vector<double> downbeats_through(const std::vector<double>& beats, int meter, double marked_s);

}  // namespace kp
