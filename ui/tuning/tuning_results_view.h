#pragma once
// The tuning panel's results box: the music-aware method and the motion-only baseline
// side by side - how many key poses each finds with the current thresholds and, once a reference
// is loaded, each one's detection rate, false detections and F1 (core/eval/key_pose_matching.h),
// refreshed on every re-run.
#include <array>
#include <optional>
#include <vector>

#include <QGroupBox>

#include "analysis/analysis_result.h"
#include "eval/key_pose_matching.h"

class QLabel;

namespace kp::ui {

class TuningResultsView : public QGroupBox {
  Q_OBJECT
public:
  explicit TuningResultsView(QWidget* parent = nullptr);

  // What one column shows: index 0 music-aware, 1 motion-only (as keyposes_by_method).
  struct Figures {
    int keyposes = 0;
    std::optional<KeyPoseScore> score;  // set only with a reference
  };
  const Figures& figures(int method) const { return figures_[method]; }
  bool hasResult() const { return has_result_; }

  // Reference key pose times (motion clock, seconds); empty: none loaded.
  void setReference(std::vector<double> times_s);
  void showResult(const AnalysisResult& result);

private:
  void rescore();
  void showFigures();

  std::vector<double> reference_;
  std::array<std::vector<double>, 2> detected_;
  double tolerance_s_ = 0.0;
  std::array<Figures, 2> figures_;
  bool has_result_ = false;
  // [row][method]: key poses, detection rate, false detections, F1.
  std::array<std::array<QLabel*, 2>, 4> cells_{};
  QLabel* tolerance_label_ = nullptr;
};

}  // namespace kp::ui
