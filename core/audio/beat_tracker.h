#pragma once
// Beat times from the onset function: the paper's pulse-train phase and local refinement
// (eq. 4, Fig. 3), and a dynamic-programming tracker that follows a changing tempo.
// Positions are fractional frames of the onset function.
#include <vector>

namespace kp {

// `c` minus its mean over ±half_window values (at least 1), in time linear in the length.
std::vector<float> minus_local_mean(const std::vector<float>& c, long half_window);

// The curve a tempo and beat tracker reads: `c` minus its mean over ±half_window values (so that a
// dense passage, or a long stillness, does not look like one long event), half-wave rectified, at
// unit RMS.
std::vector<float> detrended_novelty(const std::vector<float>& c, long half_window);

// Paper: the phase t_st in [0, period) maximising R_DP (eq. 4) for a pulse train of the given
// period, the grid t_st + k * period over the whole signal, and each grid beat moved to the
// maximum of D within +-15 % of a period (Fig. 3), refined to a fraction of a frame.
std::vector<double> paper_beat_frames(const std::vector<float>& d, double period);

// The beat sequence maximising sum of novelty at the beats minus tightness * log(interval /
// local period)^2 per interval (dynamic programming, after Ellis 2007, "Beat tracking by
// dynamic programming", J. New Music Research 36(1)). `period` gives the local period (frames)
// at every frame. Returns integer frames.
std::vector<double> dp_beat_frames(const std::vector<float>& novelty,
                                   const std::vector<double>& period, double tightness);

// When is a pulse train of alternating strength really beats and off-beats? The weaker half's
// mean onset strength d, over 8 pulses, against the stronger's: below `ratio` the weak pulses
// are off-beats (they are all but absent); at a pulse rate above `fast_bpm`, already below
// `fast_ratio` (a dance beat is rarely that fast, so its alternate pulses must be nearly as
// strong to count as beats). Kick on 1 and 3 with snare on 2 and 4 gives 0.26-0.28 and must stay
// beats; off-beat notes under a 70-85 BPM beat give 0.08-0.56 at 140-171 BPM. Measured on the
// synthetic sets of tests/core/audio and of `keypose synth --set 24`.
struct AlternationRule {
  double frame_rate = 0.0;  // frames of d per second
  double ratio = 0.15;
  double fast_bpm = 145.0;
  double fast_ratio = 0.65;
};

// Guards against tracking twice the tempo: where the beats alternate by `rule`, the weak ones
// are off-beats and the period there doubles (when 2 * period <= max_period), decided by
// majority over each stretch of the tempo path without an octave jump. Returns true if any
// period changed.
bool double_period_where_alternating(const std::vector<float>& d, const std::vector<double>& beats,
                                     int radius, const AlternationRule& rule, double max_period,
                                     std::vector<double>& period);

// Moves each beat to the largest value of d within +-radius frames, then to a fraction of a
// frame by parabolic interpolation.
void snap_to_peaks(const std::vector<float>& d, int radius, std::vector<double>& beats);

// The index of the value in `sorted` (ascending, not empty) nearest t.
std::size_t nearest_index(const std::vector<double>& sorted, double t);

// Confidence of each beat: the largest d within +-radius frames of it, relative to the median
// of that value over the beats where there is sound (above a hundredth of the loudest), clamped
// to [0, 1].
std::vector<double> beat_confidence(const std::vector<float>& d, int radius,
                                    const std::vector<double>& beats);

// Which beats have music under them: false for the leading beats whose confidence is below
// `edge_threshold` (an intro: a drone swelling in has no onsets as strong as the music's), the
// trailing ones below `threshold` (a piece may end on a soft beat), and inner runs of at least
// `min_run` consecutive beats below `threshold`.
std::vector<bool> supported_beats(const std::vector<double>& confidence, double threshold,
                                  int min_run, double edge_threshold);

}  // namespace kp
