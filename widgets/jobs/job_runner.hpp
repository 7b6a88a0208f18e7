// SPDX-License-Identifier: GPL-3.0-or-later
// Runs long computations off the GUI thread (QtConcurrent::run with a QPromise) and reports
// their progress, stage, result or error back on the GUI thread. A job is any function
// (ProgressSink&, std::stop_token) -> result, the shape of every long compute call; cancel
// requests the stop token. The runner remembers the document revision each job started from, so
// an edit after it marks the job stale; `done` keeps the result where it belongs.
#pragma once

#include "cablecell/compute/progress.hpp"

#include <QObject>
#include <QPointer>
#include <QString>

#include <any>
#include <functional>
#include <map>
#include <memory>
#include <stop_token>
#include <vector>

class QTimer;

namespace cablecell::widgets {

class CellDocument;

enum class JobState { Running, Finished, Cancelled, Failed };
const char* to_string(JobState state);

struct JobInfo {
  int id = 0;
  QString name;
  JobState state = JobState::Running;
  double progress = 0;  // 0..1 of the current stage
  QString stage;
  QString error;
  quint64 revision = 0;  // document revision when the job started
  double seconds = 0;    // wall time once done
};

using JobWork = std::function<std::any(compute::ProgressSink&, std::stop_token)>;
using JobDone = std::function<void(const std::any&)>;

class JobRunner : public QObject {
  Q_OBJECT

 public:
  explicit JobRunner(QObject* parent = nullptr);
  // Asks every running job to stop and waits for them (jobs honour their stop token).
  ~JobRunner() override;

  void setDocument(CellDocument* document);

  // `done` runs on the GUI thread with the result when the job finished without cancel or error.
  int start(const QString& name, JobWork work, JobDone done = {});
  template <class Result>
  int startTyped(const QString& name, std::function<Result(compute::ProgressSink&, std::stop_token)> work,
                 std::function<void(const Result&)> done = {}) {
    return start(
        name,
        [work = std::move(work)](compute::ProgressSink& sink, std::stop_token stop) -> std::any {
          return std::any(work(sink, stop));
        },
        [done = std::move(done)](const std::any& value) {
          if (done) done(std::any_cast<const Result&>(value));
        });
  }

  void cancel(int id);
  void cancelAll();
  // Waits (processing events) until the job has ended and its end was reported; false on timeout.
  bool wait(int id, int timeout_ms);

  [[nodiscard]] const JobInfo* info(int id) const;
  [[nodiscard]] std::vector<int> jobIds() const;
  [[nodiscard]] bool isRunning(int id) const;
  // Finished, and the cell changed after the job started.
  [[nodiscard]] bool isStale(int id) const;
  [[nodiscard]] int runningCount() const;

 signals:
  void jobStarted(int id);
  void jobProgress(int id, double fraction, const QString& stage);
  void jobFinished(int id);
  void staleChanged();

 private:
  struct Job;
  void poll();
  void finish(int id);

  CellDocument* document_ = nullptr;  // outlives the runner (the window owns both)
  std::map<int, std::unique_ptr<Job>> jobs_;
  int next_id_ = 1;
  QTimer* poll_timer_ = nullptr;
};

}  // namespace cablecell::widgets
