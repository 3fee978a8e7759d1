#pragma once
// Play, pause and slow playback over the shared cursor. While playing, a display-rate timer
// samples the PlaybackClock (the audio device) and puts the cursor at motion time = audio time -
// offset; the skeleton and every lane follow the cursor. Never a UI frame counter.
#include <QObject>
#include <QTimer>

#include "analysis/time_mapping.h"

namespace kp::ui {

class PlaybackClock;
class TimeCursor;

class Transport : public QObject {
  Q_OBJECT
public:
  Transport(TimeCursor* cursor, QObject* parent = nullptr);

  PlaybackClock* clock() const { return clock_; }
  bool playing() const;
  double rate() const;
  const TimeMapping& clocks() const { return clocks_; }

public slots:
  void setMusic(const QString& audio_path);
  void setClocks(const kp::TimeMapping& clocks);  // motion clock -> the music's clock
  void play();
  void pause();
  void togglePlay();
  void setRate(double rate);

signals:
  void playingChanged(bool playing);
  void rateChanged(double rate);

private:
  void tick();
  void cursorMoved(double motion_time_s);

  TimeCursor* cursor_;
  PlaybackClock* clock_;
  QTimer ticker_;
  TimeMapping clocks_;
  bool setting_cursor_ = false;  // true while the tick itself moves the cursor
};

}  // namespace kp::ui
