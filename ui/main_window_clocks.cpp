// MainWindow's clocks and rhythm: the tempo button's corrections, tap tempo (T) and Analysis >
// Estimate offset. Each answer is one input of the session (ui/review_session.h), one undo step;
// this file only asks and hands it over.
#include <algorithm>
#include <cmath>
#include <utility>

#include <QStatusBar>
#include <QTimer>

#include "analysis/tap_tempo.h"
#include "audio/beat_tracker.h"
#include "main_window.h"
#include "playback/playback_clock.h"
#include "playback/transport.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "runner/analysis_runner.h"
#include "time_cursor.h"
#include "timeline/timeline_widget.h"
#include "workspace/message_banner.h"
#include "workspace/offset_estimate_dialog.h"

namespace kp::ui {

// The beat the master is looking at: the analysis's beat nearest the cursor (the cursor when there
// are none). Beats of the music (its own, or guided by a tempo given with it) from an analysis made
// before the clocks last moved (its re-run still going) are where the clocks in use now put them.
double MainWindow::beatAtCursor() const {
  const double now = cursor_->time();
  const AnalysisResult& result = *snapshot_->result;
  std::vector<double> beats = result.beats.times_s;
  const bool musics = result.beat_source == "music" ||
                      (result.beat_source == "tempo" && session_->tempoFollowsMusic());
  if (musics && !session_->musicPath().isEmpty()) {
    const TimeMapping made = result.clocks(), current = session_->clocks();
    if (!(made == current))
      for (double& t : beats) t = current.motion_time(made.audio_time(t));
  }
  return beats.empty() ? now : beats[nearest_index(beats, now)];
}

void MainWindow::setTempoFactor(double factor) {
  if (!snapshot_ || !snapshot_->result || snapshot_->result->beats.bpm <= 0) return;
  // The grid keeps the beat nearest the cursor, the one the master is looking at.
  tempo_tapped_ = false;
  session_->setTempoPrior(snapshot_->result->beats.bpm * factor, beatAtCursor());
}

void MainWindow::markDownbeat() {
  if (!snapshot_ || !snapshot_->result || snapshot_->result->beats.times_s.empty()) {
    statusBar()->showMessage(tr("There are no beats yet to start a bar on."), 5000);
    return;
  }
  session_->setDownbeat(beatAtCursor());
}

void MainWindow::tapTempo() {
  if (!transport_->playing()) {
    statusBar()->showMessage(tr("Tap along while the music plays (Space plays)."), 5000);
    return;
  }
  // The playback clock's own time, not the cursor (which its ticker moves every few ms).
  taps_.push_back(transport_->clocks().motion_time(transport_->clock()->position()));
  statusBar()->showMessage(tr("Tap %1").arg(taps_.size()), 2500);
  tap_timer_->start();  // the taps end with a pause
}

void MainWindow::finishTaps() {
  std::vector<double> taps = std::exchange(taps_, {});
  const std::optional<TapTempo> tempo = tempo_from_taps(std::move(taps));
  if (!tempo) {
    statusBar()->showMessage(tr("Tap at least four beats, evenly, to give a tempo."), 5000);
    return;
  }
  tempo_tapped_ = true;
  session_->setTempoPrior(tempo->bpm, tempo->first_beat_s);
  statusBar()->showMessage(
      tr("Tapped tempo: %1 BPM from %2 taps").arg(tempo->bpm, 0, 'f', 1).arg(tempo->taps_used),
      5000);
}

void MainWindow::estimateOffset() {
  if (session_->musicPath().isEmpty() || session_->motionPath().isEmpty()) {
    showError(tr("The offset is estimated from the music and the motion: open both first."));
    return;
  }
  AnalysisJob job = session_->job();
  job.estimate_offset = true;  // the clocks in use stay until the master applies the estimate
  offset_estimate_pending_ = true;
  runner_->request(job);
}

void MainWindow::showOffsetEstimate(const OffsetEstimate& estimate) {
  if (!estimate.found) {
    banner_->show(MessageBanner::Kind::Notice,
                  tr("The offset cannot be estimated: too few stops, or no beats in the music."));
    return;
  }
  // Before anything changes, the timeline shows where the key poses would fall on the music
  // (the onset lane, drawn on the clocks in use) with each candidate, while the master decides.
  const TimeMapping current = session_->clocks();
  const auto moved = [&](const OffsetCandidate& c, bool shown) {
    std::vector<double> times;
    if (shown)
      for (double t : review()->document().active_key_pose_times())
        times.push_back(current.motion_time(c.mapping.audio_time(t)));
    return times;
  };
  // A runner-up with no support (none found a quarter beat away) is not drawn.
  timeline_->setClockPreview(moved(estimate.best, true),
                             moved(estimate.second, estimate.second.score > 0));
  if (property("noDialogs").toBool()) return;
  const auto chosen = OffsetEstimateDialog::ask(this, estimate, current);
  timeline_->setClockPreview({}, {});
  if (chosen) session_->setClocks(*chosen);
}

}  // namespace kp::ui
