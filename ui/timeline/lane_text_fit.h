#pragma once
// Keeps the text of the stacked lanes readable at any text size (File > Preferences offers up to
// 300 %) and in any language: every lane is at least a few lines of text high, its vertical label
// is shortened with "..." to the lane's height rather than run into the next lane's, and its
// value axis shows only as many ticks as fit. QCustomPlot copies the font once, when an axis is
// made; setFont() hands it a new one when the interface's font changes.
#include <vector>

#include <QFont>

class QCPAxis;
class QCPAxisRect;
class QCustomPlot;

namespace kp::ui {

class LaneTextFit {
public:
  explicit LaneTextFit(QCustomPlot* plot) : plot_(plot) {}

  // min_lines: the lane's least height in lines of text.
  void addLane(QCPAxisRect* rect, double min_lines);
  // The interface font for every axis, and the lanes' least heights from it.
  void setFont(const QFont& font);
  // The least height of all the lanes and the time axis, in pixels.
  int minimumHeight() const;
  // After a layout: labels and tick counts for the lanes' sizes now. True when something changed
  // (then one more replot shows it).
  bool fit();
  // An axis label as its lane set it, before it was shortened (the tooltip over the label).
  static QString fullLabel(const QCPAxis* axis);

private:
  struct Lane {
    QCPAxisRect* rect;
    double min_lines;
  };
  QCustomPlot* plot_;
  std::vector<Lane> lanes_;
  QFont font_;
};

}  // namespace kp::ui
