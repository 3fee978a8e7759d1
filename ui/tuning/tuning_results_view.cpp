#include "tuning/tuning_results_view.h"

#include <QGridLayout>
#include <QLabel>

namespace kp::ui {

namespace {
// Without a beat period (no rhythm at all) a tenth of a second: half a typical quarter-beat span.
constexpr double kFallbackToleranceS = 0.1;
}  // namespace

TuningResultsView::TuningResultsView(QWidget* parent) : QGroupBox(parent) {
  setTitle(tr("Results"));
  setAccessibleName(tr("Tuning results"));
  auto* grid = new QGridLayout(this);
  const std::array<QString, 2> methods = {tr("Music-aware"), tr("Motion only")};
  const std::array<QString, 4> rows = {tr("Key poses"), tr("Detection rate"),
                                       tr("False detections"), tr("F1")};
  for (int m = 0; m < 2; ++m) {
    auto* header = new QLabel(QStringLiteral("<b>%1</b>").arg(methods[m]), this);
    grid->addWidget(header, 0, m + 1, Qt::AlignRight);
  }
  for (int r = 0; r < 4; ++r) {
    grid->addWidget(new QLabel(rows[r], this), r + 1, 0);
    for (int m = 0; m < 2; ++m) {
      auto* cell = new QLabel(QStringLiteral("-"), this);
      cell->setAccessibleName(tr("%1, %2").arg(rows[r], methods[m]));
      cell->setTextInteractionFlags(Qt::TextSelectableByMouse);
      grid->addWidget(cell, r + 1, m + 1, Qt::AlignRight);
      cells_[r][m] = cell;
    }
  }
  tolerance_label_ = new QLabel(this);
  tolerance_label_->setAccessibleName(tr("Scoring tolerance"));
  tolerance_label_->setWordWrap(true);
  grid->addWidget(tolerance_label_, 5, 0, 1, 3);
  showFigures();
}

void TuningResultsView::setReference(std::vector<double> times_s) {
  reference_ = std::move(times_s);
  rescore();
}

void TuningResultsView::showResult(const AnalysisResult& result) {
  for (int m = 0; m < 2; ++m) {
    detected_[m].clear();
    for (const KeyPoseDetection& k : result.keyposes_by_method[m]) detected_[m].push_back(k.time_s);
  }
  tolerance_s_ = result.beats.period_s > 0 ? default_keypose_tolerance(result.beats.period_s)
                                           : kFallbackToleranceS;
  has_result_ = true;
  rescore();
}

void TuningResultsView::rescore() {
  for (int m = 0; m < 2; ++m) {
    figures_[m].keyposes = int(detected_[m].size());
    if (has_result_ && !reference_.empty())
      figures_[m].score = score_keyposes(detected_[m], reference_, tolerance_s_);
    else
      figures_[m].score.reset();
  }
  showFigures();
}

void TuningResultsView::showFigures() {
  const QString none = QStringLiteral("-");
  for (int m = 0; m < 2; ++m) {
    const Figures& f = figures_[m];
    cells_[0][m]->setText(has_result_ ? QString::number(f.keyposes) : none);
    cells_[1][m]->setText(f.score ? tr("%1 %").arg(100.0 * f.score->detection_rate, 0, 'f', 1)
                                  : none);
    cells_[2][m]->setText(f.score ? QString::number(f.score->false_detections) : none);
    cells_[3][m]->setText(f.score ? QString::number(f.score->f1, 'f', 3) : none);
  }
  if (reference_.empty())
    tolerance_label_->setText(tr("Load a reference to score the thresholds."));
  else
    tolerance_label_->setText(
        tr("%n reference key pose(s), matched within %1 s.", nullptr, int(reference_.size()))
            .arg(tolerance_s_, 0, 'f', 3));
}

}  // namespace kp::ui
