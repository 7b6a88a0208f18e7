// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/wrench_matrix.hpp"

#include "cablecell/compute/rotation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>
#include <Eigen/SVD>

namespace cablecell::compute {
namespace {

TEST(WrenchMatrix, ColumnsAreUnitForceAndItsMomentAboutThePlatformOrigin) {
  const CellGeometry g(testing::paper_cell());
  ParameterVector r(4);
  r << 1, 2, 3, 4;
  Pose pose;
  pose.position = Vec3(-1, -2, 0.8);
  pose.angles = Vec3(0, -0.05, 0.7);
  const CableChords c = cable_chords(g, r, pose);
  const WrenchMatrix w = wrench_matrix(c);
  ASSERT_EQ(w.cols(), 8);
  const Mat3 rot = rotation_matrix(pose.angles);
  const CablePoints exits = g.exit_points(r);
  for (int i = 0; i < 8; ++i) {
    const Vec3 b = rot * g.anchors().col(i);
    const Vec3 u = (exits.col(i) - (pose.position + b)).normalized();
    EXPECT_LT((w.block<3, 1>(0, i) - u).norm(), 1e-12);
    EXPECT_LT((w.block<3, 1>(3, i) - b.cross(u)).norm(), 1e-12);
    EXPECT_GT(u.z(), 0);  // suspended: every cable pulls up
  }
  // W τ is the net wrench about O_p of forces τ_i u_i applied at the anchors B_i.
  CableVector tau(8);
  tau << 1000, 2000, 3000, 4000, 5000, 6000, 7000, 8000;
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int i = 0; i < 8; ++i) {
    const Vec3 fi = tau[i] * c.directions.col(i);
    force += fi;
    moment += (c.anchors.col(i) - pose.position).cross(fi);
  }
  const Vec6 wt = w * tau;
  EXPECT_LT((wt.head<3>() - force).norm(), 1e-9);
  EXPECT_LT((wt.tail<3>() - moment).norm(), 1e-9);
}

TEST(WrenchMatrix, HasFullRankOnThePaperCell) {
  const CellGeometry g(testing::paper_cell());
  ParameterVector r(4);
  r << 4, 4, 4, 4;
  Pose pose;
  pose.position = Vec3(0, -1, 1);
  const WrenchMatrix w = wrench_matrix(cable_chords(g, r, pose));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(w);
  EXPECT_GT(svd.singularValues()[5], 1e-2);
}

}  // namespace
}  // namespace cablecell::compute
