// SPDX-License-Identifier: GPL-3.0-or-later
// Cable models at the cell level: weight wrench, exact hefty chord limits, end tensions and
// lengths, and the catenary against the hefty model on the paper cell.
#include "cablecell/compute/cable_models.hpp"

#include "cablecell/compute/rotation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <iostream>
#include <stdexcept>

namespace cablecell::compute {
namespace {

using testing::deg;

ParameterVector parameters(double r1, double r2, double r3, double r4) {
  ParameterVector r(4);
  r << r1, r2, r3, r4;
  return r;
}

Pose pose(double x, double y, double z, double ax = 0, double ay = 0, double az = 0) {
  Pose p;
  p.position = Vec3(x, y, z);
  p.angles = Vec3(deg(ax), deg(ay), deg(az));
  return p;
}

constexpr double kW = 3.3955;
constexpr double kEA = 150e9 * 4.3937e-5;

TEST(CableLoading, WeightWrenchMatchesHandComputation) {
  const CellGeometry geometry(testing::paper_cell());
  // O_p at (0, -1, 1), level, every base 4 m in: the cell is symmetric under a half turn about
  // the vertical through O_p, so the weights' moments cancel. Exit points (world) from
  // paper-cell.md: (∓7 | ∓5, -8 | 6, 6.3); chord lengths by hand (paper-cell.md coordinates):
  // 11.54997, 8.421128, 9.937173, 10.159596 twice, so F_z = -(w/2) Σ l = -136.050442 N.
  const CableChords chords = cable_chords(geometry, parameters(4, 4, 4, 4), pose(0, -1, 1));
  const CableLoading hefty = cable_loading(geometry, chords, CableModel::Hefty);
  EXPECT_NEAR(hefty.weight_wrench[2], -136.05044230402456, 1e-9);
  EXPECT_NEAR(hefty.weight_wrench[0], 0.0, 1e-12);
  EXPECT_NEAR(hefty.weight_wrench[1], 0.0, 1e-12);
  EXPECT_NEAR(hefty.weight_wrench[3], 0.0, 1e-9);
  EXPECT_NEAR(hefty.weight_wrench[4], 0.0, 1e-9);
  EXPECT_NEAR(hefty.weight_wrench[5], 0.0, 1e-12);

  // Turned and tilted: the moment of cable 1 alone, (R b_1) × (-(w l_1/2) e_z), written out:
  // for a load -q e_z at r the moment is (-q r_y, q r_x, 0).
  const Pose turned = pose(1.5, -2, 0.5, 0, -5, 30);
  const CableChords c2 = cable_chords(geometry, parameters(1, 7, 3, 5), turned);
  const CableLoading l2 = cable_loading(geometry, c2, CableModel::Hefty);
  const Mat3 rot = rotation_matrix(turned.angles);
  Vec6 expected = Vec6::Zero();
  for (int i = 0; i < 8; ++i) {
    const Vec3 rb = rot * geometry.anchors().col(i);
    const Vec3 a = c2.exit_points.col(i);
    const double q = 0.5 * kW * (a - (turned.position + rb)).norm();
    expected[2] -= q;
    expected[3] -= q * rb.y();
    expected[4] += q * rb.x();
  }
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(l2.weight_wrench[k], expected[k], 1e-9) << k;
  // The weight pulls the platform down: the chords must lift more than the platform's weight.
  EXPECT_LT(l2.weight_wrench[2], -100.0);

  // Straight cables have no weight; the catenary runs its distribution with the hefty loading.
  const CableLoading straight = cable_loading(geometry, c2, CableModel::Straight);
  EXPECT_EQ(straight.weight_wrench, Vec6::Zero());
  const CableLoading catenary = cable_loading(geometry, c2, CableModel::Catenary);
  EXPECT_EQ(catenary.weight_wrench, l2.weight_wrench);
  EXPECT_EQ(catenary.chord_min, l2.chord_min);
}

TEST(CableLoading, StraightLimitsAreTheCableLimits) {
  const CellGeometry geometry(testing::paper_cell());
  const CableChords chords = cable_chords(geometry, parameters(2, 3, 4, 5), pose(-1, 0, 2, 0, -5, 40));
  const CableLoading straight = cable_loading(geometry, chords, CableModel::Straight);
  ASSERT_EQ(straight.chord_min.size(), 8);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(straight.chord_min[i], 100.0);
    EXPECT_EQ(straight.chord_max[i], 31000.0);
  }
}

TEST(CableLoading, HeftyChordLimitsPutTheEndTensionsExactlyOnTheirLimits) {
  const CellGeometry geometry(testing::paper_cell());
  for (const Pose& p : {pose(0, -1, 1), pose(-4, -5, 0, 0, -5, 70), pose(4, 3, 2.5, 0, 0, 140.0 / 3)}) {
    const CableChords chords = cable_chords(geometry, parameters(0, 8, 2, 6), p);
    const CableLoading loading = cable_loading(geometry, chords, CableModel::Hefty);
    const CableState at_min = cable_state(geometry, chords, loading.chord_min, CableModel::Hefty);
    const CableState at_max = cable_state(geometry, chords, loading.chord_max, CableModel::Hefty);
    for (int i = 0; i < 8; ++i) {
      EXPECT_NEAR(at_min.tension_platform[i], 100.0, 1e-10) << i;
      EXPECT_NEAR(at_max.tension_exit[i], 31000.0, 1e-8) << i;
      // τ_B(τ_min)² = τ_min² - 2 τ_min h sin θ + h²: the chord must carry more than τ_min exactly
      // when h < 2 τ_min sin θ. The half weight at A always adds to τ_A: chord_max < τ_max.
      const double h = 0.5 * kW * chords.lengths[i];
      EXPECT_EQ(loading.chord_min[i] > 100.0, h < 2 * 100.0 * chords.directions(2, i)) << i;
      EXPECT_LT(loading.chord_max[i], 31000.0) << i;
      EXPECT_GT(at_min.tension_exit[i], at_min.tension_platform[i]) << i;
    }
    // Inside the limits both end tensions are within the cable's limits.
    const CableVector mid = 0.5 * (loading.chord_min + loading.chord_max);
    const CableState inside = cable_state(geometry, chords, mid, CableModel::Hefty);
    EXPECT_GT(inside.tension_platform.minCoeff(), 100.0);
    EXPECT_LT(inside.tension_exit.maxCoeff(), 31000.0);
  }
}

TEST(CableLoading, HeftyChordLimitsHandleHeavyCables) {
  // A cable so heavy that τ_min < (w l/2) cos θ: τ_B never drops to τ_min, so chord_min is the
  // bottom of τ_B's rising branch, τ = (w l/2) sin θ; and τ_max < (w l/2) cos θ: empty interval.
  model::Cell cell = testing::paper_cell();
  cell.cable_types[0].weight_per_length = 2000;  // N/m
  cell.cable_types[0].tension_min = 50;
  cell.cable_types[0].tension_max = 6000;
  const CellGeometry geometry(cell);
  const CableChords chords = cable_chords(geometry, parameters(4, 4, 4, 4), pose(0, -1, 1));
  const CableLoading loading = cable_loading(geometry, chords, CableModel::Hefty);
  for (int i = 0; i < 8; ++i) {
    const Vec3 u = chords.directions.col(i);
    const double h = 0.5 * 2000 * chords.lengths[i];
    const double cosine = std::hypot(u.x(), u.y());
    ASSERT_GT(h * cosine, 6000.0);
    EXPECT_NEAR(loading.chord_min[i], h * u.z(), 1e-9 * h) << i;
    EXPECT_LT(loading.chord_max[i], loading.chord_min[i]) << i;
  }
}

TEST(CableState, StraightCablesCarryTheChordTensionAndStretch) {
  const CellGeometry geometry(testing::paper_cell());
  const CableChords chords = cable_chords(geometry, parameters(4, 4, 4, 4), pose(0, -1, 1));
  CableVector t(8);
  t << 5000, 6000, 7000, 8000, 9000, 10000, 11000, 12000;
  const CableState s = cable_state(geometry, chords, t, CableModel::Straight);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.slack_mask, 0u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(s.tension_platform[i], t[i]);
    EXPECT_EQ(s.tension_exit[i], t[i]);
    EXPECT_EQ(s.chord_length[i], chords.lengths[i]);
    EXPECT_NEAR(s.unstrained_length[i], chords.lengths[i] / (1 + t[i] / kEA), 1e-15);
    EXPECT_EQ(s.sag[i], 0.0);
  }
  // Cable 1: l = 11.54997 m at 5 kN stretches by l τ/EA ≈ 8.76 mm.
  EXPECT_NEAR(s.chord_length[0] - s.unstrained_length[0], 0.008757, 2e-6);
}

