#include "workspace/open_performance.h"

#include <QFileInfo>

namespace kp::ui {

OpenPerformance::OpenPerformance(QObject* parent) : QObject(parent) {}

AnalysisJob OpenPerformance::job() const {
  AnalysisJob job;
  job.audio_path = musicPath();
  job.motion_path = motionPath();
  job.motion_options = motion_options_;
  job.offset_s = session_.offset_s;
  job.method = session_.method == "motion" ? Method::Motion : Method::Music;
  job.tempo_bpm = session_.tempo_bpm;
  job.first_beat_s = session_.first_beat_s;
  job.parameters = session_.parameters;
  return job;
}

const Session& OpenPerformance::openSession(const QString& path) {
  return restoreSession(read_session(path.toStdString()), path);
}

const Session& OpenPerformance::restoreSession(Session session, const QString& path) {
  session_ = std::move(session);
  session_.recovery_of.reset();
  session_path_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  motion_options_ = {};
  emit musicChanged(musicPath());
  emit offsetChanged(session_.offset_s);
  emit analysisNeeded();
  return session_;
}

void OpenPerformance::save(const QString& path, const AnnotationDocument& annotations,
                           const nlohmann::json& view) {
  Session s = session_;
  s.annotations = annotations;
  s.view = view;
  write_session(path.toStdString(), s);
  session_path_ = QFileInfo(path).absoluteFilePath();
}

void OpenPerformance::setMusic(const QString& path) {
  session_.music_path =
      path.isEmpty() ? std::string() : QFileInfo(path).absoluteFilePath().toStdString();
  emit musicChanged(musicPath());
  emit analysisNeeded();
}

void OpenPerformance::setMotion(const QString& path) {
  session_.motion_path =
      path.isEmpty() ? std::string() : QFileInfo(path).absoluteFilePath().toStdString();
  motion_options_ = {};
  emit analysisNeeded();
}

void OpenPerformance::setOffset(double seconds) {
  if (seconds == session_.offset_s) return;
  session_.offset_s = seconds;
  emit offsetChanged(seconds);
  emit analysisNeeded();
}

void OpenPerformance::setMotionOptions(const MotionLoadOptions& options) {
  motion_options_ = options;
  emit analysisNeeded();
}

void OpenPerformance::setParameters(const Parameters& parameters) {
  session_.parameters = parameters;
  emit analysisNeeded();
}

void OpenPerformance::setMethod(Method method) {
  session_.method = method == Method::Motion ? "motion" : "music";
  emit analysisNeeded();
}

}  // namespace kp::ui
