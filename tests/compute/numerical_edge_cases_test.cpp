// SPDX-License-Identifier: GPL-3.0-or-later
// Numerical edge cases: rank-deficient W (every cable in one plane, anchors at one or two
// points), zero-area feasible polygons, zero-length cables, the platform exactly at an exit
// point's height, a catenary with near-zero tension. No NaN leaves compute: each gives a finite
// result whose status, mask or flag says what is wrong.
#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/dynamics.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/tension_distribution.hpp"
#include "cablecell/compute/wrench_matrix.hpp"
#include "paper_cell.hpp"
#include "tension/common.hpp"

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <vector>

namespace cablecell::compute {
namespace {

using model::CableModel;

constexpr CableModel kModels[] = {CableModel::Straight, CableModel::Hefty, CableModel::Catenary};

ParameterVector paper_r(double v = 3) { return ParameterVector::Constant(4, v); }

Vec6 hanging_weight(double mass) { return (Vec6() << 0, 0, mass * model::kGravity, 0, 0, 0).finished(); }

int rank_of(const WrenchMatrix& w) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd{Eigen::MatrixXd(w)};
  svd.setThreshold(1e-10);
  return static_cast<int>(svd.rank());
}

// Every number a tension distribution reports is finite, except the documented -infinity margin
// of a rank-deficient W; nothing is NaN.
void expect_no_nan(const TensionDistribution& d) {
  EXPECT_TRUE(d.tension.allFinite()) << d.tension.transpose();
  EXPECT_FALSE(std::isnan(d.margin));
  EXPECT_FALSE(std::isnan(d.area));
  for (int k = 0; k < d.vertex_count; ++k) {
    EXPECT_TRUE(d.vertices[static_cast<std::size_t>(k)].allFinite());
  }
  if (d.status != TensionStatus::RankDeficient) {
    EXPECT_TRUE(std::isfinite(d.margin)) << d.margin;
  }
}

void expect_finite(const CableState& s) {
  EXPECT_TRUE(s.tension_platform.allFinite()) << s.tension_platform.transpose();
  EXPECT_TRUE(s.tension_exit.allFinite()) << s.tension_exit.transpose();
  EXPECT_TRUE(s.chord_length.allFinite());
  EXPECT_TRUE(s.unstrained_length.allFinite()) << s.unstrained_length.transpose();
  EXPECT_TRUE(s.sag.allFinite()) << s.sag.transpose();
}

void expect_finite(const CableLoading& l) {
  EXPECT_TRUE(l.weight_wrench.allFinite());
  EXPECT_TRUE(l.chord_min.allFinite()) << l.chord_min.transpose();
  EXPECT_TRUE(l.chord_max.allFinite()) << l.chord_max.transpose();
}

// Eight exit points on a horizontal ring of radius 6 m at height 5 m, and the platform's eight
// anchors on a ring of radius 1 m in its own xy plane: with the platform at z = 5 every cable is
// horizontal and in the plane z = 5.
struct PlanarLayout {
  CablePoints exits = CablePoints(3, 8);
  CablePoints anchors = CablePoints(3, 8);
  Pose pose;
  PlanarLayout() {
    for (int i = 0; i < 8; ++i) {
      const double a = std::numbers::pi / 4 * i;
      exits.col(i) = Vec3(6 * std::cos(a + 0.2), 6 * std::sin(a + 0.2), 5);
      anchors.col(i) = Vec3(std::cos(a), std::sin(a), 0);
    }
    pose.position = Vec3(0, 0, 5);
  }
};

TEST(RankDeficientW, AllCablesInOnePlaneCannotCarryTheWeight) {
  const PlanarLayout layout;
  const CableChords chords = cable_chords(layout.exits, layout.anchors, layout.pose);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(chords.directions(2, i), 0.0);
  }
  const WrenchMatrix w = wrench_matrix(chords);
  EXPECT_EQ(rank_of(w), 3);  // f_x, f_y and the moment about z only

