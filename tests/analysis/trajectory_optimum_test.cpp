// SPDX-License-Identifier: GPL-3.0-or-later
// The paper cell's trajectory optimum in B_r, as the offline command and the report compute it:
// at most the energy (or sum of tensions) at r_opt and r_min, every sample feasible, and bad
// trajectory ids and boxes named.
#include "cablecell/analysis/jobs.hpp"
#include "cablecell/analysis/trajectory_study.hpp"
#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/energy.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cablecell::analysis {
namespace {

using compute::TrajectoryCriterion;

const Workcell& paper_workcell() {
  static const Workcell workcell(testing::paper_cell());
  return workcell;
}

const TrajectoryOptimumStudy& paper_energy_optimum() {
  static const TrajectoryOptimumStudy study = [] {
    compute::NullProgress progress;
    return find_trajectory_optimum(paper_workcell(), "", paper_workcell().options(),
                                   TrajectoryCriterion::Energy, progress);
  }();
  return study;
}

// Every 20th sample of the paper trajectory: enough for the refusals, quick to evaluate.
compute::SampledTrajectory paper_samples() {
  const auto full = *compute::sample_trajectory(paper_workcell().cell().trajectories.front()).value;
  compute::SampledTrajectory t;
  for (std::size_t s = 0; s < full.samples.size(); s += 20) t.samples.push_back(full.samples[s]);
  return t;
}

bool inside(const compute::ParameterVector& r, const compute::ParameterVector& lower,
            const compute::ParameterVector& upper) {
  return ((r - lower).array() >= 0).all() && ((upper - r).array() >= 0).all();
}

TEST(TrajectoryOptimum, PaperEnergyIsAtMostAtROptAndRMin) {
  const TrajectoryOptimumStudy& s = paper_energy_optimum();
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.trajectory_id, "paper-trajectory");
  ASSERT_TRUE(s.bounds.certified());
  ASSERT_TRUE(s.offline.ok);
  const auto& o = s.optimum;
  EXPECT_TRUE(inside(o.r, s.bounds.lower, s.bounds.upper));
  EXPECT_EQ(o.energy.samples.size(), s.trajectory.samples.size());
  EXPECT_TRUE(o.energy.feasible) << o.energy.message;
  EXPECT_GE(o.tension_margin, 0);
  // r_opt and r_min are in B_r: the trajectory's optimum is at most their energies, which the
  // energy evaluator counts on its own.
  ASSERT_TRUE(inside(s.offline.r_opt, s.bounds.lower, s.bounds.upper));
  const auto& geometry = paper_workcell().geometry();
  const auto& options = paper_workcell().options();
  const double at_r_opt = compute::energy_at_fixed_configuration(geometry, s.trajectory, s.offline.r_opt,
                                                                 options.cable_model, options.mode)
                              .total;
  const double at_r_min = compute::energy_at_fixed_configuration(geometry, s.trajectory, s.bounds.lower,
                                                                 options.cable_model, options.mode)
                              .total;
  EXPECT_LE(o.value, at_r_opt);
  EXPECT_LE(o.value, at_r_min);
  EXPECT_EQ(s.at_r_opt.value, at_r_opt);
  EXPECT_EQ(s.at_r_min.value, at_r_min);
  EXPECT_EQ(o.value, o.energy.total);
  // The grid, the local solve and the cross-check agree on the paper trajectory to 0.1 %.
  EXPECT_NEAR(o.local_value, o.value, 1e-3 * o.value);
  EXPECT_NEAR(o.cross_check_value, o.value, 1e-3 * o.value);
  EXPECT_LE(o.value, o.grid_best_value);
}

