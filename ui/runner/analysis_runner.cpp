#include "runner/analysis_runner.h"

#include <QElapsedTimer>
#include <QMutexLocker>

#include <exception>

#include "common/file_error.h"
#include "common/path_json.h"
#include "runner/analysis_work_state.h"

namespace kp::ui {
namespace {

// The file a FileError names, as the job gave it (InputFiles reads QString paths as UTF-8).
QString file_of(const std::exception& e) {
  const auto* file_error = dynamic_cast<const FileError*>(&e);
  return file_error ? QString::fromStdString(file_error->file()) : QString();
}

}  // namespace

AnalysisRunner::AnalysisRunner(QObject* parent)
    : QThread(parent), state_(std::make_unique<AnalysisWorkState>()) {
  // The worker emits these from its own thread; they arrive here queued, on the UI thread, where
  // stale generations are dropped.
  connect(this, &AnalysisRunner::workerFinished, this, &AnalysisRunner::deliver,
          Qt::QueuedConnection);
  connect(
      this, &AnalysisRunner::workerFailed, this,
      [this](int generation, const QString& message, const QString& file) {
        if (generation == latest_generation_) emit failed(message, file);
      },
      Qt::QueuedConnection);
  connect(
      this, &AnalysisRunner::workerCancelled, this,
      [this](int generation) {
        if (generation == latest_generation_) emit cancelled();
      },
      Qt::QueuedConnection);
}

AnalysisRunner::~AnalysisRunner() {
  {
    QMutexLocker lock(&mutex_);
    quit_ = true;
    abandon_ = true;
    wake_.wakeOne();
  }
  wait();
}

int AnalysisRunner::request(const AnalysisJob& job) {
  {
    QMutexLocker lock(&mutex_);
    pending_ = job;
    pending_generation_ = ++latest_generation_;
    abandon_ = true;  // the running job, if any, is now stale
    if (!isRunning())
      start(QThread::LowPriority);
    else
      wake_.wakeOne();
  }
  emit started(latest_generation_);  // outside the lock: a slot may request again
  return latest_generation_;
}

void AnalysisRunner::cancel() {
  bool dropped_pending = false;
  {
    QMutexLocker lock(&mutex_);
    dropped_pending = pending_.has_value();
    pending_.reset();
    abandon_ = true;
  }
  // A job still waiting never reaches the worker, so nobody else would say it was cancelled.
  if (dropped_pending && !busy_) emit cancelled();
}

void AnalysisRunner::deliver(std::shared_ptr<const AnalysisSnapshot> snapshot) {
  if (!snapshot || snapshot->generation != latest_generation_) return;
  snapshot_ = snapshot;
  emit finished(snapshot);
}

void AnalysisRunner::run() {
  for (;;) {
    AnalysisJob job;
    int generation = 0;
    {
      QMutexLocker lock(&mutex_);
      while (!pending_ && !quit_) wake_.wait(&mutex_);
      if (quit_) return;
      job = std::move(*pending_);
      pending_.reset();
      generation = pending_generation_;
      abandon_ = false;
      busy_ = true;
    }
    // Progress at most every 40 ms: a flood of queued signals would itself stall the UI.
    QElapsedTimer since_report;
    since_report.start();
    auto progress = [&](double f) {
      if (f < 1.0 && since_report.elapsed() < 40) return;
      since_report.restart();
      emit progressChanged(f);
    };
    try {
      auto snapshot = state_->run(job, generation, progress, &abandon_);
      if (snapshot)
        emit workerFinished(std::move(snapshot));
      else
        emit workerCancelled(generation);
    } catch (const std::exception& e) {
      // A stage may give up by throwing once it sees the cancel flag: that is no failure.
      if (abandon_)
        emit workerCancelled(generation);
      else
        emit workerFailed(generation, QString::fromStdString(readable_text(e.what())), file_of(e));
    } catch (...) {
      // Nothing may leave QThread::run (it would end the program): the job failed, say so.
      emit workerFailed(generation, tr("unexpected error"), QString());
    }
    busy_ = false;
  }
}

}  // namespace kp::ui
