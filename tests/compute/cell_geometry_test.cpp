// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/cell_geometry.hpp"

#include "cablecell/compute/rotation.hpp"
#include "cablecell/model/drive_rule.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <vector>

namespace cablecell::compute {
namespace {

ParameterVector params(std::initializer_list<double> values) {
  ParameterVector r(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (const double v : values) r[k++] = v;
  return r;
}

void expect_point(const Vec3& actual, const Vec3& expected, const char* what) {
  EXPECT_LT((actual - expected).norm(), 1e-12)
      << what << ": " << actual.transpose() << " vs " << expected.transpose();
}

TEST(CellGeometry, ExitPointsMatchThePaperCellTable) {
  const CellGeometry g(testing::paper_cell());
  ASSERT_EQ(g.cable_count(), 8);
  ASSERT_EQ(g.parameter_count(), 4);
  for (const auto& r : {params({1, 2, 3, 4}), params({0, 0, 0, 0}), params({8, 0.5, 7.25, 3})}) {
    const CablePoints a = g.exit_points(r);
    // docs/paper-cell.md, "Exit points".
    expect_point(a.col(0), Vec3(-11 + r[0], -8, 6.3), "base 1 outer");
    expect_point(a.col(1), Vec3(-9 + r[0], -8, 6.3), "base 1 inner");
    expect_point(a.col(2), Vec3(11 - r[1], -8, 6.3), "base 2 outer");
    expect_point(a.col(3), Vec3(9 - r[1], -8, 6.3), "base 2 inner");
    expect_point(a.col(4), Vec3(11 - r[2], 6, 6.3), "base 3 outer");
    expect_point(a.col(5), Vec3(9 - r[2], 6, 6.3), "base 3 inner");
    expect_point(a.col(6), Vec3(-11 + r[3], 6, 6.3), "base 4 outer");
    expect_point(a.col(7), Vec3(-9 + r[3], 6, 6.3), "base 4 inner");
  }
  const CablePoints a = g.exit_points(params({1, 2, 3, 4}));
  expect_point(a.col(0), Vec3(-10, -8, 6.3), "base 1 outer at r1 = 1");
  expect_point(a.col(5), Vec3(6, 6, 6.3), "base 3 inner at r3 = 3");
  EXPECT_EQ(g.cable_base(0), 0);
  EXPECT_EQ(g.cable_base(7), 3);
}

TEST(CellGeometry, AConfigurationOfTheWrongLengthIsRefused) {
  const CellGeometry g(testing::paper_cell());
  ParameterVector three = ParameterVector::Constant(3, 4.0);
  ParameterVector five = ParameterVector::Constant(5, 4.0);
  EXPECT_THROW((void)g.exit_points(three), std::invalid_argument);
  EXPECT_THROW((void)g.exit_points(five), std::invalid_argument);
  EXPECT_NO_THROW((void)g.exit_points(ParameterVector::Constant(4, 4.0)));
}

// The flattened geometry places exit points by the model's drive rule, to the last bit.
TEST(CellGeometry, ExitPointsAreTheDriveRulesBitForBit) {
  for (const bool movable : {false, true}) {
    const model::Cell cell = testing::paper_cell(movable);
    const CellGeometry g(cell);
    std::vector<double> r;
    for (const auto& p : cell.parameters) r.push_back(0.37 * p.lower + 0.63 * p.upper + 0.1);
    ParameterVector rv(static_cast<Eigen::Index>(r.size()));
    for (std::size_t k = 0; k < r.size(); ++k) rv[static_cast<Eigen::Index>(k)] = r[k];
    const CablePoints a = g.exit_points(rv);
    for (int i = 0; i < g.cable_count(); ++i) {
      const auto [base, exit] = cell.find_exit_point(cell.cables[static_cast<std::size_t>(i)].exit_point);
      const Vec3 expected = model::exit_point_position(cell, *base, *exit, r);
      for (int j = 0; j < 3; ++j) EXPECT_EQ(a(j, i), expected[j]) << "cable " << i << " axis " << j;
    }
  }
}

TEST(CellGeometry, MovableCranesMoveTheExitPointsAcross) {
  const CellGeometry g(testing::paper_cell(true));
  ASSERT_EQ(g.parameter_count(), 6);
  const CablePoints a = g.exit_points(params({1, 2, 3, 4, 1.5, 0.5}));
  expect_point(a.col(0), Vec3(-10, -8 + 1.5, 6.3), "base 1 outer, crane A at y = -6.5");
  expect_point(a.col(3), Vec3(7, -8 + 1.5, 6.3), "base 2 inner");
  expect_point(a.col(4), Vec3(8, 6 - 0.5, 6.3), "base 3 outer, crane B at y = 5.5");
  expect_point(a.col(7), Vec3(-5, 6 - 0.5, 6.3), "base 4 inner");
  // r5 moves only crane A's exit points, along +y.
  expect_point(g.exit_point_derivative(1, 4), Vec3(0, 1, 0), "dA2/dr5");
  expect_point(g.exit_point_derivative(6, 4), Vec3::Zero(), "dA7/dr5");
  expect_point(g.exit_point_derivative(6, 5), Vec3(0, -1, 0), "dA7/dr6");
}

TEST(CellGeometry, ExitPointDerivativesMatchDifferences) {
  const CellGeometry g(testing::paper_cell(true));
  const ParameterVector r = params({1, 2, 3, 4, 0.5, 1.0});
  const double h = 1e-3;
  for (int k = 0; k < 6; ++k) {
    ParameterVector rp = r, rm = r;
    rp[k] += h;
    rm[k] -= h;
    const CablePoints d = (g.exit_points(rp) - g.exit_points(rm)) / (2 * h);
    for (int i = 0; i < 8; ++i) {
      EXPECT_LT((d.col(i) - g.exit_point_derivative(i, k)).norm(), 1e-9) << "cable " << i << " r" << k + 1;
    }
  }
  // Base 2 moves inwards (towards -x) as r2 grows.
  expect_point(g.exit_point_derivative(2, 1), Vec3(-1, 0, 0), "dA3/dr2");
}

TEST(CellGeometry, AnchorsChordsAndLimits) {
  const CellGeometry g(testing::paper_cell());
  expect_point(g.anchors().col(0), Vec3(-0.96, 1.29, -0.01), "B1");
  expect_point(g.anchors().col(6), Vec3(-1.28, -0.43, 2.01), "B7");
  Pose pose;
  pose.position = Vec3(1, -2, 0.5);
  pose.angles = Vec3(0.1, -0.05, 0.8);
  const CablePoints world = g.anchors_world(pose);
  const Mat3 rot = rotation_matrix(pose.angles);
  expect_point(world.col(2), pose.position + rot * Vec3(1.28, 0.43, 2.01), "B3 in the world");

  const ParameterVector r = params({1, 2, 3, 4});
  const CableChords c = cable_chords(g, r, pose);
  for (int i = 0; i < 8; ++i) {
    const Vec3 chord = g.exit_points(r).col(i) - world.col(i);
    EXPECT_NEAR(c.lengths[i], chord.norm(), 1e-12);
    expect_point(c.directions.col(i), chord.normalized(), "u_i");
    expect_point(c.relative_anchors.col(i), rot * g.anchors().col(i), "R b_i");
    expect_point(c.anchors.col(i), world.col(i), "B_i");
  }
  // Cable 1 at the reference pose: from (1 - 0.96·..., ...) up to (-10, -8, 6.3).
  EXPECT_GT(c.lengths[0], 6.0);
  EXPECT_EQ(g.tension_min()[3], 100.0);
  EXPECT_EQ(g.tension_max()[3], 31000.0);
  EXPECT_EQ(g.platform().mass, 2000.0);
  EXPECT_NEAR(g.platform().inertia(1, 1), 2000.0 * 4 / 6, 1e-9);
}

TEST(CellGeometry, ZeroLengthChordHasZeroDirection) {
  const CellGeometry g(testing::paper_cell());
  Pose pose;
  pose.position = Vec3(0, -1, 1);
  CablePoints exits = g.exit_points(params({1, 2, 3, 4}));
  exits.col(4) = pose.position + g.anchors().col(4);
  const CableChords c = cable_chords(exits, g.anchors(), pose);
  EXPECT_EQ(c.lengths[4], 0.0);
  EXPECT_TRUE(c.directions.allFinite());
  EXPECT_EQ(c.directions.col(4), Vec3::Zero());
}

}  // namespace
}  // namespace cablecell::compute