TEST(CableState, HeftyEndTensionsLengthAndSag) {
  const CellGeometry geometry(testing::paper_cell());
  const CableChords chords = cable_chords(geometry, parameters(4, 4, 4, 4), pose(0, -1, 1));
  const CableVector t = CableVector::Constant(8, 2000.0);
  const CableState s = cable_state(geometry, chords, t, CableModel::Hefty);
  // Cable 1, by hand: A - B = (-6.04, -8.29, 5.31), l = 11.54997, sin θ = 0.459741,
  // cos θ = 0.888057, w l/2 = 19.60904 N.
  const double l = 11.549970, h = 0.5 * kW * l, sine = 5.31 / l, cosine = std::sqrt(1 - sine * sine);
  EXPECT_NEAR(s.tension_platform[0], std::hypot(2000 * cosine, 2000 * sine - h), 1e-3);
  EXPECT_NEAR(s.tension_exit[0], std::hypot(2000 * cosine, 2000 * sine + h), 1e-3);
  EXPECT_NEAR(s.tension_exit[0] - s.tension_platform[0], 2 * h * sine, 0.02);  // ≈ w l sin θ
  const double sagged = l * (1 + std::pow(kW * l * cosine / 2000, 2) / 24);
  EXPECT_NEAR(s.unstrained_length[0], sagged / (1 + 2000 / kEA), 1e-6);
  EXPECT_NEAR(s.sag[0], kW * l * l * cosine / (8 * 2000), 1e-6);  // ≈ 25.1 mm
  EXPECT_NEAR(s.sag[0], 0.02516, 1e-4);
}

