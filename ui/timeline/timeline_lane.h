#pragma once
// One lane of the timeline: a QCustomPlot axis rect whose horizontal axis is the shared time axis
// (seconds, motion clock). Each lane draws one kind of data from an AnalysisSnapshot.
#include <vector>

#include <QString>

#include "analysis_snapshot.h"

class QCPAxisRect;
class QCPGraph;
class QCustomPlot;

namespace kp::ui {

class TimelineLane {
public:
  explicit TimelineLane(QCPAxisRect* rect) : rect_(rect) {}
  virtual ~TimelineLane() = default;
  TimelineLane(const TimelineLane&) = delete;
  TimelineLane& operator=(const TimelineLane&) = delete;

  QCPAxisRect* rect() const { return rect_; }
  // Relative height in the stack of lanes.
  virtual int stretch() const { return 10; }
  // The least height, in lines of text, at which the lane's label and ticks stay readable.
  virtual double minimumTextLines() const { return 3.0; }
  virtual void setSnapshot(const AnalysisSnapshot& snapshot) = 0;
  // Called after the time axis moved and before the replot; lanes with level of detail resample.
  virtual void visibleRangeChanged(double /*start*/, double /*end*/) {}
  // Re-applies every translated string (on QEvent::LanguageChange).
  virtual void retranslate() {}

private:
  QCPAxisRect* rect_;
};

}  // namespace kp::ui
