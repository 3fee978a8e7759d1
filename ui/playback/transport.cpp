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

void Transport::setClocks(const TimeMapping& clocks) {
  clocks_ = clocks;
  if (playing()) clock_->seek(clocks_.audio_time(cursor_->time()));
}

void Transport::play() {
  if (playing()) return;
  // At the end, play from the start again, as media players do.
  if (cursor_->duration() > 0 && cursor_->time() >= cursor_->duration() - 1e-3) cursor_->setTime(0);
  clock_->play(clocks_.audio_time(cursor_->time()));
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
  const double t = clocks_.motion_time(clock_->position());
  setting_cursor_ = true;
  cursor_->setTime(t);
  setting_cursor_ = false;
  if (cursor_->duration() > 0 && t >= cursor_->duration()) pause();
}

void Transport::cursorMoved(double motion_time_s) {
  // Someone else (a click, a key) moved the cursor while playing: the music jumps there too.
  if (!setting_cursor_ && playing()) clock_->seek(clocks_.audio_time(motion_time_s));
}

}  // namespace kp::ui
