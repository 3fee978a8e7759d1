#pragma once
// The permanent part of the status bar: tempo, beats, key poses and how many are reviewed, plus
// the analysis progress bar with its cancel button while an analysis runs.
#include <optional>

#include <QWidget>

#include "eval/keypose_matching.h"

class QLabel;
class QProgressBar;
class QToolButton;

namespace kp::ui {

class StatusSummary : public QWidget {
  Q_OBJECT
public:
  explicit StatusSummary(QWidget* parent = nullptr);

  void setTempo(double bpm, double period_s);  // bpm <= 0: unknown
  void setBeatCount(int beats);
  void setKeyPoseCounts(int key_poses, int reviewed);
  // The key poses against the loaded reference (nullopt: no reference, nothing shown).
  void setReferenceScore(std::optional<KeyPoseScore> score);
  void showProgress(double fraction);  // [0, 1]
  void hideProgress();

  QString tempoText() const;
  QString beatText() const;
  QString keyPoseText() const;
  QString scoreText() const;  // "" without a reference
  QProgressBar* progressBar() const { return progress_; }

signals:
  void cancelRequested();

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();

  QLabel* tempo_;
  QLabel* beats_;
  QLabel* key_poses_;
  QLabel* score_;
  QProgressBar* progress_;
  QToolButton* cancel_;
  double bpm_ = 0.0, period_s_ = 0.0;
  int beat_count_ = 0, key_pose_count_ = 0, reviewed_ = 0;
  std::optional<KeyPoseScore> score_value_;
};

}  // namespace kp::ui
