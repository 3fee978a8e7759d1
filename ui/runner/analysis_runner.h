#pragma once
// Runs the staged AnalysisPipeline in a worker thread (Qt's Mandelbrot example: one thread that
// sleeps until asked, and abandons its current work as soon as a newer request arrives). The UI
// thread only posts jobs and receives finished AnalysisSnapshot objects; files are read and the
// spectrogram's display pyramid is built in the worker, so the window never waits.
// A job whose files and audio/motion parameters are unchanged re-runs only the rules stage.
#include <atomic>
#include <memory>
#include <optional>

#include <QMutex>
#include <QThread>
#include <QWaitCondition>

#include "analysis_snapshot.h"
#include "runner/analysis_job.h"

namespace kp::ui {

class AnalysisWorkState;

class AnalysisRunner : public QThread {
  Q_OBJECT
public:
  explicit AnalysisRunner(QObject* parent = nullptr);
  ~AnalysisRunner() override;

  // Supersedes any job not yet finished. Returns the job's generation number.
  int request(const AnalysisJob& job);
  // Abandons the running job (if any); emits cancelled() once the worker has stopped it.
  void cancel();
  bool busy() const { return busy_.load(); }
  int latestGeneration() const { return latest_generation_; }
  // The newest snapshot delivered so far (null before the first).
  std::shared_ptr<const AnalysisSnapshot> snapshot() const { return snapshot_; }

signals:
  void started(int generation);
  void progressChanged(double fraction);  // [0, 1]
  void finished(std::shared_ptr<const kp::ui::AnalysisSnapshot> snapshot);
  // file: the input file that could not be read, as the job named it ("" when the failure was
  // not a file's).
  void failed(const QString& message, const QString& file);
  void cancelled();

  // Worker -> UI thread hand-over; connected internally.
  void workerFinished(std::shared_ptr<const kp::ui::AnalysisSnapshot> snapshot);
  void workerFailed(int generation, const QString& message, const QString& file);
  void workerCancelled(int generation);

protected:
  void run() override;

private:
  void deliver(std::shared_ptr<const AnalysisSnapshot> snapshot);

  QMutex mutex_;
  QWaitCondition wake_;
  std::optional<AnalysisJob> pending_;  // guarded by mutex_
  int pending_generation_ = 0;          // guarded by mutex_
  bool quit_ = false;                   // guarded by mutex_
  std::atomic<bool> abandon_{false};    // set to stop the running job early
  std::atomic<bool> busy_{false};
  int latest_generation_ = 0;                         // UI thread
  std::shared_ptr<const AnalysisSnapshot> snapshot_;  // UI thread
  std::unique_ptr<AnalysisWorkState> state_;          // worker thread only
};

}  // namespace kp::ui
