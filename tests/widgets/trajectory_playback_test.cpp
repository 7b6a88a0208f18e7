// SPDX-License-Identifier: GPL-3.0-or-later
// Trajectory analysis in the designer (the analysis itself: tests/analysis/trajectory_study_test.cpp):
// playback at a given time in each mode, the view following playback without editing the cell,
// results going stale after an edit, and a cancelled job leaving the document as it was.
#include "qt_test_app.hpp"

#include "paper_analysis.hpp"
#include "paper_cell.hpp"
#include "widgets/analysis/playback.hpp"
#include "widgets/analysis/results_panel.hpp"
#include "widgets/analysis/timeline_panel.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"
#include "widgets/charts/tension_chart.hpp"
#include "widgets/document/cell_document.hpp"
#include "widgets/jobs/job_runner.hpp"
#include "widgets/main_window/main_window.hpp"
#include "widgets/view/cell_view.hpp"

#include <QBarSet>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QSlider>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

namespace cablecell::widgets {
namespace {

using testing::paper_analysis;

void expect_vector_near(const compute::ParameterVector& actual, const compute::ParameterVector& expected,
                        double tolerance, const char* what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (Eigen::Index k = 0; k < actual.size(); ++k)
    EXPECT_NEAR(actual[k], expected[k], tolerance) << what << " " << k;
}

TEST(Playback, ShowsThePoseRAndTensionsAtAGivenTime) {
  Playback playback;
  playback.setAnalysis(paper_analysis());
  const TrajectoryAnalysis& a = *paper_analysis();
  const auto& samples = a.study.trajectory.samples;
  const std::size_t k = 1234;
  playback.seek(samples[k].time);
  EXPECT_TRUE(playback.isEngaged());
  const PlaybackFrame& f = playback.frame();
  EXPECT_EQ(f.sample, k);
  EXPECT_LT((f.pose.position - samples[k].pose.head<3>()).norm(), 1e-12);
  EXPECT_LT((f.pose.angles - samples[k].pose.tail<3>()).norm(), 1e-12);
  ASSERT_EQ(playback.mode(), Strategy::Online);  // the default
  expect_vector_near(f.r, a.study.online.energy.samples[k].r, 1e-12, "online r");
  ASSERT_EQ(f.tension.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_NEAR(f.tension[i], a.study.online.energy.samples[k].tension[static_cast<Eigen::Index>(i)], 1e-9);
  EXPECT_NEAR(f.cumulative_energy, a.cumulative_energy[2][k], 1e-9);

  // Half way to the next sample: the pose and r in between, still sample k.
  playback.seek(0.5 * (samples[k].time + samples[k + 1].time));
  EXPECT_EQ(playback.frame().sample, k);
  const compute::Vec6 middle = 0.5 * (samples[k].pose + samples[k + 1].pose);
  EXPECT_LT((playback.frame().pose.position - middle.head<3>()).norm(), 1e-9);
  expect_vector_near(playback.frame().r,
                     0.5 * (a.study.online.energy.samples[k].r + a.study.online.energy.samples[k + 1].r),
                     1e-9, "online r between samples");

  // Switching mode keeps the instant and shows that mode's r and tensions.
  playback.seek(samples[k].time);
  playback.setMode(Strategy::FixedAtRMin);
  EXPECT_EQ(playback.frame().sample, k);
  expect_vector_near(playback.frame().r, a.study.bounds.lower, 1e-12, "r_min");
  EXPECT_NEAR(playback.frame().tension[3], a.study.at_r_min.samples[k].tension[3], 1e-9);
  playback.setMode(Strategy::FixedAtROpt);
  expect_vector_near(playback.frame().r, a.study.offline.r_opt, 1e-12, "r_opt");
  EXPECT_NEAR(playback.frame().tension[3], a.study.at_r_opt.samples[k].tension[3], 1e-9);
  EXPECT_NE(playback.frame().tension[3], a.study.at_r_min.samples[k].tension[3]);

  // Step moves by whole samples and pauses.
  playback.play();
  playback.step(1);
  EXPECT_FALSE(playback.isPlaying());
  EXPECT_EQ(playback.frame().sample, k + 1);
  playback.step(-3);
  EXPECT_EQ(playback.frame().sample, k - 2);
}

TEST(Playback, SpeedLoopAndEnd) {
  Playback playback;
  playback.setAnalysis(paper_analysis());
  const double end = playback.duration();
  playback.setSpeed(100.0);
  EXPECT_DOUBLE_EQ(playback.speed(), Playback::kMaxSpeed);
  playback.setSpeed(0.01);
  EXPECT_DOUBLE_EQ(playback.speed(), Playback::kMinSpeed);
  playback.setSpeed(2.0);
  playback.seek(10.0);
  playback.play();
  ASSERT_TRUE(playback.isPlaying());
  playback.advance(0.5);  // half a second of wall time at x2
  EXPECT_NEAR(playback.time(), 11.0, 1e-12);
  EXPECT_EQ(playback.frame().sample, 1100u);
  // Without loop, playback stops at the last sample.
  playback.seek(end - 0.1);
  playback.advance(1.0);
  EXPECT_DOUBLE_EQ(playback.time(), end);
  EXPECT_FALSE(playback.isPlaying());
  EXPECT_EQ(playback.frame().sample, playback.analysis()->sample_count() - 1);
  // Play at the end starts over; with loop it wraps around. (The wall clock is read from here,
  // where the playback's own clock starts.)
  QElapsedTimer wall;
  wall.start();
  playback.play();
  EXPECT_DOUBLE_EQ(playback.time(), 0.0);
  playback.setLoop(true);
  playback.seek(end - 0.1);
  playback.advance(0.15);  // 0.3 s of trajectory time
  EXPECT_TRUE(playback.isPlaying());
  EXPECT_NEAR(playback.time(), 0.2, 1e-9);
  // The real clock drives it too: a few frames later the time has moved on.
  playback.seek(5.0);
  QTest::qWait(120);
  // At x2 the trajectory moved on by at most twice the wall time since play(), however long
  // the wait took.
  const double waited = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
  EXPECT_GT(playback.time(), 5.0 + 0.05);
  EXPECT_LE(playback.time(), 5.0 + 2.0 * waited + 1e-9);
  playback.release();
  EXPECT_FALSE(playback.isPlaying());
  EXPECT_FALSE(playback.isEngaged());
}

class TrajectoryWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    window_->askSaveChanges = [] { return QMessageBox::Discard; };
    window_->document()->reset(testing::paper_cell(), {});
    window_->resize(1400, 900);
    window_->show();
  }
  void TearDown() override {
    window_->close();
    window_.reset();
  }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(TrajectoryWindow, JobFeedsResultsTimelineAndViewUntilAnEdit) {
  CellDocument* doc = window_->document();
  const compute::ParameterVector edited_r = doc->parameterValues();
  const int job = window_->runTrajectoryJob("paper-trajectory");
  ASSERT_TRUE(window_->jobRunner()->wait(job, 120000));
  ASSERT_EQ(window_->jobRunner()->info(job)->state, JobState::Finished)
      << window_->jobRunner()->info(job)->error.toStdString();
  const auto analysis = window_->trajectoryAnalysis();
  ASSERT_NE(analysis, nullptr);
  ASSERT_TRUE(analysis->study.complete()) << analysis->study.message;
  EXPECT_FALSE(doc->isStale(doc->results().trajectory));
  // The same numbers as the analysis run outside the window (the report is deterministic).
  EXPECT_NEAR(analysis->study.online.energy.total, paper_analysis()->study.online.energy.total,
              1e-9 * analysis->study.online.energy.total);
  // Its bounds are drawn like the bounds job's.
  EXPECT_TRUE(window_->view()->scene().hasBounds());

  ResultsPanel* results = window_->resultsPanel();
  EXPECT_EQ(results->value("E at r_min (kJ)"), QString::number(analysis->study.at_r_min.total / 1e3, 'f', 1));
  EXPECT_EQ(results->value("E at r_opt (kJ)"), QString::number(analysis->study.at_r_opt.total / 1e3, 'f', 1));
  EXPECT_EQ(results->value("E online (kJ)"),
            QString::number(analysis->study.online.energy.total / 1e3, 'f', 1));
  // The fourth number: the trajectory's own optimum in B_r, never above E at r_opt.
  ASSERT_TRUE(analysis->study.trajectory_optimum.ok) << analysis->study.trajectory_optimum.message;
  EXPECT_EQ(results->value("E at the trajectory optimum (kJ)"),
            QString::number(analysis->study.trajectory_optimum.energy.total / 1e3, 'f', 1));
  EXPECT_LE(results->value("E at the trajectory optimum (kJ)").toDouble(),
            results->value("E at r_opt (kJ)").toDouble());
  EXPECT_EQ(results->value("r2 trajectory opt (m)"),
            QString::number(analysis->study.trajectory_optimum.r[1], 'f', 3));
  EXPECT_EQ(results->value("Saving r_opt → trajectory optimum"),
            QString::number(analysis->study.saving_trajectory_optimum * 100, 'f', 2) + " %");
  EXPECT_FALSE(results->value("Time: trajectory optimum (s)").isEmpty());
  EXPECT_EQ(results->value("r1 min (m)"), QString::number(analysis->study.bounds.lower[0], 'f', 3));
  EXPECT_EQ(results->value("r1 max (m)"), QString::number(analysis->study.bounds.upper[0], 'f', 3));
  EXPECT_EQ(results->value("r1 opt (m)"), QString::number(analysis->study.offline.r_opt[0], 'f', 3));
  EXPECT_EQ(results->value("r_opt minimises"), "sum of tensions at the boundary poses");
  EXPECT_EQ(results->value("Saving r_min → r_opt"),
            QString::number(analysis->study.saving_offline * 100, 'f', 2) + " %");
  EXPECT_EQ(results->value("Samples"), "4181");
  EXPECT_FALSE(results->value("Time: total (s)").isEmpty());

  // The timeline drives the view; r(t) is view state, the cell is not edited.
  TimelinePanel* timeline = window_->timeline();
  ASSERT_TRUE(timeline->playButton()->isEnabled());
  EXPECT_EQ(timeline->slider()->maximum(), 4180);
  timeline->slider()->setValue(2000);
  const auto& online = analysis->study.online.energy.samples[2000];
  EXPECT_TRUE(window_->view()->hasDisplayOverride());
  expect_vector_near(window_->view()->shownParameters(), online.r, 1e-12, "view r");
  EXPECT_LT((window_->view()->shownPose().position - analysis->study.trajectory.samples[2000].pose.head<3>())
                .norm(),
            1e-12);
  EXPECT_TRUE(timeline->timeLabel()->text().startsWith("20.00 / "));
  EXPECT_TRUE(timeline->parametersLabel()->text().contains(QString::number(online.r[0], 'f', 4)));
  EXPECT_TRUE(timeline->tensionsLabel()->text().contains(QString::number(online.tension[0] / 1e3, 'f', 2)));
  // The tension bar chart follows playback.
  EXPECT_NEAR(window_->tensionChart()->bars()->at(5), online.tension[5], 1e-9);
  EXPECT_EQ(doc->undoStack()->count(), 0);
  expect_vector_near(doc->parameterValues(), edited_r, 0.0, "document r");

  // Switching mode during playback.
  timeline->playButton()->click();
  ASSERT_TRUE(window_->playback()->isPlaying());
  timeline->modeBox()->setCurrentIndex(static_cast<int>(Strategy::FixedAtRMin));
  EXPECT_TRUE(window_->playback()->isPlaying());
  EXPECT_EQ(window_->playback()->mode(), Strategy::FixedAtRMin);
  expect_vector_near(window_->view()->shownParameters(), analysis->study.bounds.lower, 1e-12, "view r_min");
  timeline->speedBox()->setCurrentIndex(6);
  EXPECT_DOUBLE_EQ(window_->playback()->speed(), 10.0);
  timeline->playButton()->click();
  EXPECT_FALSE(window_->playback()->isPlaying());

  // An edit hands the view back to the cell and marks the analysis stale.
  ASSERT_TRUE(doc->setProperty({ElementKind::Platform, {}}, "mass", 2100.0));
  EXPECT_FALSE(window_->view()->hasDisplayOverride());
  expect_vector_near(window_->view()->shownParameters(), edited_r, 0.0, "view back to the document's r");
  EXPECT_TRUE(doc->isStale(doc->results().trajectory));
  EXPECT_TRUE(timeline->statusLabel()->text().contains("stale"));
  EXPECT_TRUE(results->statusLabel()->text().contains("stale"));
  // A stale analysis can still be looked at.
  timeline->stepForwardButton()->click();
  EXPECT_TRUE(window_->view()->hasDisplayOverride());
}

TEST_F(TrajectoryWindow, CancelledJobLeavesTheDocumentAsItWas) {
  CellDocument* doc = window_->document();
  doc->setTrajectoryAnalysis(paper_analysis(), doc->revision());
  ASSERT_EQ(window_->trajectoryAnalysis(), paper_analysis());
  const quint64 revision = doc->revision();
  ASSERT_FALSE(doc->results().bounds);
  const int job = window_->runTrajectoryJob();
  window_->jobRunner()->cancel(job);
  ASSERT_TRUE(window_->jobRunner()->wait(job, 60000));
  EXPECT_EQ(window_->jobRunner()->info(job)->state, JobState::Cancelled);
  EXPECT_EQ(window_->trajectoryAnalysis(), paper_analysis());  // the very same result object
  EXPECT_FALSE(doc->results().bounds);                         // nothing from the cancelled job was kept
  ASSERT_TRUE(doc->results().trajectory);
  EXPECT_EQ(doc->results().trajectory->value, paper_analysis());
  EXPECT_EQ(doc->revision(), revision);
  EXPECT_FALSE(doc->isModified());
  EXPECT_EQ(doc->undoStack()->count(), 0);
  EXPECT_FALSE(doc->isStale(doc->results().trajectory));
  EXPECT_EQ(window_->playback()->analysis(), paper_analysis().get());
}

TEST_F(TrajectoryWindow, UnknownTrajectoryIsReportedNotCrashed) {
  const int job = window_->runTrajectoryJob("no-such-trajectory");
  ASSERT_TRUE(window_->jobRunner()->wait(job, 60000));
  ASSERT_EQ(window_->jobRunner()->info(job)->state, JobState::Finished);
  const auto analysis = window_->trajectoryAnalysis();
  ASSERT_NE(analysis, nullptr);
  EXPECT_EQ(analysis->study.status, analysis::StudyStatus::BadInput);
  EXPECT_FALSE(window_->timeline()->playButton()->isEnabled());  // nothing to play
  EXPECT_TRUE(window_->resultsPanel()->statusLabel()->text().contains("no-such-trajectory"));
}

}  // namespace
}  // namespace cablecell::widgets
