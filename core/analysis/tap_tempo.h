#pragma once
// A tempo and a phase from taps: the times at which a user pressed a key along with the music
// (or the lines of a tap file, `--tap-times T.txt`). A tap may be missing or doubled; the taps are
// fitted to a grid t_k = first + k * period by least squares, each tap on its nearest grid beat.
#include <optional>
#include <string>
#include <vector>

namespace kp {

struct TapTempo {
  double period_s = 0.0;
  double bpm = 0.0;
  double first_beat_s = 0.0;  // the grid's beat at or just before the first tap used
  int taps_used = 0;
};

// Needs at least 3 taps with a plausible interval (0.2-2 s, 30-300 BPM); taps more than a
// quarter period off the fitted grid are left out of the fit. Times ascending, seconds.
std::optional<TapTempo> tempo_from_taps(std::vector<double> taps);

// One time in seconds per line: the first number of each line (so an Audacity label track, whose
// lines are "start end label", reads too); '#' starts a comment. Throws FileError naming the file
// and line for an unreadable file or a line without a time.
std::vector<double> read_tap_times(const std::string& path);

}  // namespace kp
