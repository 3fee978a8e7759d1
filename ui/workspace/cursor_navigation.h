#pragma once
// Where the keyboard moves the cursor: one frame, a beat, a key pose. Pure functions of sorted
// time lists, so the rules (strictly after / before, a small tolerance for "at") are tested alone.
#include <vector>

namespace kp::ui {

// Within this of a time counts as "at" it: the next beat from a beat is the one after it.
inline constexpr double kAtTolerance_s = 1e-4;

// Next / previous time in `sorted` strictly after / before t (beyond the tolerance); returns t
// itself when there is none.
double next_time(const std::vector<double>& sorted, double t);
double previous_time(const std::vector<double>& sorted, double t);

// The time `frames` motion frames from t (negative: back), on the frame grid of rate and start.
double step_frames(double t, int frames, double frame_rate, double start_s = 0.0);

}  // namespace kp::ui
