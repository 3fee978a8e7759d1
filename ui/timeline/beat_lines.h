#pragma once
// The beat lines of one lane (the spectrogram and the onset lane each own one): the detected beats
// in the lane's own thin style and the beats a master moved or added in a bolder solid one, so a
// corrected beat reads as corrected at a glance (by width and dash, not colour alone). While a beat
// is dragged, a guide line shows where it will land. Level of detail: the lines are hidden while
// denser than one per few pixels (a 10-minute piece has a thousand beats; drawn all at once they
// only paint the lane over). The bars' first beats (the analysis's downbeats, or those a master
// marked) carry a small triangle at the top of their lines.
#include <vector>

#include <QPen>

class QCPAxisRect;
class QCPGraph;
class QCPItemStraightLine;
class QCustomPlot;

namespace kp::ui {

class BeatLines {
public:
  // `top`: how high the lines reach, in the lane's value units.
  BeatLines(QCustomPlot* plot, QCPAxisRect* rect, const QPen& detected, const QPen& edited,
            double top);
  BeatLines(const BeatLines&) = delete;
  BeatLines& operator=(const BeatLines&) = delete;

  // Times in seconds (motion clock), each list sorted.
  void setBeats(const std::vector<double>& detected, const std::vector<double>& edited);
  // The detected beats of an analysis, shown until a review model supplies the beats.
  void setSnapshotBeats(const std::vector<double>& detected);
  // The downbeats (sorted; from the analysis, whatever the review edits).
  void setBars(const std::vector<double>& downbeats);
  void setFromReview(bool on) { from_review_ = on; }
  void setTop(double top);
  void setNames(const QString& detected, const QString& edited, const QString& bars);

  void visibleRangeChanged(double start, double end, int pixels);
  // Whether the lines are drawn at the current zoom (hidden ones cannot be grabbed either).
  bool shown() const;
  // The guide line of a drag (hidden by hideGuide()).
  void showGuide(double time_s);
  void hideGuide();
  bool guideShown() const;
  double guideTime() const;

  const std::vector<double>& detected() const { return detected_; }
  const std::vector<double>& edited() const { return edited_; }
  const std::vector<double>& bars() const { return bars_; }
  bool barsShown() const;

private:
  void redraw();

  QCPAxisRect* rect_;
  QCPGraph* detected_graph_;
  QCPGraph* edited_graph_;
  QCPGraph* bars_graph_;
  QCPItemStraightLine* guide_;
  std::vector<double> detected_, edited_, bars_;
  double top_;
  bool from_review_ = false;
  double start_ = 0.0, end_ = 0.0;
  int pixels_ = 1;
};

}  // namespace kp::ui
