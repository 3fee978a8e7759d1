#include "timeline/beat_snap.h"

#include <algorithm>
#include <cmath>

namespace kp::ui {

namespace {
// Peaks lower than this fraction of the loudest onset are the noise between the notes.
constexpr float kPeakFraction = 0.1f;
}  // namespace

float largest_onset(const OnsetFunction& onset) {
  float peak = 0.0f;
  for (float v : onset.values)
    if (std::isfinite(v)) peak = std::max(peak, v);
  return peak;
}

BeatSnapTarget snap_beat(const BeatSnapGrid& grid, double time_s, double tolerance_s,
                         bool free_move) {
  const BeatSnapTarget raw{time_s, BeatSnapKind::None};
  if (free_move || !std::isfinite(time_s)) return raw;
  const OnsetFunction* d = grid.onset;
  if (d && d->frame_rate > 0 && !d->values.empty()) {
    const int n = int(d->values.size());
    // Frame index of a motion-clock time on the onset function's audio-clock grid.
    auto frame_of = [&](double t) {
      return (grid.clocks.audio_time(t) - d->first_time_s) * d->frame_rate;
    };
    const int lo = std::max(1, int(std::ceil(frame_of(time_s - tolerance_s))));
    const int hi = std::min(n - 2, int(std::floor(frame_of(time_s + tolerance_s))));
    int best = -1;
    for (int i = lo; i <= hi; ++i) {
      const float v = d->values[std::size_t(i)];
      const bool local_max =
          v > d->values[std::size_t(i - 1)] && v >= d->values[std::size_t(i + 1)];
      if (local_max && v >= kPeakFraction * grid.onset_peak &&
          (best < 0 || v > d->values[std::size_t(best)]))
        best = i;
    }
    if (best >= 0) return {grid.clocks.motion_time(d->time(best)), BeatSnapKind::OnsetPeak};
    const long nearest = std::lround(frame_of(time_s));
    if (nearest >= 0 && nearest < n)
      return {grid.clocks.motion_time(d->time(int(nearest))), BeatSnapKind::Frame};
  }
  if (grid.motion_rate > 0) {
    const double f = std::round((time_s - grid.motion_start_s) * grid.motion_rate);
    return {grid.motion_start_s + f / grid.motion_rate, BeatSnapKind::Frame};
  }
  return raw;
}

}  // namespace kp::ui