TEST(CableState, ZeroOrNegativeTensionIsSlackAndFinite) {
  const CellGeometry geometry(testing::paper_cell());
  const CableChords chords = cable_chords(geometry, parameters(4, 4, 4, 4), pose(0, -1, 1));
  CableVector t = CableVector::Constant(8, 8000.0);
  t[2] = 0;
  t[5] = -10;
  for (CableModel model : {CableModel::Straight, CableModel::Hefty, CableModel::Catenary}) {
    const CableState s = cable_state(geometry, chords, t, model);
    EXPECT_EQ(s.slack_mask, (1u << 2) | (1u << 5)) << static_cast<int>(model);
    EXPECT_TRUE(s.tension_platform.allFinite() && s.tension_exit.allFinite() &&
                s.unstrained_length.allFinite() && s.sag.allFinite());
    EXPECT_EQ(s.unstrained_length[2], chords.lengths[2]);
    EXPECT_EQ(s.converged, model != CableModel::Catenary);
  }
}

TEST(CableState, RejectsMismatchedSizes) {
  const CellGeometry geometry(testing::paper_cell());
  const CableChords chords = cable_chords(geometry, parameters(4, 4, 4, 4), pose(0, -1, 1));
  EXPECT_THROW(cable_state(geometry, chords, CableVector::Constant(7, 1000.0), CableModel::Hefty),
               std::invalid_argument);
  CableChords wrong = chords;
  wrong.lengths.resize(6);
  EXPECT_THROW(cable_loading(geometry, wrong, CableModel::Hefty), std::invalid_argument);
}

// τ balancing the static platform with the hefty model, W τ = f - weight_wrench, as close as
// possible to a uniform tension: a plausible distribution that depends on no other module.
// The paper platform's centre of mass is O_p, so at rest f = [m g e_z ; 0].
CableVector balanced_tensions(const CellGeometry& geometry, const CableChords& chords, double level) {
  const CableLoading loading = cable_loading(geometry, chords, CableModel::Hefty);
  Eigen::MatrixXd wd(6, 8);
  for (int i = 0; i < 8; ++i) {
    const Vec3 u = chords.directions.col(i);
    wd.col(i) << u, Vec3(chords.relative_anchors.col(i)).cross(u);
  }
  Vec6 f = Vec6::Zero();
  f[2] = geometry.platform().mass * model::kGravity;
  f -= loading.weight_wrench;
  const Eigen::VectorXd uniform = Eigen::VectorXd::Constant(8, level);
  const Eigen::VectorXd correction =
      wd.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(f - wd * uniform);
  return uniform + correction;
}

