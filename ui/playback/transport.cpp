#include "playback/transport.h"

#include "playback/playback_clock.h"
#include "time_cursor.h"

namespace kp::ui {

Transport::Transport(TimeCursor* cursor, QObject* parent)
    : QObject(parent), cursor_(cursor), clock_(new PlaybackClock(this)) {
  ticker_.setTimerType(Qt::PreciseTimer);
  ticker_.setInterval(15);  // ~60 Hz: the cursor is redrawn on its own layer, so this is cheap
  connect(&ticker_, &QTimer::timeout, this, &Transport::tick);
  connect(cursor_, &TimeCursor::timeChanged, this, &Transport::cursorMoved);
}

bool Transport::playing() const {
  return clock_->playing();
}
double Transport::rate() const {
  return clock_->rate();
}

void Transport::setMusic(const QString& audio_path) {
  pause();
  clock_->setSource(audio_path);
}

void Transport::setOffset(double offset_s) {
  offset_s_ = offset_s;
  if (playing()) clock_->seek(cursor_->time() + offset_s_);
}

void Transport::play() {
  if (playing()) return;
  // At the end, play from the start again, as media players do.
  if (cursor_->duration() > 0 && cursor_->time() >= cursor_->duration() - 1e-3) cursor_->setTime(0);
  clock_->play(cursor_->time() + offset_s_);
  ticker_.start();
  emit playingChanged(true);
}

void Transport::pause() {
  if (!playing()) return;
  ticker_.stop();
  clock_->pause();
  emit playingChanged(false);
}

void Transport::togglePlay() {
  playing() ? pause() : play();
}

void Transport::setRate(double rate) {
  if (rate == clock_->rate()) return;
  clock_->setRate(rate);
  emit rateChanged(rate);
}

void Transport::tick() {
  const double t = clock_->position() - offset_s_;
  setting_cursor_ = true;
  cursor_->setTime(t);
  setting_cursor_ = false;
  if (cursor_->duration() > 0 && t >= cursor_->duration()) pause();
}

void Transport::cursorMoved(double motion_time_s) {
  // Someone else (a click, a key) moved the cursor while playing: the music jumps there too.
  if (!setting_cursor_ && playing()) clock_->seek(motion_time_s + offset_s_);
}

}  // namespace kp::ui