  TensionSolver solver;
  EXPECT_FALSE(solver.factor(w));
  EXPECT_FALSE(solver.full_rank());
  const CableVector tmin = CableVector::Constant(8, 100), tmax = CableVector::Constant(8, 31000);
  const TensionDistribution d = solver.solve(hanging_weight(2000), tmin, tmax);
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  EXPECT_EQ(d.margin, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.tension, CableVector::Zero(8));
  EXPECT_FALSE(solver.feasible(hanging_weight(2000), tmin, tmax));
  expect_no_nan(d);
  // Even a wrench the plane could carry (a pure moment about z) is refused: W is singular.
  const Vec6 twist = (Vec6() << 0, 0, 0, 0, 0, 100).finished();
  EXPECT_EQ(distribute_tensions(w, twist, tmin, tmax).status, TensionStatus::RankDeficient);
}

TEST(RankDeficientW, AllCablesInOnePlaneThroughTheCableModels) {
  // The same planar layout with the paper cell's cables: loading and states stay finite.
  const CellGeometry geometry(testing::paper_cell());
  const PlanarLayout layout;
  const CableChords chords = cable_chords(layout.exits, layout.anchors, layout.pose);
  for (const CableModel model : kModels) {
    SCOPED_TRACE(static_cast<int>(model));
    const CableLoading loading = cable_loading(geometry, chords, model);
    expect_finite(loading);
    const TensionDistribution d =
        distribute_tensions(wrench_matrix(chords), hanging_weight(2000) - loading.weight_wrench,
                            loading.chord_min, loading.chord_max);
    EXPECT_EQ(d.status, TensionStatus::RankDeficient);
    expect_no_nan(d);
    const CableState s = cable_state(geometry, chords, CableVector::Constant(8, 5000), model);
    expect_finite(s);
    EXPECT_EQ(s.slack_mask, 0U);
    // Horizontal cables of 5.09 m: the hefty and catenary sag under their own weight.
    if (model != CableModel::Straight) {
      EXPECT_GT(s.sag.minCoeff(), 0.0);
      EXPECT_TRUE(s.converged);
    }
  }
}

TEST(RankDeficientW, AnchorsAtOnePointCannotBalanceAMoment) {
  const CellGeometry geometry(testing::paper_cell());
  Pose pose;
  pose.position = Vec3(0, -1, 1);
  const CablePoints exits = geometry.exit_points(paper_r());
  const CableChords chords = cable_chords(exits, CablePoints::Zero(3, 8), pose);
  const WrenchMatrix w = wrench_matrix(chords);
  EXPECT_EQ(rank_of(w), 3);
  const TensionDistribution d =
      distribute_tensions(w, hanging_weight(2000), geometry.tension_min(), geometry.tension_max());
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  expect_no_nan(d);
}

TEST(RankDeficientW, AnchorsAtTwoPointsCannotTurnAboutTheirLine) {
  // A bar platform: B1, B3, B5, B7 at one end, the others at the other. Forces through two
  // points span a 5-dimensional space (no moment about the line through them).
  const CellGeometry geometry(testing::paper_cell());
  CablePoints bar(3, 8);
  // Alternate cables, so that each end pulls towards both bridges.
  for (int i = 0; i < 8; ++i) bar.col(i) = i % 2 == 0 ? Vec3(-1, 0, 1) : Vec3(1, 0, 1);
  Pose pose;
  pose.position = Vec3(0, -1, 1);
  const CableChords chords = cable_chords(geometry.exit_points(paper_r()), bar, pose);
  const WrenchMatrix w = wrench_matrix(chords);
  EXPECT_EQ(rank_of(w), 5);
  TensionSolver solver;
  EXPECT_FALSE(solver.factor(w));
  const TensionDistribution d =
      solver.solve(hanging_weight(2000), geometry.tension_min(), geometry.tension_max());
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  EXPECT_STREQ(to_string(d.status), "rank-deficient");
  expect_no_nan(d);
}

TEST(RankDeficientW, CoincidentAnchorAndExitPointsGiveEqualColumns) {
  // Cables 1 and 2 share both ends (their exit points moved onto one point): W has two equal
  // columns, a rank of 6 is still possible with the six others. The solver must still answer,
  // and give both cables the same tension (the centroid is symmetric in them).
  const CellGeometry geometry(testing::paper_cell());
  CablePoints exits = geometry.exit_points(paper_r());
  CablePoints anchors = geometry.anchors();
  exits.col(1) = exits.col(0);
  anchors.col(1) = anchors.col(0);
  Pose pose;
  pose.position = Vec3(0, -1, 1);
  const WrenchMatrix w = wrench_matrix(cable_chords(exits, anchors, pose));
  EXPECT_EQ(w.col(0), w.col(1));
  const TensionDistribution d =
      distribute_tensions(w, hanging_weight(2000), geometry.tension_min(), geometry.tension_max());
  expect_no_nan(d);
  if (rank_of(w) == 6) {
    ASSERT_NE(d.status, TensionStatus::RankDeficient);
    if (d.feasible()) {
      EXPECT_NEAR(d.tension[0], d.tension[1], 1e-6 * d.tension.cwiseAbs().maxCoeff());
      EXPECT_LT((w * d.tension - hanging_weight(2000)).norm(), 1e-6 * 2000 * model::kGravity);
    }
  } else {
    EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  }
}

