#include "workspace/cursor_navigation.h"

#include <algorithm>
#include <cmath>

namespace kp::ui {

double next_time(const std::vector<double>& sorted, double t) {
  auto it = std::upper_bound(sorted.begin(), sorted.end(), t + kAtTolerance_s);
  return it == sorted.end() ? t : *it;
}

double previous_time(const std::vector<double>& sorted, double t) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), t - kAtTolerance_s);
  return it == sorted.begin() ? t : *std::prev(it);
}

double step_frames(double t, int frames, double frame_rate, double start_s) {
  if (frame_rate <= 0) frame_rate = 100.0;  // no motion: 10 ms steps
  // From the nearest frame, so that stepping always lands on the grid.
  const double frame = std::round((t - start_s) * frame_rate) + frames;
  return start_s + std::max(0.0, frame) / frame_rate;
}

}  // namespace kp::ui
