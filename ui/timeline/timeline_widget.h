#pragma once
// The timeline: stacked lanes (spectrogram, onsets, the five speed curves, key poses) sharing one
// time axis (TimelineViewport) and one play cursor (TimeCursor). Moving the cursor redraws only
// the cursor layer, so playback costs almost nothing; moving the view resamples the spectrogram
// at screen resolution and replots once.
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <QWidget>

#include "analysis_snapshot.h"
#include "timeline/lane_text_fit.h"

class QCustomPlot;
class QScrollArea;
class QCPItemStraightLine;
class QCPItemRect;
class QCPAxisRect;
class QCPPainter;

namespace kp {
struct DanceStructure;
}

namespace kp::ui {

class BeatLines;
class KeyPoseLane;
class OnsetLane;
class SpectrogramLane;
class SpeedLane;
class StructureLane;
class ThresholdDrag;
class TimeCursor;
class TimelineLane;
class TimelineMouse;
class TimelineViewport;

class TimelineWidget : public QWidget {
  Q_OBJECT
public:
  TimelineWidget(TimeCursor* cursor, TimelineViewport* viewport, QWidget* parent = nullptr);
  ~TimelineWidget() override;

  void setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot);
  void setLogFrequency(bool log);
  bool logFrequency() const;

  QCustomPlot* plot() const { return plot_; }
  KeyPoseLane* keyPoseLane() const { return key_pose_lane_; }
  StructureLane* structureLane() const { return structure_lane_; }
  OnsetLane* onsetLane() const { return onset_lane_; }
  // The structure as resolved (ui/structure/structure_resolver.h): drawn on the Structure lane.
  void setStructure(const DanceStructure& structure);
  // Where the key poses would fall on the music under two candidate clocks (OnsetLane).
  void setClockPreview(const std::vector<double>& best, const std::vector<double>& second);
  TimeCursor* cursor() const { return cursor_; }
  TimelineViewport* viewport() const { return viewport_; }
  TimelineMouse* mouse() const { return mouse_; }
  // The beat lines of the spectrogram and onset lanes (BeatEditBinding edits them).
  std::vector<BeatLines*> beatLines() const;
  std::vector<QCPAxisRect*> beatLaneRects() const;
  const std::vector<SpeedLane*>& speedLanes() const { return speed_lanes_; }
  ThresholdDrag* thresholdDrag() const { return threshold_drag_; }
  std::shared_ptr<const AnalysisSnapshot> snapshot() const { return snapshot_; }

  // Pixel <-> time on the shared axis (widget coordinates of the plot).
  double timeAt(int x) const;
  int xAt(double time_s) const;
  QCPAxisRect* laneRectAt(const QPoint& pos) const;

  // The selected time range (Shift-drag), if any; zoomToSelection() fits the view to it.
  std::optional<std::pair<double, double>> selection() const { return selection_; }
  void setSelection(std::optional<std::pair<double, double>> range);
  void zoomToSelection();

  long long replotCount() const { return replots_; }
  // Full redraw now (benchmarks and tests; normal updates are queued).
  void replotNow();
  // Draws the timeline laid out at `size` onto `painter` (a picture export), without the play
  // cursor; the widget itself is left as it was.
  void paintPicture(QCPPainter& painter, const QSize& size);

signals:
  // A threshold line was dragged on its speed curve: the parameter's new value, in its own unit
  // (a fraction of the reference speed). Once per change of value, not throttled: the parameter
  // panel throttles the re-runs.
  void thresholdDragged(const QString& parameter_key, double value);

protected:
  void changeEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  void addLane(TimelineLane* lane);
  // The interface font for the lanes' text, and the least height at which all of it is readable
  // (below it, the lanes scroll).
  void applyFont();
  static constexpr int kMinimumHeight = 360;
  void applyRange(double start, double end);
  void moveCursorLines(double time_s);

  TimeCursor* cursor_;
  TimelineViewport* viewport_;
  QCustomPlot* plot_;
  QScrollArea* scroll_ = nullptr;
  TimelineMouse* mouse_ = nullptr;
  std::vector<std::unique_ptr<TimelineLane>> lanes_;
  SpectrogramLane* spectrogram_lane_ = nullptr;
  OnsetLane* onset_lane_ = nullptr;
  std::vector<SpeedLane*> speed_lanes_;
  KeyPoseLane* key_pose_lane_ = nullptr;
  StructureLane* structure_lane_ = nullptr;
  ThresholdDrag* threshold_drag_ = nullptr;
  std::vector<QCPItemStraightLine*> cursor_lines_;  // one per lane, on the cursor layer
  std::vector<QCPItemRect*> selection_rects_;
  std::optional<std::pair<double, double>> selection_;
  std::shared_ptr<const AnalysisSnapshot> snapshot_;
  long long replots_ = 0;
  LaneTextFit text_fit_;
};

}  // namespace kp::ui
