// SPDX-License-Identifier: GPL-3.0-or-later
// The trajectory study of the paper cell as the designer plays it back (analyse_trajectory,
// frame_at), the strategies' one name table, and a workcell that cannot be built saying which
// field and value stop it.
#include "cablecell/analysis/trajectory_study.hpp"
#include "cablecell/analysis/jobs.hpp"
#include "cablecell/analysis/strategy.hpp"
#include "cablecell/analysis/trajectory_playback.hpp"
#include "cablecell/analysis/workcell.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace cablecell::analysis {
namespace {

const TrajectoryAnalysis& paper() {
  static const std::shared_ptr<const TrajectoryAnalysis> analysis = [] {
    compute::NullProgress progress;
    return analyse_trajectory(testing::paper_cell(), {}, {}, progress);
  }();
  return *analysis;
}

void expect_vector_near(const compute::ParameterVector& actual, const compute::ParameterVector& expected,
                        double tolerance, const char* what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (Eigen::Index k = 0; k < actual.size(); ++k)
    EXPECT_NEAR(actual[k], expected[k], tolerance) << what << " " << k;
}

TEST(TrajectoryStudy, PaperCellIsCompleteWithBoundarySums) {
  const TrajectoryAnalysis& a = paper();
  const TrajectoryStudy& s = a.study;
  ASSERT_TRUE(s.complete()) << s.message;
  EXPECT_EQ(s.trajectory_id, "paper-trajectory");
  EXPECT_EQ(a.sample_count(), 4181u);
  EXPECT_NEAR(a.sample_time(), 0.01, 1e-12);
  EXPECT_NEAR(a.duration(), s.trajectory.samples.back().time, 1e-12);
  ASSERT_EQ(a.tension_min.size(), 8u);
  EXPECT_DOUBLE_EQ(a.tension_min[0], 100.0);
  EXPECT_DOUBLE_EQ(a.tension_max[0], 31000.0);
  // The three strategies save energy in the paper's order (E_OffM > E_Offline > E_Online).
  EXPECT_TRUE(s.ordering_holds);
  EXPECT_NEAR(s.saving_offline, (s.at_r_min.total - s.at_r_opt.total) / s.at_r_min.total, 1e-15);
  // Cumulative energies end at each case's total (eq. 19).
  for (const Strategy strategy : kStrategies) {
    const double total = a.energy_of(strategy).total;
    EXPECT_NEAR(a.cumulative_energy[index_of(strategy)].back(), total, 1e-6 * total) << to_string(strategy);
  }
  const auto& poses = s.offline.poses;
  ASSERT_FALSE(poses.empty());
  ASSERT_EQ(a.boundary_sum_r_min.size(), poses.size());
  ASSERT_EQ(a.boundary_sum_r_opt.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_NEAR(a.boundary_sum_r_opt[k], s.offline.f_opt[k], 1e-6 * s.offline.f_opt[k]) << k;
    EXPECT_TRUE(std::isfinite(a.boundary_sum_r_min[k])) << k;
    EXPECT_GT(a.boundary_sum_r_min[k], 8 * 100.0) << k;
  }
  const double at_min = std::accumulate(a.boundary_sum_r_min.begin(), a.boundary_sum_r_min.end(), 0.0);
  const double at_opt = std::accumulate(a.boundary_sum_r_opt.begin(), a.boundary_sum_r_opt.end(), 0.0);
  EXPECT_LT(at_opt, at_min);
}

TEST(TrajectoryStudy, TheWorkcellAndTheCellGiveTheSameStudy) {
  const model::Cell cell = testing::paper_cell();
  const Workcell workcell(cell);
  compute::NullProgress progress;
  const TrajectoryStudy s = study_trajectory(workcell, "", workcell.options(), progress);
  ASSERT_TRUE(s.complete()) << s.message;
  EXPECT_EQ(s.at_r_min.total, paper().study.at_r_min.total);
  EXPECT_EQ(s.at_r_opt.total, paper().study.at_r_opt.total);
  EXPECT_EQ(s.online.energy.total, paper().study.online.energy.total);
  EXPECT_EQ(s.bounds.lower, paper().study.bounds.lower);
  // The bounds job on the same workcell finds the same box.
  const compute::BoundsResult b = find_bounds(workcell, workcell.options().bounds, progress);
  ASSERT_TRUE(b.certified());
  EXPECT_EQ(b.lower, s.bounds.lower);
  EXPECT_EQ(b.upper, s.bounds.upper);
  // r_min is feasible over the whole performance set, as the box promises.
  const compute::FeasibilityReport f =
      check_performance_set(workcell, b.lower, workcell.options().feasibility, progress);
  EXPECT_TRUE(f.feasible());
  EXPECT_GT(f.case_count, 1000u);
}

// A controller export plays r_min, r_opt or online: without the trajectory's own optimum the
// study's other numbers are the same and the search is not run.
TEST(TrajectoryStudy, WithoutTheTrajectoryOptimumTheRestIsUnchanged) {
  const Workcell workcell(testing::paper_cell());
  AnalysisOptions options = workcell.options();
  options.trajectory_optimum = false;
  compute::NullProgress progress;
  const TrajectoryStudy s = study_trajectory(workcell, "", options, progress);
  ASSERT_TRUE(s.complete()) << s.message;
  EXPECT_EQ(s.trajectory_optimum.evaluations, 0);
  EXPECT_FALSE(s.trajectory_optimum.ok);
  EXPECT_EQ(s.seconds.trajectory_optimum, 0.0);
  ASSERT_TRUE(paper().study.trajectory_optimum.ok);
  EXPECT_GT(paper().study.trajectory_optimum.evaluations, 100);
  EXPECT_EQ(s.at_r_min.total, paper().study.at_r_min.total);
  EXPECT_EQ(s.at_r_opt.total, paper().study.at_r_opt.total);
  EXPECT_EQ(s.online.energy.total, paper().study.online.energy.total);
}

TEST(TrajectoryStudy, AnUnknownTrajectoryIsBadInputThatNamesIt) {
  const model::Cell cell = testing::paper_cell();
  compute::NullProgress progress;
  const TrajectoryStudy s =
      study_trajectory(cell, {}, "no-such-trajectory", analysis_options(cell), progress);
  EXPECT_EQ(s.status, StudyStatus::BadInput);
  EXPECT_EQ(s.message, "no trajectory 'no-such-trajectory' in the cell (it has: paper-trajectory)");
  EXPECT_STREQ(to_string(s.status), "bad input");
}

TEST(Playback, FramesShowEachStrategysPoseRAndTensions) {
  const TrajectoryAnalysis& a = paper();
  const auto& samples = a.study.trajectory.samples;
  const std::size_t k = 1234;
  const PlaybackFrame f = frame_at(a, Strategy::Online, samples[k].time);
  EXPECT_EQ(f.sample, k);
  EXPECT_LT((f.pose.position - samples[k].pose.head<3>()).norm(), 1e-12);
  EXPECT_LT((f.pose.angles - samples[k].pose.tail<3>()).norm(), 1e-12);
  const auto& online = a.study.online.energy.samples[k];
  expect_vector_near(f.r, online.r, 1e-12, "online r");
  ASSERT_EQ(f.tension.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_NEAR(f.tension[i], online.tension[static_cast<Eigen::Index>(i)], 1e-9);
  EXPECT_NEAR(f.cumulative_energy, a.cumulative_energy[2][k], 1e-9);
  EXPECT_TRUE(f.feasible);
  // The margin is the nearest limit's distance.
  double margin = 1e300;
  for (std::size_t i = 0; i < 8; ++i)
    margin = std::min({margin, f.tension[i] - 100.0, 31000.0 - f.tension[i]});
  EXPECT_DOUBLE_EQ(tension_margin(a, f), margin);

  // Half way to the next sample: the pose and r in between, still sample k.
  const PlaybackFrame half = frame_at(a, Strategy::Online, 0.5 * (samples[k].time + samples[k + 1].time));
  EXPECT_EQ(half.sample, k);
  const compute::Vec6 middle = 0.5 * (samples[k].pose + samples[k + 1].pose);
  EXPECT_LT((half.pose.position - middle.head<3>()).norm(), 1e-9);
  expect_vector_near(half.r, 0.5 * (online.r + a.study.online.energy.samples[k + 1].r), 1e-9, "between");

  // The fixed strategies hold r at r_min and r_opt.
  const PlaybackFrame at_min = frame_at(a, Strategy::FixedAtRMin, samples[k].time);
  expect_vector_near(at_min.r, a.study.bounds.lower, 1e-12, "r_min");
  EXPECT_NEAR(at_min.tension[3], a.study.at_r_min.samples[k].tension[3], 1e-9);
  const PlaybackFrame at_opt = frame_at(a, Strategy::FixedAtROpt, samples[k].time);
  expect_vector_near(at_opt.r, a.study.offline.r_opt, 1e-12, "r_opt");
  EXPECT_NEAR(at_opt.tension[3], a.study.at_r_opt.samples[k].tension[3], 1e-9);

  // Before the start and after the end: clamped to the first and last samples.
  EXPECT_EQ(frame_at(a, Strategy::Online, -5.0).sample, 0u);
  EXPECT_EQ(frame_at(a, Strategy::Online, 1e6).sample, samples.size() - 1);
  EXPECT_DOUBLE_EQ(frame_at(a, Strategy::Online, 1e6).time, a.duration());
}

TEST(Strategy, OneNameTableBothWays) {
  EXPECT_EQ(name_of(Strategy::FixedAtRMin), "rmin");
  EXPECT_EQ(name_of(Strategy::FixedAtROpt), "offline");
  EXPECT_EQ(name_of(Strategy::Online), "online");
  for (const auto& entry : kStrategyNames) {
    EXPECT_EQ(strategy_from_name(entry.name), entry.strategy);
    EXPECT_EQ(kStrategies[index_of(entry.strategy)], entry.strategy);
  }
  EXPECT_EQ(strategy_from_name("r_opt"), std::nullopt);
  EXPECT_EQ(strategy_from_name(""), std::nullopt);
  EXPECT_STREQ(to_string(Strategy::FixedAtRMin), "rmin");
  // Each strategy plays its own case of a study.
  const TrajectoryStudy& s = paper().study;
  EXPECT_EQ(&energy_of(s, Strategy::FixedAtRMin), &s.at_r_min);
  EXPECT_EQ(&energy_of(s, Strategy::FixedAtROpt), &s.at_r_opt);
  EXPECT_EQ(&energy_of(s, Strategy::Online), &s.online.energy);
}

TEST(Workcell, OptionsComeFromTheCellsAnalysisSettings) {
  model::Cell cell = testing::paper_cell();
  cell.analysis.cable_model = model::CableModel::Catenary;
  cell.analysis.energy_mode = model::EnergyMode::Motoring;
  cell.analysis.bound_step = 0.2;
  cell.analysis.bound_tolerance = 0.002;
  cell.analysis.certification_samples = 17;
  cell.analysis.offline_max_evaluations = 321;
  cell.analysis.online_step = 0.004;
  cell.analysis.online_iterations = 5;
  const Workcell workcell(cell);
  const AnalysisOptions& o = workcell.options();
  EXPECT_EQ(o.cable_model, model::CableModel::Catenary);
  EXPECT_EQ(o.feasibility.cable_model, model::CableModel::Catenary);
  EXPECT_EQ(o.bounds.cable_model, model::CableModel::Catenary);
  EXPECT_EQ(o.offline.cable_model, model::CableModel::Catenary);
  EXPECT_EQ(o.mode, model::EnergyMode::Motoring);
  EXPECT_EQ(o.bounds.step, 0.2);
  EXPECT_EQ(o.bounds.tolerance, 0.002);
  EXPECT_EQ(o.bounds.certification_samples, 17);
  EXPECT_EQ(o.offline.max_evaluations, 321);
  const compute::OnlineOptions online =
      o.online(workcell.geometry().lower(), workcell.geometry().upper(), &workcell.interference());
  EXPECT_EQ(online.step, 0.004);
  EXPECT_EQ(online.iterations, 5);
  EXPECT_EQ(online.mode, model::EnergyMode::Motoring);
  EXPECT_EQ(online.interference, &workcell.interference());
  EXPECT_EQ(workcell.cell().id, "paper-2014");
  EXPECT_EQ(workcell.evaluator().cases().poses.size(), 3u * 3u * 2u * 1u * 2u * 4u);
}

TEST(Workcell, AMeshThatCannotBeReadNamesItsFieldAndValue) {
  model::Cell cell = testing::paper_cell();
  model::Obstacle obstacle;
  obstacle.id = "press";
  obstacle.shape = model::MeshShape{"no-such-press.stl", compute::Vec3::Zero(), compute::Vec3::Zero(), 1.0};
  cell.building.obstacles.push_back(obstacle);
  const auto index = std::to_string(cell.building.obstacles.size() - 1);
  try {
    const Workcell workcell(cell, "/nonexistent-folder");
    FAIL() << "built";
  } catch (const WorkcellError& e) {
    EXPECT_EQ(e.field(), "/building/obstacles/" + index + "/shape/path");
    EXPECT_EQ(e.value(), "no-such-press.stl");
    EXPECT_NE(std::string(e.what()).find("obstacle press: cannot use mesh 'no-such-press.stl'"),
              std::string::npos)
        << e.what();
  }
  // The study from the cell says so instead of throwing.
  compute::NullProgress progress;
  const TrajectoryStudy s =
      study_trajectory(cell, "/nonexistent-folder", "", analysis_options(cell), progress);
  EXPECT_EQ(s.status, StudyStatus::BadInput);
  EXPECT_NE(s.message.find("no-such-press.stl"), std::string::npos) << s.message;
}

TEST(Workcell, TooFewCablesNameTheCables) {
  model::Cell cell = testing::paper_cell();
  cell.cables.clear();
  try {
    const Workcell workcell(cell);
    FAIL() << "built";
  } catch (const WorkcellError& e) {
    EXPECT_EQ(e.field(), "/cables");
    EXPECT_EQ(e.value(), "0 cables");
    EXPECT_STREQ(e.what(), "cell geometry: the cell has 0 cables (1..16 supported)");
  }
}

}  // namespace
}  // namespace cablecell::analysis
