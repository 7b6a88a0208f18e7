// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/jobs/job_runner.hpp"

#include "widgets/document/cell_document.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QPromise>
#include <QThread>
#include <QTimer>
#include <QtConcurrent>

#include <atomic>
#include <mutex>

namespace cablecell::widgets {

namespace {

// Shared between the worker and the GUI thread. Progress is polled by a timer rather than
// sent as events, so a job that reports a million times cannot flood the event loop.
struct SharedState {
  std::atomic<double> fraction{0.0};
  std::mutex mutex;
  QString stage;
  QString error;
};

class SharedProgress final : public compute::ProgressSink {
 public:
  explicit SharedProgress(SharedState& state) : state_(state) {}
  void progress(double fraction) override { state_.fraction.store(fraction, std::memory_order_relaxed); }
  void stage(std::string_view name) override {
    std::lock_guard lock(state_.mutex);
    state_.stage = QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
    state_.fraction.store(0.0, std::memory_order_relaxed);
  }

 private:
  SharedState& state_;
};

}  // namespace

const char* to_string(JobState state) {
  switch (state) {
    case JobState::Running:
      return "running";
    case JobState::Finished:
      return "finished";
    case JobState::Cancelled:
      return "cancelled";
    case JobState::Failed:
      return "failed";
  }
  return "?";
}

struct JobRunner::Job {
  JobInfo info;
  std::stop_source stop;
  std::shared_ptr<SharedState> shared = std::make_shared<SharedState>();
  QFutureWatcher<std::any> watcher;
  QFuture<std::any> future;
  JobDone done;
  QElapsedTimer clock;
};

JobRunner::JobRunner(QObject* parent) : QObject(parent), poll_timer_(new QTimer(this)) {
  poll_timer_->setInterval(50);
  connect(poll_timer_, &QTimer::timeout, this, &JobRunner::poll);
}

JobRunner::~JobRunner() {
  for (auto& [id, job] : jobs_) {
    job->stop.request_stop();
    job->future.cancel();
  }
  for (auto& [id, job] : jobs_) {
    job->watcher.disconnect();
    job->future.waitForFinished();
  }
}

void JobRunner::setDocument(CellDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &CellDocument::cellChanged, this, &JobRunner::staleChanged);
}

int JobRunner::start(const QString& name, JobWork work, JobDone done) {
  const int id = next_id_++;
  auto job = std::make_unique<Job>();
  job->info.id = id;
  job->info.name = name;
  job->info.revision = document_ ? document_->revision() : 0;
  job->done = std::move(done);
  job->clock.start();
  std::shared_ptr<SharedState> shared = job->shared;
  std::stop_token token = job->stop.get_token();
  job->future = QtConcurrent::run([work = std::move(work), shared, token](QPromise<std::any>& promise) {
    SharedProgress sink(*shared);
    try {
      std::any result = work(sink, token);
      if (!token.stop_requested() && !promise.isCanceled()) promise.addResult(std::move(result));
    } catch (const std::exception& e) {
      std::lock_guard lock(shared->mutex);
      shared->error = QString::fromUtf8(e.what());
    } catch (...) {
      std::lock_guard lock(shared->mutex);
      shared->error = QStringLiteral("unknown exception");
    }
  });
  connect(&job->watcher, &QFutureWatcher<std::any>::finished, this, [this, id] { finish(id); });
  job->watcher.setFuture(job->future);
  jobs_[id] = std::move(job);
  if (!poll_timer_->isActive()) poll_timer_->start();
  emit jobStarted(id);
  return id;
}

void JobRunner::poll() {
  bool any_running = false;
  for (auto& [id, job] : jobs_) {
    if (job->info.state != JobState::Running) continue;
    any_running = true;
    const double fraction = job->shared->fraction.load(std::memory_order_relaxed);
    QString stage;
    {
      std::lock_guard lock(job->shared->mutex);
      stage = job->shared->stage;
    }
    if (fraction != job->info.progress || stage != job->info.stage) {
      job->info.progress = fraction;
      job->info.stage = stage;
      emit jobProgress(id, fraction, stage);
    }
  }
  if (!any_running) poll_timer_->stop();
}

void JobRunner::finish(int id) {
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return;
  Job& job = *it->second;
  job.info.seconds = static_cast<double>(job.clock.nsecsElapsed()) * 1e-9;
  {
    std::lock_guard lock(job.shared->mutex);
    job.info.error = job.shared->error;
    job.info.stage = job.shared->stage;
  }
  if (job.stop.stop_requested()) {
    job.info.state = JobState::Cancelled;
  } else if (!job.info.error.isEmpty()) {
    job.info.state = JobState::Failed;
  } else if (job.future.resultCount() > 0) {
    job.info.state = JobState::Finished;
    job.info.progress = 1.0;
    const std::any result = job.future.resultAt(0);
    if (job.done) job.done(result);
  } else {
    job.info.state = JobState::Failed;
    job.info.error = QStringLiteral("the job returned no result");
  }
  emit jobProgress(id, job.info.progress, job.info.stage);
  emit jobFinished(id);
}

void JobRunner::cancel(int id) {
  const auto it = jobs_.find(id);
  if (it == jobs_.end() || it->second->info.state != JobState::Running) return;
  it->second->stop.request_stop();
  it->second->future.cancel();
}

void JobRunner::cancelAll() {
  for (const auto& [id, job] : jobs_) cancel(id);
}

bool JobRunner::wait(int id, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (isRunning(id)) {
    if (clock.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(2);
  }
  return true;
}

const JobInfo* JobRunner::info(int id) const {
  const auto it = jobs_.find(id);
  return it == jobs_.end() ? nullptr : &it->second->info;
}

std::vector<int> JobRunner::jobIds() const {
  std::vector<int> ids;
  for (const auto& [id, job] : jobs_) ids.push_back(id);
  return ids;
}

bool JobRunner::isRunning(int id) const {
  const JobInfo* i = info(id);
  return i && i->state == JobState::Running;
}

bool JobRunner::isStale(int id) const {
  const JobInfo* i = info(id);
  return i && i->state == JobState::Finished && document_ && document_->revision() != i->revision;
}

int JobRunner::runningCount() const {
  int n = 0;
  for (const auto& [id, job] : jobs_) n += job->info.state == JobState::Running ? 1 : 0;
  return n;
}

}  // namespace cablecell::widgets
