#pragma once
// The permanent part of the status bar: tempo, beats, key poses and how many are reviewed, plus
// the analysis progress bar with its cancel button while an analysis runs.
#include <optional>
#include <vector>

#include <QWidget>

#include "audio/audio_analysis.h"
#include "eval/key_pose_matching.h"

class QAction;
class QLabel;
class QProgressBar;
class QToolButton;

namespace kp::ui {

class StatusSummary : public QWidget {
  Q_OBJECT
public:
  explicit StatusSummary(QWidget* parent = nullptr);

  // bpm <= 0: unknown. source: where the beats came from (AnalysisResult::beat_source: "music",
  // "motion", "tempo"); `tapped` when the typed-in tempo came from taps.
  void setTempo(double bpm, double period_s, const QString& source = {}, bool tapped = false);
  // The tempi a rhythm read from the motion supports (BeatTrack::tempo_candidates), offered in the
  // tempo button's menu; none for music.
  void setTempoCandidates(const std::vector<TempoCandidate>& candidates);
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
  // The tempo button's menu: the beat grid at `factor` times the tempo shown (2, 1/2, 3/2, 2/3),
  // or back to the detected tempo.
  void tempoFactorRequested(double factor);
  void detectedTempoRequested();
  void downbeatRequested();  // the beat at the cursor starts a bar
  void detectedBarsRequested();
  void tempoRequested(double bpm);  // a candidate chosen

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();

  QLabel* tempo_;
  QToolButton* fix_tempo_;  // the menu of tempo corrections
  QLabel* beats_;
  QLabel* key_poses_;
  QLabel* score_;
  QProgressBar* progress_;
  QToolButton* cancel_;
  double bpm_ = 0.0, period_s_ = 0.0;
  QString source_;
  std::vector<QAction*> candidate_actions_;
  bool tapped_ = false;
  int beat_count_ = 0, key_pose_count_ = 0, reviewed_ = 0;
  std::optional<KeyPoseScore> score_value_;
};

}  // namespace kp::ui
