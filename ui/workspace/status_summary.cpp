#include "workspace/status_summary.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QToolButton>

#include "analysis/body_pulses.h"

namespace kp::ui {

StatusSummary::StatusSummary(QWidget* parent)
    : QWidget(parent),
      tempo_(new QLabel(this)),
      fix_tempo_(new QToolButton(this)),
      beats_(new QLabel(this)),
      key_poses_(new QLabel(this)),
      score_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QToolButton(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(14);
  layout->addWidget(progress_);
  layout->addWidget(cancel_);
  layout->addWidget(tempo_);
  layout->addWidget(fix_tempo_);
  // The usual mistakes of a beat tracker, each one click away (the re-run is one undo step).
  auto* menu = new QMenu(fix_tempo_);
  for (const double factor : {2.0, 0.5, 1.5, 2.0 / 3.0})
    connect(menu->addAction(QString()), &QAction::triggered, this,
            [this, factor] { emit tempoFactorRequested(factor); });
  menu->addSeparator();
  connect(menu->addAction(QString()), &QAction::triggered, this,
          &StatusSummary::detectedTempoRequested);
  connect(menu->addAction(QString()), &QAction::triggered, this, &StatusSummary::downbeatRequested);
  connect(menu->addAction(QString()), &QAction::triggered, this,
          &StatusSummary::detectedBarsRequested);
  fix_tempo_->setMenu(menu);
  fix_tempo_->setPopupMode(QToolButton::InstantPopup);
  fix_tempo_->setEnabled(false);
  layout->addWidget(beats_);
  layout->addWidget(key_poses_);
  layout->addWidget(score_);
  score_->hide();
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(180);
  progress_->setTextVisible(false);
  progress_->hide();
  cancel_->hide();
  connect(cancel_, &QToolButton::clicked, this, &StatusSummary::cancelRequested);
  retranslate();
}

void StatusSummary::retranslate() {
  progress_->setAccessibleName(tr("Analysis progress"));
  cancel_->setText(tr("Cancel"));
  cancel_->setAccessibleName(tr("Cancel the analysis"));
  cancel_->setToolTip(tr("Stop the analysis that is running"));
  tempo_->setAccessibleName(tr("Tempo"));
  fix_tempo_->setText(tr("Fix"));
  fix_tempo_->setAccessibleName(tr("Fix the tempo"));
  fix_tempo_->setToolTip(
      tr("Correct the tempo: twice or half as fast, 3:2 or 2:3 (the beats are "
         "laid out again from the first one), or back to the detected tempo; "
         "or say where the bars start. T taps the tempo while playing."));
  const QList<QAction*> fixes = fix_tempo_->menu()->actions();
  fixes[0]->setText(tr("Twice as fast (×2)"));
  fixes[1]->setText(tr("Half as fast (×½)"));
  fixes[2]->setText(tr("Three beats for two (×3/2)"));
  fixes[3]->setText(tr("Two beats for three (×2/3)"));
  fixes[5]->setText(tr("The detected tempo"));
  fixes[6]->setText(tr("A bar starts on the beat at the cursor"));
  fixes[7]->setText(tr("The detected bars"));
  beats_->setAccessibleName(tr("Beat count"));
  key_poses_->setAccessibleName(tr("Key poses reviewed"));
  tempo_->setText(tempoText());
  beats_->setText(beatText());
  key_poses_->setText(keyPoseText());
  score_->setAccessibleName(tr("Score against the reference"));
  score_->setToolTip(
      tr("Detection rate, false detections and F1 of the key poses against the "
         "imported reference"));
  score_->setText(scoreText());
}

QString StatusSummary::tempoText() const {
  if (bpm_ <= 0) return tr("Tempo: —");
  QString from;
  if (source_ == QLatin1String("music"))
    from = tr("from the music");
  else if (source_ == QLatin1String("motion"))
    from = tr("from the motion");
  else if (source_ == QLatin1String("tempo"))
    from = tapped_ ? tr("tapped") : tr("typed in");
  if (from.isEmpty())
    return tr("Tempo: %1 BPM (beat %2 s)").arg(bpm_, 0, 'f', 1).arg(period_s_, 0, 'f', 3);
  return tr("Tempo: %1 BPM (beat %2 s, %3)")
      .arg(bpm_, 0, 'f', 1)
      .arg(period_s_, 0, 'f', 3)
      .arg(from);
}
QString StatusSummary::beatText() const {
  return tr("%n beat(s)", "", beat_count_);
}
QString StatusSummary::keyPoseText() const {
  return tr("%n key pose(s), %1 reviewed", "", key_pose_count_).arg(reviewed_);
}

QString StatusSummary::scoreText() const {
  if (!score_value_) return {};
  return tr("Reference: detection %1%, %2 false, F1 %3")
      .arg(100.0 * score_value_->detection_rate, 0, 'f', 1)
      .arg(score_value_->false_detections)
      .arg(score_value_->f1, 0, 'f', 3);
}

void StatusSummary::setReferenceScore(std::optional<KeyPoseScore> score) {
  score_value_ = std::move(score);
  score_->setText(scoreText());
  score_->setVisible(score_value_.has_value());
}

void StatusSummary::setTempoCandidates(const std::vector<TempoCandidate>& candidates) {
  QMenu* menu = fix_tempo_->menu();
  for (QAction* a : candidate_actions_) {
    menu->removeAction(a);
    a->deleteLater();
  }
  candidate_actions_.clear();
  if (candidates.empty()) return;
  candidate_actions_.push_back(menu->addSeparator());
  for (const TempoCandidate& c : candidates) {
    const QString text = c.from == body_rhythm_key(BodyRhythm::Bounce)
                             ? tr("%1 BPM (the body's bounce, periodicity %2)")
                         : c.from == body_rhythm_key(BodyRhythm::Steps)
                             ? tr("%1 BPM (the steps, periodicity %2)")
                             : tr("%1 BPM (the motion's support %2)");
    QAction* a = menu->addAction(text.arg(c.bpm, 0, 'f', 1).arg(c.support, 0, 'f', 2));
    const double bpm = c.bpm;
    connect(a, &QAction::triggered, this, [this, bpm] { emit tempoRequested(bpm); });
    candidate_actions_.push_back(a);
  }
}

void StatusSummary::setTempo(double bpm, double period_s, const QString& source, bool tapped) {
  bpm_ = bpm;
  period_s_ = period_s;
  source_ = source;
  tapped_ = tapped;
  fix_tempo_->setEnabled(bpm > 0);
  tempo_->setText(tempoText());
}

void StatusSummary::setBeatCount(int beats) {
  beat_count_ = beats;
  beats_->setText(beatText());
}

void StatusSummary::setKeyPoseCounts(int key_poses, int reviewed) {
  key_pose_count_ = key_poses;
  reviewed_ = reviewed;
  key_poses_->setText(keyPoseText());
}

void StatusSummary::showProgress(double fraction) {
  progress_->setValue(int(fraction * 1000));
  progress_->show();
  cancel_->show();
}

void StatusSummary::hideProgress() {
  progress_->hide();
  cancel_->hide();
}

void StatusSummary::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace kp::ui
