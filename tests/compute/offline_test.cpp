// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/offline.hpp"

#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/stiffness.hpp"

#include "cell_analysis.hpp"
#include "paper_cell.hpp"
#include "ring_cell.hpp"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

namespace cablecell::compute {
namespace {

OfflineOptions straight(model::OfflineCriterion criterion) {
  OfflineOptions o;
  o.cable_model = model::CableModel::Straight;
  o.criterion = criterion;
  return o;
}

// The softest scaled stiffness from the platform stiffness by a general (non-symmetric) eigen
// solver on the symmetric part, not through stiffness_indices().
double softest_stiffness_by_eigen(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose) {
  const PoseTensions t = solve_pose(geometry, r, pose, Motion{}, model::CableModel::Straight);
  const Mat6 k =
      platform_stiffness(geometry, t.chords, pose, t.distribution.tension, model::CableModel::Straight)
          .matrix;
  const double lc = characteristic_length(geometry.anchors());
  Vec6 s_inv;
  s_inv << 1, 1, 1, 1 / lc, 1 / lc, 1 / lc;
  const Mat6 scaled = s_inv.asDiagonal() * (0.5 * (k + k.transpose())) * s_inv.asDiagonal();
  const Eigen::EigenSolver<Mat6> solver(scaled);
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 6; ++i) least = std::min(least, solver.eigenvalues()[i].real());
  return least;
}

TEST(OfflineCompliance, IsTheInverseOfTheSoftestScaledStiffness) {
  testing::CellAnalysis s(testing::ring_cell());
  const Pose pose = boundary_poses(s.cell.performance).front();
  for (const double rho : {2.0, 4.0, 6.0}) {
    const ParameterVector r = testing::parameters({rho});
    const double compliance = softest_compliance(s.geometry, r, pose, model::CableModel::Straight);
    EXPECT_NEAR(compliance * softest_stiffness_by_eigen(s.geometry, r, pose), 1.0, 1e-9) << "rho " << rho;
  }
  // Beyond the tension limit the pose has no tension distribution: no compliance either.
  const ParameterVector beyond = testing::parameters({testing::ring_cell_radius_limit({}) + 0.5});
  EXPECT_EQ(softest_compliance(s.geometry, beyond, pose, model::CableModel::Straight),
            std::numeric_limits<double>::infinity());
}

// One pose, one parameter: the global criterion is minimised where the compliance is, which a
// fine grid finds without any optimiser.
TEST(OfflineCompliance, RingCellOptimumMatchesAGridSearch) {
  const testing::RingCellSpec spec;
  testing::CellAnalysis s(testing::ring_cell(spec));
  const auto poses = boundary_poses(s.cell.performance);
  ASSERT_EQ(poses.size(), 1u);
  const double lower = 1.5, upper = testing::ring_cell_radius_limit(spec) - 0.1;
  NullProgress progress;
  const OfflineResult result =
      optimise_offline(s.geometry, poses, testing::parameters({lower}), testing::parameters({upper}),
                       straight(model::OfflineCriterion::Compliance), progress);
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_EQ(result.pose_criterion, model::OfflineCriterion::Compliance);

  constexpr int kGrid = 4000;
  double best_rho = lower, best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kGrid; ++i) {
    const double rho = lower + (upper - lower) * i / kGrid;
    const double c = 1.0 / softest_stiffness_by_eigen(s.geometry, testing::parameters({rho}), poses[0]);
    if (c < best) {
      best = c;
      best_rho = rho;
    }
  }
  // An interior optimum: steep cables are soft sideways, flat ones soft vertically.
  ASSERT_GT(best_rho, lower + 0.5);
  ASSERT_LT(best_rho, upper - 0.5);
  const double spacing = (upper - lower) / kGrid;
  EXPECT_NEAR(result.r_opt[0], best_rho, 0.05) << "grid spacing " << spacing;
  EXPECT_LE(result.f_star[0], best * (1 + 1e-9));
  EXPECT_NEAR(result.f_opt[0], best, 1e-6 * best);
  EXPECT_FALSE(result.on_upper_bounds);

  // The paper's criterion on the same cell wants the steepest cables, the smallest radius:
  // Σ τ = m g / sin φ falls as φ grows.
  const OfflineResult tensions =
      optimise_offline(s.geometry, poses, testing::parameters({lower}), testing::parameters({upper}),
                       straight(model::OfflineCriterion::Tensions), progress);
  ASSERT_TRUE(tensions.ok) << tensions.message;
  EXPECT_NEAR(tensions.r_opt[0], lower, 1e-4);
  EXPECT_GT(result.r_opt[0] - tensions.r_opt[0], 0.5);
}

TEST(OfflineCompliance, PaperCellOptimumBeatsTheBoxCornersOnTheGlobalCriterion) {
  testing::CellAnalysis s(testing::paper_cell());
  // A few boundary poses keep the test short; the box is the one `bounds` certifies.
  auto poses = boundary_poses(s.cell.performance);
  poses.resize(6);
  const ParameterVector lower = testing::parameters({2.69, 2.91, 2.91, 2.69});
  const ParameterVector upper = testing::parameters({3.41, 3.69, 3.69, 3.41});
  OfflineOptions options;
  options.criterion = model::OfflineCriterion::Compliance;
  NullProgress progress;
  const OfflineResult result = optimise_offline(s.geometry, poses, lower, upper, options, progress);
  ASSERT_TRUE(result.ok) << result.message;
  const auto global = [&](const ParameterVector& r) {
    double sum = 0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const double f = softest_compliance(s.geometry, r, poses[k], model::CableModel::Hefty);
      const double e = (result.f_star[k] - f) / result.f_star[k];
      sum += e * e;
    }
    return sum / static_cast<double>(poses.size());
  };
  EXPECT_NEAR(global(result.r_opt), result.criterion, 1e-12 + 1e-9 * result.criterion);
  for (unsigned corner = 0; corner < 16; ++corner) {
    ParameterVector r = lower;
    for (int k = 0; k < 4; ++k)
      if ((corner >> k) & 1U) r[k] = upper[k];
    EXPECT_LE(result.criterion, global(r) + 1e-12) << "corner " << corner;
  }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_GT(result.f_opt[k], 0.0);
    EXPECT_LE(result.f_star[k], result.f_opt[k] * (1 + 1e-9)) << "pose " << k;
  }
}

}  // namespace
}  // namespace cablecell::compute
