#pragma once
// Dragging a threshold line on its speed curve. Each speed lane draws its thresholds in
// m/s, but the parameters are fractions of the part's reference speed, floored by a noise level
// (core/analysis/part_candidates.h). A drag turns the pointer's height into that fraction
// (rounded to the parameter's step, as the panel's slider rounds), and draws the line where the
// rule will put it, computed by the core's own part_thresholds(): so a line held below its noise
// floor stays on the floor, and says so. Every lane whose line follows the same parameter (both
// hands, both feet) moves with it. Each new value is announced once (valueDragged), for the
// parameter panel to apply through its usual throttled path; a re-run arriving mid-drag does not
// make the line jump (reapply()). Esc (cancel()) puts the value from before the drag back.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QPen>
#include <QPoint>

#include "analysis/parameters.h"
#include "analysis/part_candidates.h"
#include "analysis_snapshot.h"

class QCPItemStraightLine;
class QCPItemText;
class QCustomPlot;

namespace kp::ui {

class SpeedLane;

class ThresholdDrag : public QObject {
  Q_OBJECT
public:
  ThresholdDrag(QCustomPlot* plot, std::vector<SpeedLane*> lanes, QObject* parent = nullptr);

  struct Line {
    SpeedLane* lane = nullptr;
    bool peak = false;  // the upper (peak) line, else the stop line
    explicit operator bool() const { return lane != nullptr; }
  };
  // The threshold line within `pixels` of pos (plot coordinates), if any.
  Line lineAt(const QPoint& pos, int pixels) const;
  // When the lane's two lines lie on one another (the peak held at the stop speed), the one a
  // drag by dy pixels pulls away: up, the peak line; down, the stop line.
  Line pulledApart(const Line& line, int dy) const;
  // The parameter a line sets ("hands.stop_ratio", ...).
  static std::string parameterOf(const Line& line);

  void setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot);
  bool begin(const Line& line);
  void dragTo(const QPoint& pos);  // the pointer, plot coordinates (its height sets the value)
  void end();
  void cancel();
  bool dragging() const { return bool(line_); }
  // After a new analysis redrew the lanes mid-drag: the lines and the value axis as dragged.
  void reapply();

  // The dragged parameter's value now, and its line's height in m/s (tests, the label).
  double value() const;
  double lineSpeed() const;
  QString labelText() const;

signals:
  void valueDragged(const QString& parameter_key, double value);

private:
  static QCPItemStraightLine* itemOf(const Line& line);
  void placeLines();
  void updateLabel(const QPoint& pos);

  QCustomPlot* plot_;
  std::vector<SpeedLane*> lanes_;
  QCPItemText* label_;
  std::shared_ptr<const AnalysisSnapshot> snapshot_;
  Parameters parameters_;  // the analysis's, with the dragged value
  SpeedScale scale_;
  Line line_;
  std::string key_;
  double before_ = 0.0;
  QPen pen_;  // the line's own pen: while dragged it is drawn bolder
  double range_lower_ = 0.0, range_upper_ = 1.0;  // the lane's value axis when the drag began
};

}  // namespace kp::ui
