#pragma once
// The timeline's long curves as QCustomPlot draws them, built in the analysis worker: the speeds
// of the five parts (72,000 samples each for 10 minutes at 120 fps) and the onset function D(t)
// (103,000). Copying them into QCPGraph on the UI thread, with the percentile that scales each
// speed axis, was most of the UI thread's stall when a snapshot arrived; the lanes now swap the
// shared containers in, which copies nothing. Nothing modifies a container once built.
#include <array>

#include <QSharedPointer>

#include "analysis/time_mapping.h"
#include "audio/audio_analysis.h"
#include "motion/speed_curves.h"

class QCPGraphData;
template <class DataType>
class QCPDataContainer;
using QCPGraphDataContainer = QCPDataContainer<QCPGraphData>;

namespace kp::ui {

struct SpeedPlotData {
  // Per Part: time (motion clock) -> speed in m/s; NaN where the speed is unknown, which QCPGraph
  // draws as a break in the line.
  std::array<QSharedPointer<QCPGraphDataContainer>, kPartCount> curves;
  // Per Part: a little over the 99.5th percentile of the known speeds (one spike must not flatten
  // the rest of the lane); 0 when none is known.
  std::array<double, kPartCount> tops{};
};

struct OnsetPlotData {
  // D(t) scaled so that its loudest onset is 1 (it has no physical unit worth an axis), keyed by
  // motion time (clocks.motion_time of its audio time).
  QSharedPointer<QCPGraphDataContainer> curve;
  TimeMapping clocks;
};

SpeedPlotData speed_plot_data(const SpeedCurves& speeds);
OnsetPlotData onset_plot_data(const OnsetFunction& onset, const TimeMapping& clocks);

}  // namespace kp::ui
