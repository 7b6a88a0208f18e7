// SPDX-License-Identifier: GPL-3.0-or-later
// The tensions at one pose that `cablecell tensions` and the designer's view both show: the
// defaults are the cell's (cable model, the performance set's angular velocity and external
// wrench, no acceleration), each option replaces one of them, and the tensions hold the platform
// in equilibrium (W τ = f with massless straight cables).
#include "cablecell/analysis/pose_evaluation.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/stiffness.hpp"
#include "cell_analysis.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace cablecell::analysis {
namespace {

using testing::initial_r;

const compute::Pose kPose{compute::Vec3(0, -1, 1), compute::Vec3::Zero()};

void expect_same_tensions(const PoseEvaluation& e, const compute::PoseTensions& expected) {
  ASSERT_EQ(e.distribution.status, expected.distribution.status);
  ASSERT_EQ(e.distribution.tension.size(), expected.distribution.tension.size());
  for (Eigen::Index i = 0; i < e.distribution.tension.size(); ++i)
    EXPECT_EQ(e.distribution.tension[i], expected.distribution.tension[i]) << i;
  EXPECT_EQ(e.distribution.margin, expected.distribution.margin);
}

TEST(PoseEvaluation, DefaultsAreTheCellsAngularVelocityAndExternalWrench) {
  model::Cell cell = testing::paper_cell();
  cell.performance.angular_velocity = compute::Vec3(0, 0, 0.2);
  cell.performance.external_wrench << 300, -200, -1500, 50, 0, 120;
  const auto r = initial_r(cell);
  const PoseEvaluation e = evaluate_pose(cell, r, kPose);
  EXPECT_EQ(e.cable_model, model::CableModel::Hefty);
  EXPECT_EQ(e.motion.angular_velocity, cell.performance.angular_velocity);
  EXPECT_EQ(e.motion.external_wrench, cell.performance.external_wrench);
  EXPECT_EQ(e.motion.acceleration, compute::Vec3::Zero());
  EXPECT_EQ(e.motion.angular_acceleration, compute::Vec3::Zero());
  ASSERT_TRUE(e.feasible());

  const compute::CellGeometry geometry(cell);
  compute::Motion motion;
  motion.angular_velocity = cell.performance.angular_velocity;
  motion.external_wrench = cell.performance.external_wrench;
  expect_same_tensions(e, compute::solve_pose(geometry, r, kPose, motion, model::CableModel::Hefty));

  // The same pose without them is another distribution: the defaults matter.
  PoseOptions none;
  none.angular_velocity = compute::Vec3::Zero();
  none.external_wrench = compute::Vec6::Zero();
  const PoseEvaluation still = evaluate_pose(cell, r, kPose, none);
  expect_same_tensions(still,
                       compute::solve_pose(geometry, r, kPose, compute::Motion{}, model::CableModel::Hefty));
  EXPECT_GT(std::abs(still.distribution.tension.sum() - e.distribution.tension.sum()), 100.0);
}

TEST(PoseEvaluation, OptionsReplaceTheDefaults) {
  const model::Cell cell = testing::paper_cell();
  const auto r = initial_r(cell);
  PoseOptions options;
  options.cable_model = model::CableModel::Catenary;
  options.acceleration = compute::Vec3(0, 0, 0.5);
  options.angular_acceleration = compute::Vec3(0.1, 0, 0);
  options.angular_velocity = compute::Vec3(0, 0.1, 0);
  options.external_wrench = compute::Vec6::Zero();
  (*options.external_wrench)[2] = -400;
  const PoseEvaluation e = evaluate_pose(cell, r, kPose, options);
  EXPECT_EQ(e.cable_model, model::CableModel::Catenary);
  EXPECT_EQ(e.motion.acceleration, *options.acceleration);
  EXPECT_EQ(e.motion.angular_acceleration, *options.angular_acceleration);
  EXPECT_EQ(e.motion.angular_velocity, *options.angular_velocity);
  EXPECT_EQ(e.motion.external_wrench, *options.external_wrench);
  ASSERT_TRUE(e.feasible());
  const compute::CellGeometry geometry(cell);
  expect_same_tensions(e, compute::solve_pose(geometry, r, kPose, e.motion, model::CableModel::Catenary));
  // Tensions at both ends come with a feasible distribution.
  ASSERT_EQ(e.state.tension_exit.size(), e.distribution.tension.size());
  for (Eigen::Index i = 0; i < e.state.tension_exit.size(); ++i) {
    EXPECT_GT(e.state.tension_exit[i], e.state.tension_platform[i]) << i;  // the exit end holds the sag
    EXPECT_GT(e.state.unstrained_length[i], 0.9 * e.chords.lengths[i]) << i;
  }
}

TEST(PoseEvaluation, StraightCablesHoldThePlatformInEquilibrium) {
  const model::Cell cell = testing::paper_cell();
  PoseOptions options;
  options.cable_model = model::CableModel::Straight;
  const compute::Pose pose{compute::Vec3(1, -2, 1.5), compute::Vec3(0, testing::deg(-3), testing::deg(40))};
  const PoseEvaluation e = evaluate_pose(cell, initial_r(cell), pose, options);
  ASSERT_TRUE(e.feasible());
  EXPECT_EQ(e.loading.weight_wrench, compute::Vec6::Zero());
  const compute::Vec6 residual = e.wrench_matrix * e.distribution.tension.matrix() - e.required_wrench;
  // The weight of 2 t is about 19.6 kN: equilibrium to a millinewton.
  EXPECT_NEAR(e.required_wrench[2], 2000 * model::kGravity, 1.0);
  EXPECT_LT(residual.norm(), 1e-3) << residual.transpose();
  for (std::size_t i = 0; i < cell.cables.size(); ++i) {
    EXPECT_DOUBLE_EQ(e.limits.min[i], 100.0);
    EXPECT_DOUBLE_EQ(e.limits.max[i], 31000.0);
    const double tau = e.distribution.tension[static_cast<Eigen::Index>(i)];
    EXPECT_GE(tau, e.limits.min[i] - 1e-9);
    EXPECT_LE(tau, e.limits.max[i] + 1e-9);
  }
}

TEST(PoseEvaluation, TheWorkcellGivesTheSameAsTheCell) {
  const model::Cell cell = testing::paper_cell();
  const Workcell workcell(cell);
  const auto r = initial_r(cell);
  const PoseEvaluation a = evaluate_pose(cell, r, kPose);
  const PoseEvaluation b = evaluate_pose(workcell, r, kPose);
  ASSERT_TRUE(a.feasible());
  EXPECT_EQ(a.distribution.tension.matrix(), b.distribution.tension.matrix());
  EXPECT_EQ(a.state.unstrained_length.matrix(), b.state.unstrained_length.matrix());
}

// The stiffness is the compute library's at the evaluation's own tensions and cable model, and
// handing the catenary's solutions on to it leaves the cable state bit for bit as it was.
TEST(PoseEvaluation, StiffnessAtTheEvaluatedTensions) {
  model::Cell cell = testing::paper_cell();
  const compute::CellGeometry geometry(cell);
  const auto r = initial_r(cell);
  const compute::Pose pose{compute::Vec3(0.5, -1, 1.5), compute::Vec3(0, -0.05, 0.6)};
  for (const model::CableModel cable_model :
       {model::CableModel::Straight, model::CableModel::Hefty, model::CableModel::Catenary}) {
    PoseOptions options;
    options.cable_model = cable_model;
    const PoseEvaluation e = evaluate_pose(cell, r, pose, options);
    ASSERT_TRUE(e.feasible());
    ASSERT_TRUE(e.stiffness.has_value());
    ASSERT_TRUE(e.stiffness_indices.has_value());
    const compute::CableState state =
        compute::cable_state(geometry, e.chords, e.distribution.tension, cable_model);
    EXPECT_EQ(e.state.unstrained_length.matrix(), state.unstrained_length.matrix());
    EXPECT_EQ(e.state.tension_exit.matrix(), state.tension_exit.matrix());
    const compute::PlatformStiffness k =
        compute::platform_stiffness(geometry, e.chords, pose, e.distribution.tension, cable_model);
    EXPECT_EQ(e.stiffness->matrix, k.matrix);
    EXPECT_EQ(e.characteristic_length, compute::characteristic_length(geometry.anchors()));
    EXPECT_EQ(e.reference.force, 1000.0);
    EXPECT_EQ(e.reference.moment, 1000.0);
    const compute::StiffnessIndices s = compute::stiffness_indices(k.matrix, e.characteristic_length);
    EXPECT_EQ(e.stiffness_indices->min_eigenvalue, s.min_eigenvalue);
    EXPECT_EQ(e.stiffness_indices->displacement, s.displacement);
    EXPECT_TRUE(s.stable);
  }

  // The external wrench sets the reference; no tensions, no stiffness.
  cell.performance.external_wrench << 0, 0, -800, 0, 600, 0;
  const PoseEvaluation pushed = evaluate_pose(cell, r, pose);
  EXPECT_EQ(pushed.reference.force, 800.0);
  EXPECT_EQ(pushed.reference.moment, 600.0);
  PoseOptions heavy;
  heavy.acceleration = compute::Vec3(0, 0, 200);
  const PoseEvaluation infeasible = evaluate_pose(cell, r, pose, heavy);
  ASSERT_FALSE(infeasible.feasible());
  EXPECT_FALSE(infeasible.stiffness.has_value());
  EXPECT_FALSE(infeasible.stiffness_indices.has_value());
}

TEST(PoseEvaluation, AConfigurationOfTheWrongSizeIsRefused) {
  const model::Cell cell = testing::paper_cell();
  compute::ParameterVector r(3);
  r << 3, 3, 3;
  try {
    (void)evaluate_pose(cell, r, kPose);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "3 parameter values for 4 parameters");
  }
}

}  // namespace
}  // namespace cablecell::analysis
