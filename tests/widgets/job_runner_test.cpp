// SPDX-License-Identifier: GPL-3.0-or-later
// The job runner: progress arrives on the GUI thread, cancel stops the job through its stop
// token, a finished job goes stale after an edit, exceptions become errors.
#include "qt_test_app.hpp"

#include "paper_cell.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/jobs/job_runner.hpp"
#include "widgets/jobs/jobs_panel.hpp"

#include <QElapsedTimer>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QThread>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace cablecell::widgets {
namespace {

// Counts to `steps`, reporting progress; stops early when asked. With a `gate`, waits half way
// until the gate opens, so that a test sees the job in the middle whatever the machine's load.
int count_job(compute::ProgressSink& sink, std::stop_token stop, int steps, std::chrono::milliseconds pause,
              std::atomic<int>* reached = nullptr, const std::atomic<bool>* gate = nullptr) {
  sink.stage("counting");
  int i = 0;
  for (; i < steps && !stop.stop_requested(); ++i) {
    std::this_thread::sleep_for(pause);
    while (gate && i == steps / 2 && !gate->load() && !stop.stop_requested())
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    sink.progress(static_cast<double>(i + 1) / steps);
    if (reached) reached->store(i + 1);
  }
  return i;
}

TEST(JobRunner, ReportsProgressAndResult) {
  CellDocument doc;
  doc.reset(testing::paper_cell(), {});
  JobRunner runner;
  runner.setDocument(&doc);
  QSignalSpy progress(&runner, &JobRunner::jobProgress);
  // The job waits half way until the runner has reported a fraction strictly between 0 and 1.
  std::atomic<bool> seen_partial{false};
  QObject::connect(&runner, &JobRunner::jobProgress, [&seen_partial](int, double fraction) {
    if (fraction > 0.0 && fraction < 1.0) seen_partial = true;
  });
  int result = -1;
  const int id = runner.startTyped<int>(
      "count",
      [&seen_partial](compute::ProgressSink& s, std::stop_token t) {
        return count_job(s, t, 40, std::chrono::milliseconds(5), nullptr, &seen_partial);
      },
      [&result](const int& r) { result = r; });
  EXPECT_TRUE(runner.isRunning(id));
  ASSERT_TRUE(runner.wait(id, 60000));
  EXPECT_EQ(runner.info(id)->state, JobState::Finished);
  EXPECT_EQ(result, 40);
  EXPECT_DOUBLE_EQ(runner.info(id)->progress, 1.0);
  EXPECT_EQ(runner.info(id)->stage, "counting");
  // Progress came in several steps during the run (polled, not one per report).
  EXPECT_GE(progress.count(), 2);
  EXPECT_LE(progress.count(), 41);
  bool saw_partial = false;
  for (const auto& args : progress) {
    const double f = args.at(1).toDouble();
    if (f > 0.0 && f < 1.0) saw_partial = true;
  }
  EXPECT_TRUE(saw_partial);

  // The job remembers the revision it started from and goes stale when the cell changes.
  EXPECT_EQ(runner.info(id)->revision, doc.revision());
  EXPECT_FALSE(runner.isStale(id));
  QSignalSpy stale(&runner, &JobRunner::staleChanged);
  ASSERT_TRUE(doc.setProperty({ElementKind::Platform, {}}, "mass", 2100.0));
  EXPECT_TRUE(runner.isStale(id));
  EXPECT_GE(stale.count(), 1);
}

TEST(JobRunner, CancelStopsTheJob) {
  JobRunner runner;
  std::atomic<int> reached{0};
  bool done_called = false;
  const int id = runner.startTyped<int>(
      "long",
      [&reached](compute::ProgressSink& s, std::stop_token t) {
        return count_job(s, t, 100000, std::chrono::milliseconds(1), &reached);
      },
      [&done_called](const int&) { done_called = true; });
  QElapsedTimer clock;
  clock.start();
  while (reached.load() < 5 && clock.elapsed() < 60000) QThread::msleep(1);
  ASSERT_GE(reached.load(), 5);
  runner.cancel(id);
  ASSERT_TRUE(runner.wait(id, 60000));
  EXPECT_EQ(runner.info(id)->state, JobState::Cancelled);
  EXPECT_FALSE(done_called);
  EXPECT_LT(reached.load(), 100000);
}

TEST(JobRunner, ExceptionBecomesAnError) {
  JobRunner runner;
  const int id = runner.start("throws", [](compute::ProgressSink&, std::stop_token) -> std::any {
    throw std::invalid_argument("/platform/mass: -1 — must be > 0");
  });
  ASSERT_TRUE(runner.wait(id, 60000));
  EXPECT_EQ(runner.info(id)->state, JobState::Failed);
  EXPECT_TRUE(runner.info(id)->error.contains("/platform/mass"));
}

TEST(JobsPanel, ShowsProgressAndCancels) {
  JobRunner runner;
  JobsPanel panel;
  panel.setRunner(&runner);
  std::atomic<int> reached{0};
  const int id = runner.startTyped<int>("panel", [&reached](compute::ProgressSink& s, std::stop_token t) {
    return count_job(s, t, 100000, std::chrono::milliseconds(1), &reached);
  });
  QPushButton* cancel = panel.cancelButton(id);
  ASSERT_NE(cancel, nullptr);
  EXPECT_TRUE(cancel->isEnabled());
  QElapsedTimer clock;
  clock.start();
  while (panel.progressBar(id)->value() == 0 && clock.elapsed() < 60000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(5);
  }
  EXPECT_GT(panel.progressBar(id)->value(), 0);
  cancel->click();
  ASSERT_TRUE(runner.wait(id, 60000));
  EXPECT_FALSE(cancel->isEnabled());
  EXPECT_TRUE(panel.stateText(id).startsWith("cancelled")) << panel.stateText(id).toStdString();
}

}  // namespace
}  // namespace cablecell::widgets
