#pragma once
// The clock of playback, on the AUDIO time line. With a sound device the music plays through
// QMediaPlayer + QAudioOutput and the device's position is the clock (docs/architecture.md: the
// audio device is the master clock). Without one (a server, Xvfb), or when the player fails or
// stalls, the same interface runs silently on a QElapsedTimer, so playback never just fails.
#include <QElapsedTimer>
#include <QObject>
#include <QString>

class QAudioOutput;
class QMediaPlayer;

namespace kp::ui {

class PlaybackClock : public QObject {
  Q_OBJECT
public:
  explicit PlaybackClock(QObject* parent = nullptr);
  ~PlaybackClock() override;

  // The music to play; empty = none (silent clock).
  void setSource(const QString& audio_path);
  // Starts at `audio_time_s` seconds of the music.
  void play(double audio_time_s);
  void pause();
  void seek(double audio_time_s);
  bool playing() const { return playing_; }
  void setRate(double rate);  // 1, 0.5, 0.25
  double rate() const { return rate_; }
  // The current time on the audio clock, smooth between the device's coarse position reports.
  // Not const: reading it is also how a stalled device is noticed.
  double position();
  // True when no music is heard (no device, no music, or the player failed).
  bool silent() const { return player_ == nullptr || silent_; }
  QString silentReason() const { return silent_reason_; }

signals:
  void silentChanged(bool silent, const QString& reason);

private:
  void fallBackToSilence(const QString& reason, double now_s);
  void anchor(double audio_time_s);

  QMediaPlayer* player_ = nullptr;
  QAudioOutput* output_ = nullptr;
  bool silent_ = false;
  QString silent_reason_;
  bool playing_ = false;
  double rate_ = 1.0;
  // Silent clock, and the interpolation between the player's reports: the time at the anchor,
  // and the wall clock since then.
  double anchor_s_ = 0.0;
  qint64 anchor_player_ms_ = -1;
  QElapsedTimer since_anchor_;
};

}  // namespace kp::ui