// ------------------------------------------------------------------ zero-area feasible polygons

struct PaperPose {
  CellGeometry geometry{testing::paper_cell()};
  Pose pose;
  WrenchMatrix w;
  Vec6 f;
  PaperPose() {
    pose.position = Vec3(0, -1, 1);
    const CableChords chords = cable_chords(geometry, paper_r(), pose);
    w = wrench_matrix(chords);
    f = hanging_weight(2000);
  }
};

// The distribution with the given cables pinned (τ_min = τ_max) at their tension in `free`, and
// its polygon's vertices as tensions: a zero-area polygon (a segment, or a point).
struct Pinned {
  TensionDistribution distribution;
  std::vector<CableVector> vertices;
};
Pinned pin_cables(const PaperPose& p, const TensionDistribution& free, std::initializer_list<int> cables) {
  CableVector tmin = p.geometry.tension_min(), tmax = p.geometry.tension_max();
  for (const int i : cables) tmin[i] = tmax[i] = free.tension[i];
  TensionSolver solver;
  EXPECT_TRUE(solver.factor(p.w));
  Pinned out{solver.solve(p.f, tmin, tmax), {}};
  expect_no_nan(out.distribution);
  EXPECT_NEAR(out.distribution.area, 0.0, 1e-6);
  const CableVector particular = solver.pseudo_inverse() * p.f;
  for (int k = 0; k < out.distribution.vertex_count; ++k)
    out.vertices.push_back(particular +
                           solver.null_basis() * out.distribution.vertices[static_cast<std::size_t>(k)]);
  return out;
}

TEST(ZeroAreaPolygon, OneCablePinnedToOneTensionGivesASegment) {
  const PaperPose p;
  const TensionDistribution free =
      distribute_tensions(p.w, p.f, p.geometry.tension_min(), p.geometry.tension_max());
  ASSERT_TRUE(free.feasible());
  ASSERT_GT(free.area, 0.0);
  // τ_min = τ_max for cable 3, at the tension it has now: the strip has zero width.
  const Pinned pinned = pin_cables(p, free, {3});
  const TensionDistribution& d = pinned.distribution;
  ASSERT_EQ(d.status, TensionStatus::Feasible) << "margin " << d.margin;
  // Every vertex lies on the line τ_3 = pinned (the walk may repeat the ends of the segment).
  ASSERT_GE(pinned.vertices.size(), 1U);
  for (std::size_t k = 0; k < pinned.vertices.size(); ++k)
    EXPECT_NEAR(pinned.vertices[k][3], free.tension[3], 1e-3) << "vertex " << k;
  EXPECT_NEAR(d.margin, 0.0, 1e-3);  // on cable 3's limits
  EXPECT_NEAR(d.tension[3], free.tension[3], 1e-3);
  EXPECT_LT((p.w * d.tension - p.f).norm(), 1e-6 * p.f.norm());
}

