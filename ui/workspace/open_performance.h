#pragma once
// The performance being worked on: its files, the offset between the clocks, the method and the
// parameters (a kp::Session), the motion import choices, and the file it is saved in. It turns
// into the AnalysisJob for the runner; every change that needs a new analysis says so.
#include <QObject>
#include <QString>

#include "annotation/session_file.h"
#include "motion/motion_file.h"
#include "runner/analysis_job.h"

namespace kp::ui {

class OpenPerformance : public QObject {
  Q_OBJECT
public:
  explicit OpenPerformance(QObject* parent = nullptr);

  const Session& session() const { return session_; }
  QString sessionPath() const { return session_path_; }
  QString musicPath() const { return QString::fromStdString(session_.music_path); }
  QString motionPath() const { return QString::fromStdString(session_.motion_path); }
  double offset() const { return session_.offset_s; }
  const MotionLoadOptions& motionOptions() const { return motion_options_; }
  bool empty() const { return session_.music_path.empty() && session_.motion_path.empty(); }
  AnalysisJob job() const;

  // Throws FileError (from the session reader). The annotations are in the returned session.
  const Session& openSession(const QString& path);
  // A session read elsewhere (a recovery file) as if opened from `path` ("" = never saved).
  const Session& restoreSession(Session session, const QString& path);
  // Writes atomically; throws FileError. The annotations and view come from the caller.
  void save(const QString& path, const AnnotationDocument& annotations, const nlohmann::json& view);

public slots:
  void setMusic(const QString& path);
  void setMotion(const QString& path);
  void setOffset(double seconds);
  void setMotionOptions(const MotionLoadOptions& options);
  void setParameters(const Parameters& parameters);
  void setMethod(Method method);

signals:
  void analysisNeeded();
  void musicChanged(const QString& path);
  void offsetChanged(double seconds);

private:
  Session session_;
  QString session_path_;
  MotionLoadOptions motion_options_;
};

}  // namespace kp::ui