TEST(CableState, CatenaryAgreesWithHeftyWithinATenthOfAPercentOnThePaperCell) {
  const CellGeometry geometry(testing::paper_cell());
  double worst_force = 0, worst_length = 0;
  int compared = 0;
  for (double x : {-4.0, 0.0, 4.0}) {
    for (double y : {-5.0, -1.0, 3.0}) {
      for (double z : {0.0, 2.5}) {
        for (double az : {0.0, 70.0}) {
          const Pose p = pose(x, y, z, 0, -5, az);
          const CableChords chords = cable_chords(geometry, parameters(4, 4, 4, 4), p);
          // The balanced tensions when they are those of a loaded cell (3-20 kN), and a fixed
          // spread of 5-15 kN: the comparison is per cable, for the same horizontal force.
          CableVector spread(8);
          spread << 5000, 15000, 6500, 13500, 8000, 12000, 9500, 11000;
          const CableVector balanced = balanced_tensions(geometry, chords, 9000);
          for (const CableVector& t : {spread, balanced}) {
            if (t.minCoeff() < 3000 || t.maxCoeff() > 20000) continue;
            const CableState hefty = cable_state(geometry, chords, t, CableModel::Hefty);
            const CableState cat = cable_state(geometry, chords, t, CableModel::Catenary);
            ASSERT_TRUE(cat.converged);
            for (int i = 0; i < 8; ++i) {
              const double db =
                  std::abs(cat.tension_platform[i] - hefty.tension_platform[i]) / hefty.tension_platform[i];
              const double da = std::abs(cat.tension_exit[i] - hefty.tension_exit[i]) / hefty.tension_exit[i];
              EXPECT_LT(db, 1e-3) << x << " " << y << " " << z << " cable " << i;
              EXPECT_LT(da, 1e-3) << x << " " << y << " " << z << " cable " << i;
              worst_force = std::max({worst_force, db, da});
              worst_length =
                  std::max(worst_length, std::abs(cat.unstrained_length[i] - hefty.unstrained_length[i]));
              EXPECT_NEAR(cat.sag[i], hefty.sag[i], 0.01 * hefty.sag[i]);
            }
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GE(compared, 40);
  // The catenary's weight is w L0 (not w l) and its distribution along the curve is not half
  // and half, so the two differ, but by far less than the tolerance.
  EXPECT_GT(worst_force, 1e-7);
  EXPECT_LT(worst_length, 2e-6);  // L0 = S / (1 + τ/EA) for hefty; S - τ l/EA would be tens of µm off
  std::cout << "catenary vs hefty over " << compared << " poses: end forces within " << worst_force
            << " relative, unstrained lengths within " << worst_length * 1e6 << " µm\n";
}

TEST(CableState, CatenaryWarmStartReusesAndReturnsSolutions) {
  const CellGeometry geometry(testing::paper_cell());
  const Pose p0 = pose(0, -1, 1, 0, 0, 10), p1 = pose(0.005, -1, 1, 0, 0, 10);
  const CableChords c0 = cable_chords(geometry, parameters(4, 4, 4, 4), p0);
  const CableChords c1 = cable_chords(geometry, parameters(4, 4, 4, 4), p1);
  const CableVector t0 = balanced_tensions(geometry, c0, 9000);
  const CableVector t1 = balanced_tensions(geometry, c1, 9000);
  std::array<CatenarySolution, kMaxCables> solutions{};
  const CableState s0 = cable_state(geometry, c0, t0, CableModel::Catenary, &solutions);
  ASSERT_TRUE(s0.converged);
  for (int i = 0; i < 8; ++i) {
    const CatenarySolution& c = solutions[static_cast<std::size_t>(i)];
    EXPECT_TRUE(c.converged);
    EXPECT_EQ(c.unstrained_length, s0.unstrained_length[i]);
    EXPECT_EQ(c.tension_platform, s0.tension_platform[i]);
    // The curve ends at B: last point = horizontal and vertical distance from A to B.
    const Vec3 d = c0.anchors.col(i) - c0.exit_points.col(i);
    const auto pts = catenary_points(c, kW, kEA, 5);
    EXPECT_NEAR(pts.back().x, std::hypot(d.x(), d.y()), 1e-9);
    EXPECT_NEAR(pts.back().z, d.z(), 1e-9);
  }
  const CableState warm = cable_state(geometry, c1, t1, CableModel::Catenary, &solutions);
  const CableState cold = cable_state(geometry, c1, t1, CableModel::Catenary);
  ASSERT_TRUE(warm.converged);
  for (int i = 0; i < 8; ++i) {
    EXPECT_LE(solutions[static_cast<std::size_t>(i)].iterations, 2);
    EXPECT_NEAR(warm.unstrained_length[i], cold.unstrained_length[i], 1e-10);
    EXPECT_NEAR(warm.tension_exit[i], cold.tension_exit[i], 1e-6);
  }
  // Straight and hefty leave the solutions alone.
  const auto before = solutions[0].unstrained_length;
  (void)cable_state(geometry, c0, t0, CableModel::Hefty, &solutions);
  EXPECT_EQ(solutions[0].unstrained_length, before);
}

}  // namespace
}  // namespace cablecell::compute
