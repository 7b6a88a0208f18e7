// SPDX-License-Identifier: GPL-3.0-or-later
// The stiffness over the performance set: the worst of each index over the poses, each found by
// evaluating every pose on its own as `cablecell tensions` does, and where it is.
#include "cablecell/analysis/jobs.hpp"
#include "cablecell/analysis/pose_evaluation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <stop_token>

namespace cablecell::analysis {
namespace {

TEST(PerformanceStiffness, WorstOverThePosesAndWhere) {
  const model::Cell cell = testing::paper_cell();
  const Workcell workcell(cell);
  const compute::ParameterVector r = compute::ParameterVector::Constant(4, 3.0);
  compute::NullProgress progress;
  const PerformanceStiffness s = check_performance_stiffness(workcell, r, model::CableModel::Hefty, progress);
  const auto& poses = workcell.evaluator().cases().poses;
  ASSERT_EQ(s.pose_count, 144u);
  EXPECT_TRUE(s.complete);

  PoseOptions options;
  options.cable_model = model::CableModel::Hefty;
  std::size_t evaluated = 0;
  double smallest = 1e300, largest_displacement = 0, largest_rotation = 0;
  for (const auto& pose : poses) {
    const PoseEvaluation e = evaluate_pose(workcell, r, pose, options);
    if (!e.stiffness_indices) continue;
    ++evaluated;
    smallest = std::min(smallest, e.stiffness_indices->min_eigenvalue);
    largest_displacement = std::max(largest_displacement, e.stiffness_indices->displacement);
    largest_rotation = std::max(largest_rotation, e.stiffness_indices->rotation);
  }
  EXPECT_EQ(s.evaluated, evaluated);
  EXPECT_EQ(evaluated, 144u);  // r = 3 m holds every pose at rest
  EXPECT_EQ(s.unstable, 0u);
  EXPECT_EQ(s.min_eigenvalue, smallest);
  EXPECT_EQ(s.max_displacement, largest_displacement);
  EXPECT_EQ(s.max_rotation, largest_rotation);
  ASSERT_GE(s.min_eigenvalue_pose, 0);
  const PoseEvaluation worst =
      evaluate_pose(workcell, r, poses[static_cast<std::size_t>(s.min_eigenvalue_pose)], options);
  EXPECT_EQ(worst.stiffness_indices->min_eigenvalue, smallest);
  const PoseEvaluation loosest =
      evaluate_pose(workcell, r, poses[static_cast<std::size_t>(s.max_displacement_pose)], options);
  EXPECT_EQ(loosest.stiffness_indices->displacement, largest_displacement);
  EXPECT_EQ(s.characteristic_length, worst.characteristic_length);
  EXPECT_EQ(s.reference.force, 1000.0);
  // The spread is real: the softest pose is several times softer than the stiffest direction.
  EXPECT_GT(s.min_eigenvalue, 0.0);
  EXPECT_LT(s.min_eigenvalue, worst.stiffness_indices->max_eigenvalue / 5);
}

TEST(PerformanceStiffness, AStopEndsItIncomplete) {
  const model::Cell cell = testing::paper_cell();
  const Workcell workcell(cell);
  std::stop_source stop;
  stop.request_stop();
  compute::NullProgress progress;
  const PerformanceStiffness s =
      check_performance_stiffness(workcell, compute::ParameterVector::Constant(4, 3.0),
                                  model::CableModel::Hefty, progress, stop.get_token());
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.evaluated, 0u);
  EXPECT_EQ(s.min_eigenvalue_pose, -1);
}

}  // namespace
}  // namespace cablecell::analysis
