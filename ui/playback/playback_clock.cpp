#include "playback/playback_clock.h"

#include <QAudioDevice>
#include <QAudioOutput>
#include <QMediaDevices>
#include <QMediaPlayer>
#include <QUrl>

namespace kp::ui {

namespace {
// A player that reports "playing" but whose position has not moved for this long is stalled.
constexpr qint64 kStallMs = 700;
}  // namespace

PlaybackClock::PlaybackClock(QObject* parent) : QObject(parent) {
  since_anchor_.start();
}

PlaybackClock::~PlaybackClock() = default;

void PlaybackClock::setSource(const QString& audio_path) {
  pause();
  delete player_;
  player_ = nullptr;
  output_ = nullptr;
  silent_ = false;
  silent_reason_.clear();
  if (audio_path.isEmpty()) return;
  if (QMediaDevices::audioOutputs().isEmpty()) {
    fallBackToSilence(tr("No sound device: playing silently."), 0.0);
    return;
  }
  player_ = new QMediaPlayer(this);
  output_ = new QAudioOutput(player_);
  player_->setAudioOutput(output_);
  player_->setPlaybackRate(rate_);
  connect(player_, &QMediaPlayer::errorOccurred, this,
          [this](QMediaPlayer::Error, const QString& message) {
            fallBackToSilence(tr("The music cannot be played (%1): playing silently.").arg(message),
                              position());
          });
  player_->setSource(QUrl::fromLocalFile(audio_path));
}

void PlaybackClock::fallBackToSilence(const QString& reason, double now_s) {
  if (player_) player_->stop();
  silent_ = true;
  silent_reason_ = reason;
  anchor(now_s);
  emit silentChanged(true, reason);
}

void PlaybackClock::anchor(double audio_time_s) {
  anchor_s_ = audio_time_s;
  anchor_player_ms_ = player_ && !silent_ ? player_->position() : -1;
  since_anchor_.restart();
}

void PlaybackClock::play(double audio_time_s) {
  playing_ = true;
  if (!silent()) {
    player_->setPosition(qint64(std::max(0.0, audio_time_s) * 1000.0));
    player_->play();
  }
  anchor(audio_time_s);
  anchor_player_ms_ = qint64(std::max(0.0, audio_time_s) * 1000.0);
}

void PlaybackClock::pause() {
  if (!playing_) return;
  const double now = position();
  playing_ = false;
  if (!silent()) player_->pause();
  anchor(now);
}

void PlaybackClock::seek(double audio_time_s) {
  if (!silent()) player_->setPosition(qint64(std::max(0.0, audio_time_s) * 1000.0));
  anchor(audio_time_s);
  anchor_player_ms_ = qint64(std::max(0.0, audio_time_s) * 1000.0);
}

void PlaybackClock::setRate(double rate) {
  const double now = position();
  rate_ = rate;
  if (player_) player_->setPlaybackRate(rate);
  anchor(now);
}

double PlaybackClock::position() {
  if (!playing_) return anchor_s_;
  const double wall = since_anchor_.elapsed() / 1000.0 * rate_;
  if (silent()) return anchor_s_ + wall;
  // The device's position moves in steps; between two reports, extrapolate from the last one.
  const qint64 reported = player_->position();
  if (reported != anchor_player_ms_) {
    anchor_player_ms_ = reported;
    anchor_s_ = reported / 1000.0;
    since_anchor_.restart();
    return anchor_s_;
  }
  if (since_anchor_.elapsed() > kStallMs) {
    fallBackToSilence(tr("The sound device does not advance: playing silently."), anchor_s_ + wall);
    playing_ = true;
  }
  return anchor_s_ + wall;
}

}  // namespace kp::ui