TEST(TrajectoryOptimum, PaperSumOfTensionsIsAtMostAtROptAndRMin) {
  compute::NullProgress progress;
  const TrajectoryOptimumStudy s =
      find_trajectory_optimum(paper_workcell(), "paper-trajectory", paper_workcell().options(),
                              TrajectoryCriterion::SumOfTensions, progress);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.optimum.criterion, TrajectoryCriterion::SumOfTensions);
  EXPECT_EQ(s.optimum.value, s.optimum.sum_of_tensions);
  EXPECT_LE(s.optimum.value, s.at_r_opt.value);
  EXPECT_LE(s.optimum.value, s.at_r_min.value);
  // Σ_s Σ_i τ_i at r_opt, summed here from the energy evaluator's tensions.
  const auto e = compute::energy_at_fixed_configuration(
      paper_workcell().geometry(), s.trajectory, s.offline.r_opt, paper_workcell().options().cable_model,
      paper_workcell().options().mode);
  double sum = 0;
  for (const auto& sample : e.samples) sum += sample.tension.sum();
  EXPECT_NEAR(s.at_r_opt.value, sum, 1e-9 * sum);
  // Its energy is no lower than the energy criterion's optimum.
  EXPECT_GE(s.optimum.energy.total, paper_energy_optimum().optimum.value * (1 - 1e-9));
}

TEST(TrajectoryOptimum, TheReportShowsItBesideTheOtherThree) {
  compute::NullProgress progress;
  const TrajectoryStudy s = study_trajectory(paper_workcell(), "", paper_workcell().options(), progress);
  ASSERT_TRUE(s.complete()) << s.message;
  ASSERT_TRUE(s.trajectory_optimum.ok) << s.trajectory_optimum.message;
  // The same search as the offline command's, from the same box and seed.
  EXPECT_EQ(s.trajectory_optimum.r, paper_energy_optimum().optimum.r);
  EXPECT_EQ(s.trajectory_optimum.energy.total, paper_energy_optimum().optimum.value);
  EXPECT_LE(s.trajectory_optimum.energy.total, s.at_r_opt.total);
  EXPECT_LE(s.trajectory_optimum.energy.total, s.at_r_min.total);
  EXPECT_NEAR(s.saving_trajectory_optimum,
              (s.at_r_opt.total - s.trajectory_optimum.energy.total) / s.at_r_opt.total, 1e-15);
  EXPECT_GT(s.seconds.trajectory_optimum, 0);
}

TEST(TrajectoryOptimum, AnUnknownTrajectoryIsNamed) {
  compute::NullProgress progress;
  const TrajectoryOptimumStudy s = find_trajectory_optimum(
      paper_workcell(), "nowhere", paper_workcell().options(), TrajectoryCriterion::Energy, progress);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("no trajectory 'nowhere'"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("paper-trajectory"), std::string::npos) << s.message;
  EXPECT_TRUE(s.bounds.lower.size() == 0);  // refused before the bound search
}

TEST(TrajectoryOptimum, AnEmptyBoxIsNamed) {
  const compute::ParameterVector lower = compute::ParameterVector::Constant(4, 3.0);
  compute::ParameterVector upper = compute::ParameterVector::Constant(4, 3.5);
  upper[1] = 2.5;
  compute::NullProgress progress;
  const compute::TrajectoryOptimum o =
      trajectory_optimum_in_box(paper_workcell(), paper_samples(), lower, upper, paper_workcell().options(),
                                TrajectoryCriterion::Energy, {}, progress);
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.message.find("the box is empty: parameter r2 has r_min = 3.0"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("r_max = 2.5"), std::string::npos) << o.message;
}

TEST(TrajectoryOptimum, NoFeasibleConfigurationIsNamed) {
  // Every base 7.5-8 m inwards: the paper trajectory's first pose cannot be balanced.
  compute::NullProgress progress;
  const compute::TrajectoryOptimum o =
      trajectory_optimum_in_box(paper_workcell(), paper_samples(), compute::ParameterVector::Constant(4, 7.5),
                                compute::ParameterVector::Constant(4, 8.0), paper_workcell().options(),
                                TrajectoryCriterion::Energy, {}, progress);
  EXPECT_FALSE(o.ok);
  EXPECT_FALSE(o.cancelled);
  EXPECT_NE(o.message.find("no configuration in the box"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("is infeasible"), std::string::npos) << o.message;
}

}  // namespace
}  // namespace cablecell::analysis
