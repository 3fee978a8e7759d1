#pragma once
// Expressive timing (rubato: a tempo that wanders by several per cent within a few seconds) is
// smoothed away by the tempogram's 8-s windows, and the dynamic-programming tracker then fights
// the music where the tempo moves. Its beats, though, are mostly right: the local period they
// show (the median of the intervals around each beat), where it agrees with the tempogram's
// within 25 %, is a closer guide for a second pass of the tracker.
#include <vector>

namespace kp {

// Per frame (guide.size() frames): the beats' own local period where it agrees with `guide`,
// else `guide`. `beats` ascending, in frames.
std::vector<double> period_from_beats(const std::vector<double>& beats,
                                      const std::vector<double>& guide);

}  // namespace kp