TEST(ZeroAreaPolygon, TwoCablesPinnedGiveAPoint) {
  const PaperPose p;
  const TensionDistribution free =
      distribute_tensions(p.w, p.f, p.geometry.tension_min(), p.geometry.tension_max());
  ASSERT_TRUE(free.feasible());
  const Pinned pinned = pin_cables(p, free, {2, 5});
  const TensionDistribution& d = pinned.distribution;
  ASSERT_EQ(d.status, TensionStatus::Feasible) << "margin " << d.margin;
  // Every vertex is the one point (the walk may repeat it).
  ASSERT_GE(pinned.vertices.size(), 1U);
  for (std::size_t k = 0; k < pinned.vertices.size(); ++k)
    EXPECT_LT((pinned.vertices[k] - free.tension).cwiseAbs().maxCoeff(), 1e-3) << "vertex " << k;
  // Two pinned cables fix λ: the tension is the free centroid's.
  EXPECT_LT((d.tension - free.tension).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(ZeroAreaPolygon, PolygonWalkOnZeroWidthStrips) {
  // Building block: two strips of zero width crossing at (1, 2), inside two wide ones.
  const Vec2 rows[4] = {Vec2(1, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, -1)};
  const double lower[4] = {1, 2, -10, -10};
  const double upper[4] = {1, 2, 10, 10};
  // (The clipping cross-check is not meant for strips of zero width: only the walk runs here.)
  detail::Polygon walk;
  ASSERT_TRUE(detail::feasible_polygon(rows, lower, upper, 4, walk));
  double area = -1;
  const Vec2 c = detail::area_centroid(walk.vertices.data(), walk.vertex_count, area);
  EXPECT_EQ(area, 0.0);
  EXPECT_NEAR(c.x(), 1, 1e-9);
  EXPECT_NEAR(c.y(), 2, 1e-9);
  for (int k = 0; k < walk.vertex_count; ++k) {
    EXPECT_NEAR(walk.vertices[static_cast<std::size_t>(k)].x(), 1, 1e-9);
    EXPECT_NEAR(walk.vertices[static_cast<std::size_t>(k)].y(), 2, 1e-9);
  }
  // Parallel zero-width strips at different offsets: empty, said so.
  const Vec2 parallel[2] = {Vec2(1, 0), Vec2(1, 0)};
  const double lo2[2] = {1, 2}, hi2[2] = {1, 2};
  EXPECT_FALSE(detail::feasible_polygon(parallel, lo2, hi2, 2, walk));
}

// ------------------------------------------------------------------------ zero-length cables

TEST(ZeroLengthCable, AnchorOnItsExitPointIsRankDeficientAndFinite) {
  const CellGeometry geometry(testing::paper_cell());
  // Lift the platform (level) until anchor B2 sits on cable 2's exit point.
  const CablePoints exits = geometry.exit_points(paper_r());
  Pose pose;
  pose.position = exits.col(1) - geometry.anchors().col(1);
  const CableChords chords = cable_chords(geometry, paper_r(), pose);
  // On it to rounding (p + b - b is not p): a few ulps of 6 m, far below kShortestChord.
  ASSERT_LT(chords.lengths[1], 1e-12);
  EXPECT_EQ(chords.directions.col(1), Vec3::Zero());
  for (const CableModel model : kModels) {
    SCOPED_TRACE(static_cast<int>(model));
    const PoseTensions t = solve_pose(geometry, paper_r(), pose, Motion{}, model);
    EXPECT_EQ(t.distribution.status, TensionStatus::RankDeficient);
    expect_no_nan(t.distribution);
    const CableLoading loading = cable_loading(geometry, chords, model);
    expect_finite(loading);
    CableVector tension = CableVector::Constant(8, 5000);
    const CableState s = cable_state(geometry, chords, tension, model);
    expect_finite(s);
    EXPECT_LT(s.chord_length[1], 1e-12);
    EXPECT_EQ(s.sag[1], 0.0);
    EXPECT_LE(s.unstrained_length[1], 1e-12);
    // (What says "wrong" is the rank-deficient status: the cable itself is a point, its
    // catenary of 1e-15 m is as finite as the others.)
  }
}

TEST(ZeroLengthCable, VerticalCatenaryOfZeroLengthIsFinite) {
  const CatenarySolution s = solve_catenary_for_tension(0.0, 0.0, 5000.0, 3.3955, 6.59e6);
  EXPECT_FALSE(s.converged);
  EXPECT_TRUE(std::isfinite(s.fx) && std::isfinite(s.fz) && std::isfinite(s.unstrained_length) &&
              std::isfinite(s.tension_platform) && std::isfinite(s.tension_exit) && std::isfinite(s.sag));
}

// ------------------------------------------------------- platform at an exit point's height

TEST(PlatformAtExitHeight, HorizontalCableIsHandledByEveryModel) {
  const CellGeometry geometry(testing::paper_cell());
  const CablePoints exits = geometry.exit_points(paper_r());
  // Bridges at 6.3 m; anchor B2 is 2.07 m above O_p: at z = 4.23 m cable 2 is horizontal.
  Pose pose;
  pose.position = Vec3(0, -1, exits(2, 1) - geometry.anchors()(2, 1));
  const CableChords chords = cable_chords(geometry, paper_r(), pose);
  ASSERT_NEAR(chords.directions(2, 1), 0.0, 1e-12);
  ASSERT_GT(chords.lengths[1], 1.0);
  for (const CableModel model : kModels) {
    SCOPED_TRACE(static_cast<int>(model));
    const CableLoading loading = cable_loading(geometry, chords, model);
    expect_finite(loading);
    // Horizontal chord: τ_B = sqrt(τ² + h²) >= τ_min needs τ >= sqrt(τ_min² - h²) (h = w l/2).
    if (model != CableModel::Straight) {
      const double h = 0.5 * geometry.cable(1).weight_per_length * chords.lengths[1];
      EXPECT_NEAR(loading.chord_min[1], std::sqrt(100.0 * 100.0 - h * h), 1e-9);
      EXPECT_NEAR(loading.chord_max[1], std::sqrt(31000.0 * 31000.0 - h * h), 1e-6);
    }
    const PoseTensions t = solve_pose(geometry, paper_r(), pose, Motion{}, model);
    expect_no_nan(t.distribution);
    EXPECT_NE(t.distribution.status, TensionStatus::RankDeficient);
    const CableVector tension = t.distribution.tension.cwiseMax(200.0);
    const CableState s = cable_state(geometry, chords, tension, model);
    expect_finite(s);
    if (model == CableModel::Catenary) {
      EXPECT_TRUE(s.converged);
    }
    // The horizontal cable sags below its chord and carries more at its exit point than at the
    // platform only through its weight: τ_A = τ_B there.
    if (model != CableModel::Straight) {
      EXPECT_GT(s.sag[1], 0.0);
      EXPECT_NEAR(s.tension_exit[1], s.tension_platform[1], 1e-6 * s.tension_exit[1]);
    }
  }
}

// ----------------------------------------------------------- catenary near zero tension

TEST(NearZeroTension, CatenaryCablesAreSlackAndFinite) {
  const CellGeometry geometry(testing::paper_cell());
  Pose pose;
  pose.position = Vec3(0, -1, 1);
  const CableChords chords = cable_chords(geometry, paper_r(), pose);
  for (const double tiny : {1e-3, 1e-9, 1e-300, std::numeric_limits<double>::denorm_min(), 0.0, -0.0}) {
    SCOPED_TRACE(tiny);
    CableVector tension = CableVector::Constant(8, 8000);
    tension[4] = tiny;
    for (const CableModel model : kModels) {
      const CableState s = cable_state(geometry, chords, tension, model);
      expect_finite(s);
      // Sagging models: slack (w l / 2τ far past 30); the straight cable only at τ <= 0.
      const bool slack = model != CableModel::Straight || tiny <= 0;
      EXPECT_EQ(s.slack_mask, slack ? 1U << 4 : 0U) << static_cast<int>(model);
      if (model == CableModel::Catenary) {
        EXPECT_FALSE(s.converged);
      }
    }
  }
  // The catenary alone, for a span of 12 m and a drop of 5 m, at a few micronewtons.
  for (const double fx : {1e-6, 1e-12, 1e-200}) {
    const CatenarySolution s = solve_catenary(12, -5, fx, 3.3955, 6.59e6);
    EXPECT_TRUE(s.slack) << fx;
    EXPECT_FALSE(s.converged) << fx;
    EXPECT_TRUE(std::isfinite(s.fz) && std::isfinite(s.unstrained_length) && std::isfinite(s.sag)) << fx;
  }
}

TEST(NearZeroTension, TinyLimitsGiveFiniteDistributions) {
  // τ_min = 0 and τ_max of a micronewton: the weight cannot be carried; the least violation is
  // finite and names cables.
  const PaperPose p;
  const TensionDistribution d =
      distribute_tensions(p.w, p.f, CableVector::Zero(8), CableVector::Constant(8, 1e-6));
  EXPECT_EQ(d.status, TensionStatus::Infeasible);
  expect_no_nan(d);
  EXPECT_LT(d.margin, -1000.0);
  EXPECT_NE(d.conflict_mask, 0U);
}

}  // namespace
}  // namespace cablecell::compute
