// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/tension_distribution.hpp"

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/dynamics.hpp"
#include "cablecell/compute/performance_set.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/wrench_matrix.hpp"
#include "paper_cell.hpp"
#include "tension/common.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace cablecell::compute {
namespace {

using PlaneBasis = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxCables, 2>;
using NullBasis = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxCables>;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
bool has(std::uint32_t mask, int i) { return ((mask >> static_cast<unsigned>(i)) & 1U) != 0; }

CableVector constant_limits(int m, double value) { return CableVector::Constant(m, value); }

// A random suspended cell: exit points on a ceiling, anchors on a 2 m platform, a random pose.
struct RandomCase {
  WrenchMatrix w;
  Vec6 wrench;
  CableVector tmin, tmax;
};

RandomCase random_case(std::mt19937& rng, int m, double wrench_scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CablePoints exits(3, m), anchors(3, m);
  for (int i = 0; i < m; ++i) {
    exits.col(i) = Vec3(10 * u(rng), 7 * u(rng), 6.3);
    anchors.col(i) = Vec3(u(rng), u(rng), 1 + u(rng));
  }
  Pose pose;
  pose.position = Vec3(3 * u(rng), 3 * u(rng), 1 + u(rng));
  pose.angles = Vec3(0.1 * u(rng), 0.1 * u(rng), u(rng));
  RandomCase c;
  c.w = wrench_matrix(cable_chords(exits, anchors, pose));
  PlatformInertia platform;
  platform.mass = 2000;
  platform.inertia = Mat3::Identity() * 1333.3;
  Motion motion;
  motion.acceleration = wrench_scale * Vec3(u(rng), u(rng), u(rng));
  motion.angular_acceleration = wrench_scale * Vec3(u(rng), u(rng), u(rng));
  c.wrench = required_wrench(platform, rotation_matrix(pose.angles), motion);
  c.tmin = constant_limits(m, 100.0);
  c.tmax = constant_limits(m, 31000.0);
  return c;
}

// ------------------------------------------------------------- brute-force polygon reference

struct Reference {
  std::vector<Vec2> hull;  // counter-clockwise
  double area = 0;
  Vec2 centroid = Vec2::Zero();
};

// All pairwise crossings of the 2m bound lines that meet every strip, convex hull. The strips are
// widened by `widen` on each side first (negative: narrowed).
Reference brute_force(const std::vector<Vec2>& rows, std::vector<double> lower, std::vector<double> upper,
                      double widen) {
  const auto m = rows.size();
  double scale = 1;
  for (std::size_t i = 0; i < m; ++i) {
    scale = std::max({scale, std::abs(lower[i]), std::abs(upper[i])});
    lower[i] -= widen;
    upper[i] += widen;
  }
  const double tol = 1e-12 * scale;  // a crossing lies on its own two lines up to rounding
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < 2 * m; ++i) {
    for (std::size_t j = i + 1; j < 2 * m; ++j) {
      const Vec2& a = rows[i % m];
      const Vec2& b = rows[j % m];
      const double ca = i < m ? lower[i] : upper[i - m];
      const double cb = j < m ? lower[j % m] : upper[j - m];
      const double det = cross2(a, b);
      if (std::abs(det) < 1e-14 * a.norm() * b.norm()) continue;
      const Vec2 p((ca * b.y() - cb * a.y()) / det, (a.x() * cb - b.x() * ca) / det);
      bool inside = true;
      for (std::size_t k = 0; k < m && inside; ++k) {
        const double t = rows[k].dot(p);
        inside = t >= lower[k] - tol && t <= upper[k] + tol;
      }
      if (inside) points.push_back(p);
    }
  }
  Reference ref;
  if (points.empty()) return ref;
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  // Andrew's monotone chain.
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    const Vec2& p = points[i];
    while (k >= t && cross2(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0) --k;
    hull[k++] = p;
  }
  hull.resize(k > 1 ? k - 1 : k);
  ref.hull = hull;
  double twice = 0;
  Vec2 moment = Vec2::Zero();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i] - hull[0], b = hull[(i + 1) % hull.size()] - hull[0];
    twice += cross2(a, b);
    moment += cross2(a, b) * (a + b);
  }
  ref.area = 0.5 * twice;
  if (twice > 0) ref.centroid = hull[0] + moment / (3 * twice);
  return ref;
}

struct StripCase {
  std::vector<Vec2> rows;
  std::vector<double> lower, upper;
};

// Random strips; `kind` picks plain, nearly-degenerate (a few lines through one point, a
// nearly-zero width, near-parallel rows) and infeasible variants.
StripCase random_strips(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), v(0.0, 1.0);
  const int m = 8;
  StripCase s;
  s.rows.resize(m);
  s.lower.resize(m);
  s.upper.resize(m);
  for (int i = 0; i < m; ++i) s.rows[static_cast<std::size_t>(i)] = Vec2(u(rng), u(rng));
  if (kind == 3) {
    // Near-parallel rows.
    for (int i = 1; i < m; i += 2) {
      s.rows[static_cast<std::size_t>(i)] =
          s.rows[static_cast<std::size_t>(i - 1)] + 1e-7 * Vec2(u(rng), u(rng));
    }
  }
  const Vec2 center(1e4 * u(rng), 1e4 * u(rng));
  for (int i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double c = s.rows[k].dot(center);
    double below = 1e4 * v(rng), above = 1e4 * v(rng);
    if (kind == 1 && i < 3) below = 0;  // three lower lines through `center`: a sharp corner
    if (kind == 2) {
      // A sliver: one strip nearly zero wide through the centre.
      if (i == 0) below = 1e-3 * v(rng), above = 1e-3 * v(rng);
    }
    if (kind == 4 && i == 0) below = -2e4 * v(rng) - 1, above = below + 5e3 * v(rng);  // likely empty
    if (kind == 5) below = 1e4 * u(rng), above = below + 1e4 * v(rng);                 // anything
    s.lower[k] = c - below;
    s.upper[k] = c + above;
  }
  return s;
}

TEST(PolygonWalk, AgreesWithBruteForceVertexEnumeration) {
  std::mt19937 rng(20140531);
  int compared_nonempty = 0, compared_empty = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const int kind = trial % 6;
    const StripCase s = random_strips(rng, kind);
    double scale = 1;
    for (std::size_t i = 0; i < 8; ++i) scale = std::max({scale, std::abs(s.lower[i]), std::abs(s.upper[i])});
    detail::Polygon walked, clipped;
    const bool walk_nonempty =
        detail::feasible_polygon(s.rows.data(), s.lower.data(), s.upper.data(), 8, walked);
    const bool clip_nonempty =
        detail::clipped_polygon(s.rows.data(), s.lower.data(), s.upper.data(), 8, clipped);
    // Reference with a slightly tight and a slightly loose tolerance: a case in between is on the
    // knife edge of emptiness and either answer is right.
    const Reference tight = brute_force(s.rows, s.lower, s.upper, -1e-7 * scale);
    const Reference loose = brute_force(s.rows, s.lower, s.upper, 1e-7 * scale);
    if (loose.hull.empty()) {
      EXPECT_FALSE(walk_nonempty) << "trial " << trial;
      EXPECT_FALSE(clip_nonempty) << "trial " << trial;
      ++compared_empty;
      continue;
    }
    if (tight.hull.size() < 3 || tight.area <= 1e-9 * scale * scale) continue;
    ASSERT_TRUE(walk_nonempty) << "trial " << trial << " kind " << kind;
    ASSERT_TRUE(clip_nonempty) << "trial " << trial;
    double area = 0, clip_area = 0;
    const Vec2 c = detail::area_centroid(walked.vertices.data(), walked.vertex_count, area);
    const Vec2 cc = detail::area_centroid(clipped.vertices.data(), clipped.vertex_count, clip_area);
    const Reference exact = brute_force(s.rows, s.lower, s.upper, 0.0);
    EXPECT_NEAR(area, exact.area, 1e-6 * exact.area + 1e-6 * scale) << "trial " << trial << " kind " << kind;
    EXPECT_NEAR(clip_area, exact.area, 1e-6 * exact.area + 1e-6 * scale) << "trial " << trial;
    EXPECT_LT((c - exact.centroid).norm(), 1e-6 * scale) << "trial " << trial << " kind " << kind;
    EXPECT_LT((cc - exact.centroid).norm(), 1e-6 * scale) << "trial " << trial;
    // The walk's vertices are the hull's (duplicates where three lines meet are allowed).
    for (int k = 0; k < walked.vertex_count; ++k) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& h : exact.hull)
        nearest = std::min(nearest, (h - walked.vertices[static_cast<std::size_t>(k)]).norm());
      EXPECT_LT(nearest, 1e-6 * scale) << "trial " << trial;
    }
    // Counter-clockwise.
    EXPECT_GT(area, 0);
    ++compared_nonempty;
  }
  EXPECT_GT(compared_nonempty, 2500);
  EXPECT_GT(compared_empty, 300);
}

TEST(PolygonWalk, BindingCablesAreTheEdges) {
  // A square |λx| <= 1, |λy| <= 1 cut by a redundant strip and a corner-cutting one.
  const std::vector<Vec2> rows = {Vec2(1, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, -1)};
  const std::vector<double> lower = {-1, -1, -10, -1.5}, upper = {1, 1, 10, 10};
  detail::Polygon p;
  ASSERT_TRUE(detail::feasible_polygon(rows.data(), lower.data(), upper.data(), 4, p));
  EXPECT_EQ(p.binding_mask, 0b1011U);  // cable 2 (|λx + λy| <= 10) never binds
  EXPECT_EQ(p.vertex_count, 5);
  double area = 0;
  const Vec2 c = detail::area_centroid(p.vertices.data(), p.vertex_count, area);
  // The square minus the triangle λx - λy < -1.5 cut off at (-1, 1): legs of 0.5.
  EXPECT_NEAR(area, 4 - 0.125, 1e-12);
  const double cut_x = -1 + 0.5 / 3, cut_y = 1 - 0.5 / 3;
  EXPECT_NEAR(c.x(), (0 - 0.125 * cut_x) / (4 - 0.125), 1e-12);
  EXPECT_NEAR(c.y(), (0 - 0.125 * cut_y) / (4 - 0.125), 1e-12);
}

TEST(AreaCentroid, DegeneratePolygonsGiveTheMidpointOrThePoint) {
  const std::array<Vec2, 4> segment = {Vec2(0, 0), Vec2(2, 2), Vec2(2, 2), Vec2(0, 0)};
  double area = -1;
  const Vec2 mid = detail::area_centroid(segment.data(), 4, area);
  EXPECT_EQ(area, 0);
  EXPECT_NEAR(mid.x(), 1, 1e-15);
  EXPECT_NEAR(mid.y(), 1, 1e-15);
  const std::array<Vec2, 3> point = {Vec2(3, -1), Vec2(3, -1), Vec2(3, -1)};
  const Vec2 p = detail::area_centroid(point.data(), 3, area);
  EXPECT_EQ(area, 0);
  EXPECT_EQ(p, Vec2(3, -1));
  // The area centroid, not the vertex mean: a quadrilateral with one short edge.
  const std::array<Vec2, 4> quad = {Vec2(0, 0), Vec2(4, 0), Vec2(4, 1e-3), Vec2(0, 3)};
  const Vec2 c = detail::area_centroid(quad.data(), 4, area);
  EXPECT_NEAR(area, 0.5 * 4 * (3 + 1e-3), 1e-12);
  // Trapezoid with parallel sides 3 and 1e-3 at x = 0 and 4: centroid x = h (a + 2b) / (3 (a + b)).
  EXPECT_NEAR(c.x(), 4 * (3 + 2e-3) / (3 * (3 + 1e-3)), 1e-12);
}

// ----------------------------------------------------------------------- the full solver

TEST(TensionSolver, ResidualAndLimitsOnRandomFeasibleCases) {
  std::mt19937 rng(7);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const RandomCase c = random_case(rng, 8, trial % 3 == 0 ? 4.0 : 1.0);
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w));
    const TensionDistribution d = solver.solve(c.wrench, c.tmin, c.tmax);
    ASSERT_NE(d.status, TensionStatus::RankDeficient);
    ASSERT_TRUE(d.tension.allFinite());
    EXPECT_EQ(solver.feasible(c.wrench, c.tmin, c.tmax), d.feasible()) << "trial " << trial;
    if (!d.feasible()) {
      ++infeasible;
      EXPECT_LT(d.margin, 0);
      EXPECT_NE(d.conflict_mask, 0U);
      EXPECT_EQ(d.vertex_count, 0);
      continue;
    }
    ++feasible;
    const double residual = (c.w * d.tension - c.wrench).norm();
    EXPECT_LE(residual, 1e-9 * c.wrench.norm()) << "trial " << trial;
    EXPECT_GE(d.margin, -kTensionTolerance * 31000);
    for (int i = 0; i < 8; ++i) {
      EXPECT_GE(d.tension[i], 100 - 1e-5);
      EXPECT_LE(d.tension[i], 31000 + 1e-5);
    }
    EXPECT_NEAR(d.margin,
                std::min((d.tension.array() - 100).minCoeff(), (31000 - d.tension.array()).minCoeff()), 1e-9);
    // The centroid lies inside the returned polygon (λ = Nᵀ(τ - τ_p)).
    const CableVector particular = solver.pseudo_inverse() * c.wrench;
    const Vec2 lambda = solver.null_basis().transpose() * (d.tension - particular);
    if (d.vertex_count >= 3) {
      EXPECT_GT(d.area, 0);
      for (int k = 0; k < d.vertex_count; ++k) {
        const Vec2& a = d.vertices[static_cast<std::size_t>(k)];
        const Vec2& b = d.vertices[static_cast<std::size_t>((k + 1) % d.vertex_count)];
        EXPECT_GE(cross2(b - a, lambda - a), -1e-9 * (b - a).norm() * 31000) << "trial " << trial;
      }
      EXPECT_NE(d.binding_mask, 0U);
    }
  }
  EXPECT_GT(feasible, 150);
  EXPECT_GT(infeasible, 150);
}

// A warm start never changes the answer: at random cells, wrenches that keep, change or empty the
// polygon, random limits (sharp corners, slivers) and a hint left over from another cell.
TEST(TensionSolver, PolygonHintGivesTheColdAnswer) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), v(0.0, 1.0);
  PolygonHint foreign;
  int compared = 0, feasible = 0, exact = 0;
  std::uint64_t hits = 0, misses = 0, repairs = 0;
  for (int cell = 0; cell < 300; ++cell) {
    RandomCase base = random_case(rng, 8, 1.0);
    TensionSolver solver;
    for (int draw = 0; draw < 100; ++draw) {  // a cell where the unperturbed wrench is feasible
      ASSERT_TRUE(solver.factor(base.w));
      if (solver.feasible(base.wrench, base.tmin, base.tmax)) break;
      base = random_case(rng, 8, 1.0);
    }
    PolygonHint hint = cell % 2 == 0 ? foreign : PolygonHint();
    CableVector tmin = base.tmin, tmax = base.tmax;
    if (cell % 3 == 1) {
      for (int i = 0; i < 8; ++i) tmin[i] = 100 + 4000 * v(rng), tmax[i] = tmin[i] + 2000 + 20000 * v(rng);
    }
    for (int step = 0; step < 40; ++step) {
      // Small steps mostly keep the polygon's edges; every 8th step jumps.
      const double size = step % 8 == 7 ? 0.5 : 0.01;
      Vec6 f = base.wrench;
      for (int i = 0; i < 6; ++i) f[i] += size * std::abs(base.wrench[2]) * u(rng);
      const TensionDistribution cold = solver.solve(f, tmin, tmax);
      const TensionDistribution warm = solver.solve(f, tmin, tmax, &hint);
      const TensionSummary summary = solver.summarise(f, tmin, tmax, &hint);
      ASSERT_EQ(warm.status, cold.status) << "cell " << cell << " step " << step;
      ASSERT_EQ(summary.status, cold.status);
      ASSERT_EQ(summary.conflict_mask, cold.conflict_mask);
      EXPECT_NEAR(warm.margin, cold.margin, 1e-9 * 31000);
      EXPECT_NEAR(summary.margin, cold.margin, 1e-9 * 31000);
      for (int i = 0; i < 8; ++i) EXPECT_NEAR(warm.tension[i], cold.tension[i], 1e-9 * 31000) << i;
      exact += warm.tension == cold.tension ? 1 : 0;
      feasible += cold.feasible() ? 1 : 0;
      ++compared;
    }
    hits += hint.hits();
    misses += hint.misses();
    repairs += hint.repairs();
    foreign = hint;
  }
  EXPECT_GT(feasible, compared / 2);
  EXPECT_LT(feasible, compared);
  EXPECT_GT(hits, static_cast<std::uint64_t>(feasible));  // both warm calls per case mostly hit
  // Some misses were decided by the shorter walk from the most recent cycle, the rest by the whole
  // walk, and both were compared above (398 of 14 888 here: an infeasible case misses on every call
  // and has no polygon to repair).
  EXPECT_GT(repairs, misses / 100) << repairs << " of " << misses;
  EXPECT_GT(exact, compared * 99 / 100) << exact << " of " << compared;  // unless a line grazes a vertex
}

// Many wrenches at once (four per vector) give summarise()'s answers: random cells and limits
// (slivers, sharp corners), batches of every length mod 4, wrenches that keep, change or empty the
// polygon, and a hint left over from another cell. The AVX2 and the baseline kernels give the same
// bits; against the cold summarise() the margins agree to the tolerance, and to the bit unless a
// line grazes a vertex (as for PolygonHintGivesTheColdAnswer).
TEST(TensionSolver, SummariesOfManyWrenchesAreTheOneByOneSummaries) {
  std::vector<std::vector<TensionSummary>> by_kernels[2];
  std::vector<std::vector<TensionDistribution>> tensions[2];
  std::uint64_t hits = 0, misses = 0;
  for (const bool baseline : {false, true}) {
    detail::use_baseline_vector_kernels(baseline);
    EXPECT_EQ(detail::avx2_vector_kernels(), !baseline && __builtin_cpu_supports("avx2"));
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> u(-1.0, 1.0), v(0.0, 1.0);
    PolygonHint foreign;
    int compared = 0, feasible = 0, exact = 0;
    for (int cell = 0; cell < 200; ++cell) {
      RandomCase base = random_case(rng, 8, 1.0);
      TensionSolver solver;
      for (int draw = 0; draw < 100; ++draw) {
        ASSERT_TRUE(solver.factor(base.w));
        if (solver.feasible(base.wrench, base.tmin, base.tmax)) break;
        base = random_case(rng, 8, 1.0);
      }
      CableVector tmin = base.tmin, tmax = base.tmax;
      if (cell % 3 == 1) {
        for (int i = 0; i < 8; ++i) tmin[i] = 100 + 4000 * v(rng), tmax[i] = tmin[i] + 2000 + 20000 * v(rng);
      }
      const int n = 1 + cell % 23 + (cell % 5 == 0 ? 41 : 0);
      std::vector<Vec6> wrenches;
      for (int k = 0; k < n; ++k) {
        const double size = k % 8 == 7 ? 0.5 : 0.01;
        Vec6 f = base.wrench;
        for (int i = 0; i < 6; ++i) f[i] += size * std::abs(base.wrench[2]) * u(rng);
        wrenches.push_back(f);
      }
      PolygonHint hint = cell % 2 == 0 ? foreign : PolygonHint();
      PolygonHint solve_hint = hint;
      std::vector<TensionSummary> out(wrenches.size());
      std::vector<TensionDistribution> whole(wrenches.size());
      solver.summarise(wrenches, tmin, tmax, out, &hint);
      solver.solve(wrenches, tmin, tmax, whole, &solve_hint);
      for (std::size_t k = 0; k < wrenches.size(); ++k) {
        const TensionDistribution one = solver.solve(wrenches[k], tmin, tmax);
        ASSERT_EQ(whole[k].status, one.status) << "cell " << cell << " wrench " << k;
        ASSERT_EQ(whole[k].margin, out[k].margin) << "cell " << cell << " wrench " << k;
        ASSERT_EQ(whole[k].vertex_count, one.vertex_count) << "cell " << cell << " wrench " << k;
        EXPECT_EQ(whole[k].binding_mask, one.binding_mask) << "cell " << cell << " wrench " << k;
        for (int i = 0; i < 8; ++i) EXPECT_NEAR(whole[k].tension[i], one.tension[i], 1e-9 * 31000) << k;
        const TensionSummary cold = solver.summarise(wrenches[k], tmin, tmax);
        ASSERT_EQ(out[k].status, cold.status) << "cell " << cell << " wrench " << k;
        ASSERT_EQ(out[k].conflict_mask, cold.conflict_mask) << "cell " << cell << " wrench " << k;
        EXPECT_NEAR(out[k].margin, cold.margin, 1e-9 * 31000) << "cell " << cell << " wrench " << k;
        exact += out[k].margin == cold.margin ? 1 : 0;
        feasible += cold.feasible() ? 1 : 0;
        ++compared;
      }
      if (!baseline) {
        hits += hint.hits();
        misses += hint.misses();
      }
      by_kernels[baseline ? 1 : 0].push_back(out);
      tensions[baseline ? 1 : 0].push_back(whole);
      foreign = hint;
    }
    EXPECT_GT(feasible, compared / 2);
    EXPECT_LT(feasible, compared);
    EXPECT_GT(exact, compared * 99 / 100) << exact << " of " << compared;
  }
  detail::use_baseline_vector_kernels(false);
  // Both kernels ran the same cells with the same hints: the same answers to the bit.
  ASSERT_EQ(by_kernels[0].size(), by_kernels[1].size());
  for (std::size_t c = 0; c < by_kernels[0].size(); ++c) {
    for (std::size_t k = 0; k < by_kernels[0][c].size(); ++k) {
      ASSERT_EQ(by_kernels[0][c][k].status, by_kernels[1][c][k].status) << c << " " << k;
      ASSERT_EQ(by_kernels[0][c][k].margin, by_kernels[1][c][k].margin) << c << " " << k;
      const TensionDistribution &a = tensions[0][c][k], &b = tensions[1][c][k];
      ASSERT_EQ(a.area, b.area) << c << " " << k;
      ASSERT_EQ(a.vertex_count, b.vertex_count) << c << " " << k;
      for (int j = 0; j < a.vertex_count; ++j)
        ASSERT_EQ(a.vertices[static_cast<std::size_t>(j)], b.vertices[static_cast<std::size_t>(j)])
            << c << " " << k;
      for (int i = 0; i < 8; ++i) ASSERT_EQ(a.tension[i], b.tension[i]) << c << " " << k;
    }
  }
  // Remembered polygons decided more wrenches than the walk did (3482 against 2482 here: every
  // eighth wrench jumps, and an infeasible one misses every time).
  EXPECT_GT(hits, misses) << hits << " hits, " << misses << " misses";
}

// What the lanes do not serve goes one by one, with the same answers and errors: 6 and 10 cables,
// a wrench that is not finite (the same error as summarise()), and a span of the wrong length.
TEST(TensionSolver, SummariesOfManyWrenchesOutsideTheLanes) {
  std::mt19937 rng(31);
  for (const int m : {6, 10}) {
    const RandomCase c = random_case(rng, m, 0.3);
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w));
    std::vector<Vec6> wrenches(9, c.wrench);
    for (std::size_t k = 0; k < wrenches.size(); ++k) wrenches[k][2] *= 1.0 + 0.05 * static_cast<double>(k);
    std::vector<TensionSummary> out(wrenches.size());
    std::vector<TensionDistribution> whole(wrenches.size());
    solver.summarise(wrenches, c.tmin, c.tmax, out);
    solver.solve(wrenches, c.tmin, c.tmax, whole);
    for (std::size_t k = 0; k < wrenches.size(); ++k) {
      const TensionSummary one = solver.summarise(wrenches[k], c.tmin, c.tmax);
      EXPECT_EQ(out[k].status, one.status) << m << " " << k;
      EXPECT_EQ(out[k].margin, one.margin) << m << " " << k;
      const TensionDistribution d = solver.solve(wrenches[k], c.tmin, c.tmax);
      EXPECT_EQ(whole[k].status, d.status) << m << " " << k;
      EXPECT_EQ(whole[k].tension, d.tension) << m << " " << k;
    }
  }
  const RandomCase c = random_case(rng, 8, 0.3);
  TensionSolver solver;
  ASSERT_TRUE(solver.factor(c.w));
  std::vector<Vec6> wrenches(6, c.wrench);
  std::vector<TensionSummary> out(6);
  wrenches[5][3] = std::numeric_limits<double>::quiet_NaN();
  // The message of the std::invalid_argument a call throws ("" when it throws none).
  auto error_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const std::string single = error_of([&] { (void)solver.summarise(wrenches[5], c.tmin, c.tmax); });
  EXPECT_FALSE(single.empty());
  EXPECT_EQ(error_of([&] { solver.summarise(wrenches, c.tmin, c.tmax, out); }), single);
  // The five finite wrenches before it were answered.
  const TensionSummary first = solver.summarise(wrenches[0], c.tmin, c.tmax);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(out[static_cast<std::size_t>(k)].status, first.status) << k;
    EXPECT_EQ(out[static_cast<std::size_t>(k)].margin, first.margin) << k;
  }
  std::vector<TensionSummary> short_out(5);
  EXPECT_EQ(error_of([&] { solver.summarise(wrenches, c.tmin, c.tmax, short_out); }),
            "tension summaries: 5 places for 6 wrenches");
  std::vector<TensionDistribution> long_out(7);
  EXPECT_EQ(error_of([&] { solver.solve(wrenches, c.tmin, c.tmax, long_out); }),
            "tension distributions: 7 places for 6 wrenches");
}

// distribute_tensions() has its own 8-cable path for a single wrench (elimination of [W | f],
// clipping instead of the sorted walk): it must give solve()'s answer, on random cells with random
// limits (slivers, sharp corners) and on the paper cell's performance set.
TEST(TensionSolver, SingleWrenchPathGivesTheSolverAnswer) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> v(0.0, 1.0);
  int compared = 0, feasible = 0, same_edges = 0, answered = 0;
  auto compare = [&](const WrenchMatrix& w, const Vec6& f, const CableVector& tmin, const CableVector& tmax) {
    TensionSolver solver;
    solver.factor(w);
    const TensionDistribution expected = solver.solve(f, tmin, tmax);
    const TensionDistribution got = distribute_tensions(w, f, tmin, tmax);
    // The path itself: when it answers, it is distribute_tensions()'s answer, which must be solve()'s.
    TensionDistribution own;
    if (detail::single_wrench_eight_cables(w, f, tmin, tmax, own)) {
      ++answered;
      ASSERT_EQ(own.status, got.status);
      for (int i = 0; i < 8; ++i) ASSERT_EQ(own.tension[i], got.tension[i]) << i;
    }
    ASSERT_EQ(got.status, expected.status);
    ASSERT_EQ(got.tension.size(), expected.tension.size());
    for (int i = 0; i < 8; ++i) ASSERT_NEAR(got.tension[i], expected.tension[i], 1e-9 * tmax.maxCoeff()) << i;
    EXPECT_NEAR(got.margin, expected.margin, 1e-9 * tmax.maxCoeff());
    EXPECT_EQ(got.conflict_mask, expected.conflict_mask);
    EXPECT_NEAR(got.area, expected.area, 1e-9 * std::max(1.0, expected.area));
    ++compared;
    if (!expected.feasible()) return;
    ++feasible;
    same_edges +=
        got.binding_mask == expected.binding_mask && got.vertex_count == expected.vertex_count ? 1 : 0;
    // The same polygon: every vertex of one is a vertex of the other.
    for (int k = 0; k < got.vertex_count; ++k) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int j = 0; j < expected.vertex_count; ++j) {
        nearest = std::min(nearest, (got.vertices[static_cast<std::size_t>(k)] -
                                     expected.vertices[static_cast<std::size_t>(j)])
                                        .norm());
      }
      EXPECT_LT(nearest, 1e-6) << "vertex " << k;
    }
  };
  for (int trial = 0; trial < 3000; ++trial) {
    RandomCase c = random_case(rng, 8, trial % 2 == 0 ? 1.0 : 4.0);
    if (trial % 3 == 1) {
      for (int i = 0; i < 8; ++i)
        c.tmin[i] = 100 + 4000 * v(rng), c.tmax[i] = c.tmin[i] + 2000 + 20000 * v(rng);
    }
    compare(c.w, c.wrench, c.tmin, c.tmax);
  }
  const model::Cell cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  const CablePoints exits = geometry.exit_points(ParameterVector::Constant(4, 4.0));
  const std::vector<Motion> motions = discretise(cell.performance).motions;  // the 64 of the paper
  for (const double x : {-4.0, 0.0, 4.0}) {
    for (const double tz : {0.0, 70.0}) {
      Pose pose;
      pose.position = Vec3(x, -1, 2.5);
      pose.angles = Vec3(0, testing::deg(-5), testing::deg(tz));
      const WrenchMatrix w = wrench_matrix(cable_chords(exits, geometry.anchors(), pose));
      for (const Motion& motion : motions) {
        const Vec6 f = required_wrench(geometry.platform(), rotation_matrix(pose.angles), motion);
        compare(w, f, geometry.tension_min(), geometry.tension_max());
      }
    }
  }
  EXPECT_EQ(compared, 3000 + 6 * 64);
  EXPECT_GT(feasible, 500) << feasible << " of "
                           << compared;  // 609: the paper cell and the mild random cells
  EXPECT_GT(compared - feasible, 500);
  EXPECT_GT(same_edges, feasible * 999 / 1000) << same_edges << " of " << feasible;
  // Most feasible cases are answered by the single-wrench path, not handed to the solver.
  EXPECT_GT(answered, feasible * 99 / 100) << answered << " of " << feasible;  // 609 of 609
}

TEST(TensionSolver, MinimumNormParticularSolutionAndOrthonormalBasis) {
  std::mt19937 rng(11);
  for (const int m : {6, 7, 8, 10}) {
    const RandomCase c = random_case(rng, m);
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w));
    const auto& n = solver.null_basis();
    ASSERT_EQ(n.cols(), m - 6);
    EXPECT_LT((c.w * n).norm(), 1e-12);
    EXPECT_LT((n.transpose() * n - Eigen::MatrixXd::Identity(m - 6, m - 6)).norm(), 1e-13);
    // W⁺ against Eigen's complete orthogonal decomposition pseudo-inverse.
    const Eigen::MatrixXd reference = Eigen::MatrixXd(c.w).completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_LT((Eigen::MatrixXd(solver.pseudo_inverse()) - reference).norm(), 1e-10 * reference.norm())
        << "m " << m;
  }
}

// The 8-cable elimination pivots down the columns in order and falls back to complete pivoting
// when a third column nearly depends on the ones before it: a cell whose cables 2-4 are within
// a degree of cable 1 takes that fallback, and must still give the exact null space and W⁺.
TEST(TensionSolver, NearlyParallelCablesTakeTheCompletePivoting) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    RandomCase c = random_case(rng, 8);
    for (int i = 1; i <= 3; ++i) {
      Vec6 column = c.w.col(0);
      column.head<3>() += 0.01 * Vec3::Unit(i - 1);
      column.head<3>().normalize();
      column.tail<3>() += 0.01 * Vec3::Unit(3 - i);
      c.w.col(i) = column;
    }
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w)) << trial;
    const auto& n = solver.null_basis();
    EXPECT_LT((c.w * n).norm(), 1e-12);
    EXPECT_LT((n.transpose() * n - Eigen::Matrix2d::Identity()).norm(), 1e-13);
    const Eigen::MatrixXd reference = Eigen::MatrixXd(c.w).completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_LT((Eigen::MatrixXd(solver.pseudo_inverse()) - reference).norm(), 1e-9 * reference.norm())
        << trial;
    const TensionDistribution d = solver.solve(c.wrench, c.tmin, c.tmax);
    const TensionDistribution one = distribute_tensions(c.w, c.wrench, c.tmin, c.tmax);
    ASSERT_EQ(one.status, d.status);
    if (d.feasible()) {
      EXPECT_LT((c.w * d.tension - c.wrench).norm(), 1e-9 * c.wrench.norm());
      EXPECT_LT((one.tension - d.tension).norm(), 1e-9 * 31000);
    }
  }
}

TEST(TensionSolver, InfeasibleCasesReportTheLeastViolation) {
  std::mt19937 rng(99);
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 60; ++trial) {
    const RandomCase c = random_case(rng, 8, 6.0);
    const TensionDistribution d = distribute_tensions(c.w, c.wrench, c.tmin, c.tmax);
    if (d.status != TensionStatus::Infeasible) continue;
    ++checked;
    ASSERT_TRUE(d.tension.allFinite());
    const double miss = -d.margin;
    ASSERT_GT(miss, 0);
    // The reported τ balances f and misses only the conflicting cables, by at most |margin|.
    EXPECT_LE((c.w * d.tension - c.wrench).norm(), 1e-9 * c.wrench.norm());
    for (int i = 0; i < 8; ++i) {
      const double slack = std::min(d.tension[i] - 100, 31000 - d.tension[i]);
      EXPECT_GE(slack, -miss - 1e-9 * 31000);
      if (!has(d.conflict_mask, i)) {
        EXPECT_GE(slack, -kTensionTolerance * 31000) << "trial " << trial;
      }
    }
    // Least: widening every limit by a bit less than |margin| stays infeasible, a bit more is feasible.
    const double wide_margin = 1e-4 * miss + 1e-3;
    const auto narrower = distribute_tensions(c.w, c.wrench, c.tmin.array() - (miss - wide_margin),
                                              c.tmax.array() + (miss - wide_margin));
    const auto wider = distribute_tensions(c.w, c.wrench, c.tmin.array() - (miss + wide_margin),
                                           c.tmax.array() + (miss + wide_margin));
    EXPECT_EQ(narrower.status, TensionStatus::Infeasible) << "trial " << trial;
    EXPECT_EQ(wider.status, TensionStatus::Feasible) << "trial " << trial;
  }
  EXPECT_GE(checked, 30);
}

// The least widening (the infeasible path's linear program) against brute force: the best vertex
// of the program in (λ, δ), every triple of the 2m constraints solved and checked. Random strips,
// some of them zero rows (constant cables), some parallel, at m = 3 to 10.
TEST(LeastWidening, AgreesWithBruteForceOverAllVertices) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), v(0.0, 1.0);
  int settled = 0, cases = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int m = 3 + trial % 8;
    std::vector<Vec2> rows(static_cast<std::size_t>(m));
    std::vector<double> lower(static_cast<std::size_t>(m)), upper(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) {
      const auto k = static_cast<std::size_t>(i);
      rows[k] = Vec2(u(rng), u(rng));
      if (trial % 5 == 1 && i == 2) rows[k] = Vec2::Zero();             // a constant cable
      if (trial % 7 == 3 && i == 1 && m > 3) rows[k] = -2.0 * rows[0];  // a parallel strip
      lower[k] = 20000 * u(rng);
      upper[k] = lower[k] + (trial % 4 == 0 ? 50.0 : 8000.0) * v(rng);  // narrow strips: large misses
    }
    auto normal = [&](int k) {
      const Vec2& n = rows[static_cast<std::size_t>(k < m ? k : k - m)];
      return k < m ? Vec3(n.x(), n.y(), -1.0) : Vec3(-n.x(), -n.y(), -1.0);
    };
    auto bound = [&](int k) {
      return k < m ? upper[static_cast<std::size_t>(k)] : -lower[static_cast<std::size_t>(k - m)];
    };
    double brute = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 2 * m; ++a)
      for (int b = a + 1; b < 2 * m; ++b)
        for (int c = b + 1; c < 2 * m; ++c) {
          Mat3 g;
          g << normal(a).transpose(), normal(b).transpose(), normal(c).transpose();
          if (std::abs(g.determinant()) < 1e-9) continue;
          const Vec3 x = g.inverse() * Vec3(bound(a), bound(b), bound(c));
          bool inside = true;
          for (int k = 0; k < 2 * m && inside; ++k) inside = normal(k).dot(x) <= bound(k) + 1e-6;
          if (inside) brute = std::min(brute, x.z());
        }
    ASSERT_TRUE(std::isfinite(brute)) << "trial " << trial;
    double widening = 0;
    ++cases;
    if (!detail::least_widening(rows.data(), lower.data(), upper.data(), m, widening)) continue;
    ++settled;
    EXPECT_NEAR(widening, brute, 1e-9 * 20000) << "trial " << trial << " m " << m;
  }
  EXPECT_GE(settled, cases * 98 / 100);  // the rest would bisect
}

TEST(TensionSolver, ImpossibleLimitsAreInfeasibleNotNaN) {
  std::mt19937 rng(5);
  const RandomCase c = random_case(rng, 8);
  CableVector tmin = c.tmin, tmax = c.tmax;
  tmin[3] = 500;
  tmax[3] = 400;  // empty strip
  const TensionDistribution d = distribute_tensions(c.w, c.wrench, tmin, tmax);
  EXPECT_EQ(d.status, TensionStatus::Infeasible);
  EXPECT_TRUE(has(d.conflict_mask, 3));
  EXPECT_LE(d.margin, -50 + 1e-6);
  EXPECT_TRUE(d.tension.allFinite());
}

TEST(TensionSolver, RankDeficientCellsAreReported) {
  const model::Cell cell = testing::paper_cell();
  const CellGeometry g(cell);
  ParameterVector r(4);
  r << 1, 2, 3, 4;
  Pose pose;
  pose.position = Vec3(0, -1, 1);
  const CablePoints exits = g.exit_points(r);
  const Vec6 f = (Vec6() << 0, 0, 2000 * 9.81, 0, 0, 0).finished();

  // Cable 3's exit point on its anchor: a zero-length chord.
  CablePoints moved = exits;
  moved.col(2) = pose.position + g.anchors().col(2);
  TensionSolver solver;
  EXPECT_FALSE(solver.factor(wrench_matrix(cable_chords(moved, g.anchors(), pose))));
  TensionDistribution d = solver.solve(f, g.tension_min(), g.tension_max());
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  EXPECT_STREQ(to_string(d.status), "rank-deficient");
  EXPECT_TRUE(d.tension.allFinite());
  EXPECT_EQ(d.tension.size(), 8);
  EXPECT_FALSE(std::isnan(d.margin));

  // All anchors at one point: no moment about it can be balanced.
  CablePoints one_point = CablePoints::Zero(3, 8);
  d = distribute_tensions(wrench_matrix(cable_chords(exits, one_point, pose)), f, g.tension_min(),
                          g.tension_max());
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);

  // Fewer than 6 cables, and a NaN in W.
  WrenchMatrix w = wrench_matrix(cable_chords(exits, g.anchors(), pose));
  EXPECT_FALSE(solver.factor(w.leftCols(5)));
  w(4, 6) = std::numeric_limits<double>::quiet_NaN();
  d = distribute_tensions(w, f, g.tension_min(), g.tension_max());
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  EXPECT_TRUE(d.tension.allFinite());

  // The single-wrench path checks W itself. A zero column (what a zero-length chord leaves) with
  // the other seven still of rank 6: the elimination alone would find N and a polygon.
  w = wrench_matrix(cable_chords(exits, g.anchors(), pose));
  w.col(2).setZero();
  d = distribute_tensions(w, f, g.tension_min(), g.tension_max());
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  EXPECT_TRUE(d.tension.allFinite());
  w = wrench_matrix(cable_chords(exits, g.anchors(), pose));
  w(5, 1) = std::numeric_limits<double>::infinity();
  d = distribute_tensions(w, f, g.tension_min(), g.tension_max());
  EXPECT_EQ(d.status, TensionStatus::RankDeficient);
  EXPECT_TRUE(d.tension.allFinite());
  EXPECT_FALSE(std::isnan(d.margin));
}

TEST(TensionSolver, BadInputsNameTheField) {
  std::mt19937 rng(3);
  const RandomCase bad = random_case(rng, 8);
  TensionSolver solver;
  ASSERT_TRUE(solver.factor(bad.w));
  Vec6 f = bad.wrench;
  f[2] = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)solver.solve(f, bad.tmin, bad.tmax);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wrench[2]"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)solver.solve(bad.wrench, bad.tmin.head(7), bad.tmax), std::invalid_argument);
  CableVector tmax = bad.tmax;
  tmax[5] = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)solver.feasible(bad.wrench, bad.tmin, tmax), std::invalid_argument);

  // A warm hint whose polygon fits the wrench must not let a bad input through its fast path.
  RandomCase c = random_case(rng, 8);
  for (int draw = 0; draw < 100; ++draw) {
    ASSERT_TRUE(solver.factor(c.w));
    if (solver.feasible(c.wrench, c.tmin, c.tmax)) break;
    c = random_case(rng, 8);
  }
  PolygonHint hint;
  ASSERT_TRUE(solver.solve(c.wrench, c.tmin, c.tmax, &hint).feasible());
  ASSERT_TRUE(solver.solve(c.wrench, c.tmin, c.tmax, &hint).feasible());
  ASSERT_EQ(hint.hits(), 1U);
  auto message = [&](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  CableVector wide = c.tmax;
  wide[5] = std::numeric_limits<double>::infinity();
  EXPECT_NE(message([&] { (void)solver.solve(c.wrench, c.tmin, wide, &hint); }).find("tension_max[5] = inf"),
            std::string::npos);
  EXPECT_NE(
      message([&] { (void)solver.summarise(c.wrench, c.tmin, wide, &hint); }).find("tension_max[5] = inf"),
      std::string::npos);
  Vec6 g = c.wrench;
  g[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message([&] { (void)solver.summarise(g, c.tmin, c.tmax, &hint); }).find("wrench[4]"),
            std::string::npos);
  CableVector low = c.tmin;
  low[0] = -std::numeric_limits<double>::infinity();
  EXPECT_NE(message([&] { (void)solver.solve(c.wrench, low, c.tmax, &hint); }).find("tension_min[0] = -inf"),
            std::string::npos);
  EXPECT_THROW((void)solver.summarise(c.wrench, c.tmin.head(7), c.tmax, &hint), std::invalid_argument);
  EXPECT_EQ(hint.hits(), 1U);  // none of them was answered from the hint
}

// ------------------------------------------------------------- wrenches no cable can hold

// Wrenches far beyond any limit: a platform acceleration of up to 1e8 m/s² and wrenches of
// 1e12, 1e15 and 1e300 N. The least widening of the limits is then so large that doubles next to
// it lie farther apart than the tolerance, which the search for it must not wait for: every entry
// point answers Infeasible, with a finite margin far below zero.
std::vector<Vec6> huge_wrenches(std::mt19937& rng, int m) {
  std::vector<Vec6> out;
  out.push_back(random_case(rng, m, 1e8).wrench);  // about 2e11 N
  const Vec6 direction = random_case(rng, m).wrench.normalized();
  for (const double size : {1e12, 1e15, 1e300}) out.push_back(size * direction);
  out.push_back((Vec6() << 0, 0, 1e15, 0, 0, 0).finished());
  out.push_back((Vec6() << 0, 0, -1e15, 0, 0, 0).finished());
  out.push_back((Vec6() << 1e300, -1e300, 1e300, 1e300, -1e300, 1e300).finished());
  return out;
}

void expect_far_out(const TensionDistribution& d, const std::string& where) {
  EXPECT_EQ(d.status, TensionStatus::Infeasible) << where;
  EXPECT_TRUE(std::isfinite(d.margin)) << where << ": margin " << d.margin;
  EXPECT_LT(d.margin, -1e6) << where;
  EXPECT_NE(d.conflict_mask, 0U) << where;
  EXPECT_TRUE(d.tension.allFinite()) << where << ": " << d.tension.transpose();
}

void expect_far_out(const TensionSummary& s, const std::string& where) {
  EXPECT_EQ(s.status, TensionStatus::Infeasible) << where;
  EXPECT_TRUE(std::isfinite(s.margin)) << where << ": margin " << s.margin;
  EXPECT_LT(s.margin, -1e6) << where;
  EXPECT_NE(s.conflict_mask, 0U) << where;
}

TEST(HugeWrench, EightCablesEveryEntryPointAnswersInfeasible) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomCase c = random_case(rng, 8);
    const std::vector<Vec6> wrenches = huge_wrenches(rng, 8);
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w));
    PolygonHint hint;
    for (std::size_t k = 0; k < wrenches.size(); ++k) {
      const Vec6& f = wrenches[k];
      const std::string where = "trial " + std::to_string(trial) + " wrench " + std::to_string(k);
      expect_far_out(solver.solve(f, c.tmin, c.tmax), where + " solve");
      expect_far_out(solver.solve(f, c.tmin, c.tmax, &hint), where + " hinted solve");
      expect_far_out(solver.summarise(f, c.tmin, c.tmax), where + " summarise");
      expect_far_out(solver.summarise(f, c.tmin, c.tmax, &hint), where + " hinted summarise");
      expect_far_out(distribute_tensions(c.w, f, c.tmin, c.tmax), where + " distribute_tensions");
      EXPECT_FALSE(solver.feasible(f, c.tmin, c.tmax)) << where;
    }
    std::vector<TensionSummary> summaries(wrenches.size());
    std::vector<TensionDistribution> distributions(wrenches.size());
    solver.summarise(wrenches, c.tmin, c.tmax, summaries, &hint);
    solver.solve(wrenches, c.tmin, c.tmax, distributions);
    for (std::size_t k = 0; k < wrenches.size(); ++k) {
      const std::string where = "trial " + std::to_string(trial) + " wrench " + std::to_string(k);
      expect_far_out(summaries[k], where + " summaries");
      expect_far_out(distributions[k], where + " distributions");
    }
  }
}

TEST(HugeWrench, OtherCableCountsAnswerInfeasible) {
  std::mt19937 rng(78);
  for (const int m : {6, 7, 10}) {
    for (int trial = 0; trial < 10; ++trial) {
      const RandomCase c = random_case(rng, m);
      TensionSolver solver;
      ASSERT_TRUE(solver.factor(c.w));
      const std::vector<Vec6> wrenches = huge_wrenches(rng, m);
      for (std::size_t k = 0; k < wrenches.size(); ++k) {
        const std::string where =
            "m " + std::to_string(m) + " trial " + std::to_string(trial) + " wrench " + std::to_string(k);
        expect_far_out(solver.solve(wrenches[k], c.tmin, c.tmax), where);
        expect_far_out(distribute_tensions(c.w, wrenches[k], c.tmin, c.tmax), where + " distribute_tensions");
        EXPECT_FALSE(solver.feasible(wrenches[k], c.tmin, c.tmax)) << where;
      }
    }
  }
}

TEST(HugeWrench, WrenchesNotFiniteAreRefused) {
  std::mt19937 rng(79);
  for (const int m : {6, 8, 10}) {
    const RandomCase c = random_case(rng, m);
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w));
    for (const double bad :
         {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::quiet_NaN()}) {
      Vec6 f = c.wrench;
      f[3] = bad;
      PolygonHint hint;
      EXPECT_THROW((void)solver.solve(f, c.tmin, c.tmax), std::invalid_argument) << "m " << m;
      EXPECT_THROW((void)solver.solve(f, c.tmin, c.tmax, &hint), std::invalid_argument) << "m " << m;
      EXPECT_THROW((void)solver.summarise(f, c.tmin, c.tmax, &hint), std::invalid_argument) << "m " << m;
      EXPECT_THROW((void)solver.feasible(f, c.tmin, c.tmax), std::invalid_argument) << "m " << m;
      EXPECT_THROW((void)distribute_tensions(c.w, f, c.tmin, c.tmax), std::invalid_argument) << "m " << m;
      std::vector<TensionSummary> out(1);
      EXPECT_THROW(solver.summarise(std::vector<Vec6>{f}, c.tmin, c.tmax, out), std::invalid_argument)
          << "m " << m;
    }
  }
}

// ----------------------------------------------------------------------- centroid properties

TEST(TensionSolver, CentroidDoesNotDependOnTheNullSpaceBasis) {
  std::mt19937 rng(42);
  int checked = 0;
  for (int trial = 0; trial < 1000 && checked < 80; ++trial) {
    const RandomCase c = random_case(rng, 8);
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w));
    const TensionDistribution d = solver.solve(c.wrench, c.tmin, c.tmax);
    if (!d.feasible() || d.area <= 0) continue;
    ++checked;
    const CableVector particular = solver.pseudo_inverse() * c.wrench;
    const PlaneBasis n = solver.null_basis();
    const double angle = 0.3 + trial;
    Eigen::Matrix2d rotation;
    rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    const Eigen::Matrix2d flip = Eigen::Vector2d(1, -1).asDiagonal();
    Eigen::Matrix2d skew;
    skew << 3.0, 0.7, -0.2, 0.4;  // not orthonormal: the area centroid is affine-invariant
    // Another particular solution: τ_p + N μ.
    const CableVector shifted = particular + n * Vec2(500, -800);
    for (const Eigen::Matrix2d& t :
         {Eigen::Matrix2d(rotation), Eigen::Matrix2d(flip), Eigen::Matrix2d(rotation * flip), skew}) {
      const PlaneBasis other = n * t;
      const TensionDistribution e = detail::polygon_distribution(shifted, other, c.tmin, c.tmax);
      ASSERT_TRUE(e.feasible());
      EXPECT_LT((e.tension - d.tension).cwiseAbs().maxCoeff(), 1e-7 * 31000) << "trial " << trial;
      EXPECT_EQ(e.binding_mask, d.binding_mask);
    }
  }
  EXPECT_GE(checked, 80);
}

TEST(TensionSolver, SymmetricCellGivesPairwiseEqualTensions) {
  // The paper cell is symmetric under a half turn about the vertical line x = 0, y = -1 when
  // r1 = r3 and r2 = r4: it maps exit point i to exit point i + 4 and anchor B_i to B_(i+4).
  const model::Cell cell = testing::paper_cell();
  const CellGeometry g(cell);
  ParameterVector r(4);
  r << 2.5, 5, 2.5, 5;
  const CablePoints exits = g.exit_points(r);
  auto half_turn = [](const Vec3& p) { return Vec3(-p.x(), -2 - p.y(), p.z()); };
  for (int i = 0; i < 4; ++i) {
    ASSERT_LT((half_turn(exits.col(i)) - exits.col(i + 4)).norm(), 1e-12) << "cable " << i + 1;
    const Vec3 b = g.anchors().col(i);
    ASSERT_LT((Vec3(-b.x(), -b.y(), b.z()) - g.anchors().col(i + 4)).norm(), 1e-12);
  }
  for (const double theta_z : {0.0, 0.6}) {
    for (const double az : {0.0, 0.7}) {
      Pose pose;
      pose.position = Vec3(0, -1, 1.3);
      pose.angles = Vec3(0, 0, theta_z);
      Motion motion;
      motion.acceleration = Vec3(0, 0, az);
      motion.angular_acceleration = Vec3(0, 0, 0.5);  // about the symmetry axis: still symmetric
      const Vec6 f = required_wrench(g.platform(), rotation_matrix(pose.angles), motion);
      const WrenchMatrix w = wrench_matrix(cable_chords(g, r, pose));
      TensionSolver solver;
      ASSERT_TRUE(solver.factor(w));
      const TensionDistribution d = solver.solve(f, g.tension_min(), g.tension_max());
      ASSERT_TRUE(d.feasible()) << to_string(d.status);
      ASSERT_GT(d.area, 0);
      for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(d.tension[i], d.tension[i + 4], 1e-6 * d.tension[i])
            << "cable " << i + 1 << " θz " << theta_z;
      }
      // The general method (nearest to the middle of the limits) keeps the symmetry too.
      const CableVector particular = solver.pseudo_inverse() * f;
      const TensionDistribution q =
          detail::nearest_distribution(particular, solver.null_basis(), g.tension_min(), g.tension_max());
      ASSERT_TRUE(q.feasible());
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(q.tension[i], q.tension[i + 4], 1e-6 * q.tension[i]);
      // And the vertical load is carried: Σ τ_i u_z,i = m (g + a_z).
      EXPECT_NEAR(w.row(2).dot(d.tension), 2000 * (9.81 + az), 1e-6);
    }
  }
}

TEST(TensionSolver, CentroidMovesContinuouslyAlongALine) {
  const model::Cell cell = testing::paper_cell();
  const CellGeometry g(cell);
  ParameterVector r(4);
  r << 1, 2, 3, 4;
  PlatformInertia platform = g.platform();
  auto tension_at = [&](double s) {
    Pose pose;
    pose.position = Vec3(-3 + 6 * s, -4 + 6 * s, 0.5 + s);
    pose.angles = Vec3(0, -0.05 * s, 1.2 * s);
    const Vec6 f = required_wrench(platform, rotation_matrix(pose.angles), Motion{});
    const TensionDistribution d =
        distribute_tensions(wrench_matrix(cable_chords(g, r, pose)), f, g.tension_min(), g.tension_max());
    EXPECT_TRUE(d.feasible()) << "s " << s;
    return d.tension;
  };
  // Lipschitz along the line: ten times smaller steps give about ten times smaller changes,
  // which a jumping vertex mean would not.
  double coarse = 0, fine = 0;
  CableVector prev = tension_at(0);
  for (int k = 1; k <= 100; ++k) {
    const CableVector next = tension_at(0.01 * k);
    coarse = std::max(coarse, (next - prev).cwiseAbs().maxCoeff());
    prev = next;
  }
  prev = tension_at(0.5);
  for (int k = 1; k <= 100; ++k) {
    const CableVector next = tension_at(0.5 + 0.001 * k);
    fine = std::max(fine, (next - prev).cwiseAbs().maxCoeff());
    prev = next;
  }
  EXPECT_GT(coarse, 0);
  EXPECT_LT(coarse, 2000);  // N per 1 % of the line (~9 cm)
  EXPECT_LT(fine, 0.3 * coarse);
}

// ----------------------------------------------------------------------- other cable counts

// Reference for any m: a non-empty bounded polytope {λ : lower <= N λ <= upper} has a vertex,
// where k of the 2m bound planes meet; try them all.
bool vertex_enumeration_feasible(const NullBasis& n, const CableVector& lower0, const CableVector& upper0,
                                 double widen) {
  const int m = static_cast<int>(n.rows());
  const int k = static_cast<int>(n.cols());
  // Bounds widened by `widen` (negative: narrowed); crossings lie on their planes up to rounding.
  const CableVector lower = lower0.array() - widen, upper = upper0.array() + widen;
  const double tol =
      1e-10 * std::max(1.0, std::max(lower.cwiseAbs().maxCoeff(), upper.cwiseAbs().maxCoeff()));
  auto inside = [&](const Eigen::VectorXd& lambda) {
    const Eigen::VectorXd t = n * lambda;
    for (int i = 0; i < m; ++i) {
      if (t[i] < lower[i] - tol || t[i] > upper[i] + tol) return false;
    }
    return true;
  };
  if (k == 0) return inside(Eigen::VectorXd(0));
  std::vector<int> pick(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) pick[static_cast<std::size_t>(i)] = i;
  const int planes = 2 * m;
  while (true) {
    Eigen::MatrixXd a(k, k);
    Eigen::VectorXd b(k);
    for (int i = 0; i < k; ++i) {
      const int p = pick[static_cast<std::size_t>(i)];
      a.row(i) = n.row(p % m);
      b[i] = p < m ? lower[p % m] : upper[p % m];
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    if (lu.isInvertible() && inside(lu.solve(b))) return true;
    int i = k - 1;
    while (i >= 0 && pick[static_cast<std::size_t>(i)] == planes - k + i) --i;
    if (i < 0) return false;
    ++pick[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < k; ++j)
      pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
  }
}

TEST(TensionSolver, GeneralMethodFindsATensionWheneverOneExists) {
  std::mt19937 rng(2024);
  for (const int m : {6, 7, 8, 10}) {
    int agree_feasible = 0, agree_infeasible = 0;
    const int trials = m == 10 ? 150 : 400;
    for (int trial = 0; trial < trials; ++trial) {
      RandomCase c = random_case(rng, m, trial % 2 == 0 ? 3.0 : 0.5);
      if (m == 6) c.tmin.setConstant(-31000);  // six cables rarely all pull: allow both signs
      TensionSolver solver;
      ASSERT_TRUE(solver.factor(c.w));
      const CableVector particular = solver.pseudo_inverse() * c.wrench;
      const CableVector lower = c.tmin - particular, upper = c.tmax - particular;
      const bool loose = vertex_enumeration_feasible(solver.null_basis(), lower, upper, 1e-6 * 31000);
      const bool tight = vertex_enumeration_feasible(solver.null_basis(), lower, upper, -1e-6 * 31000);
      const TensionDistribution general =
          detail::nearest_distribution(particular, solver.null_basis(), c.tmin, c.tmax);
      const TensionDistribution d = solver.solve(c.wrench, c.tmin, c.tmax);
      if (m != 8) {
        EXPECT_EQ(d.status, general.status);
      }
      if (tight) {
        EXPECT_TRUE(general.feasible()) << "m " << m << " trial " << trial;
        EXPECT_TRUE(d.feasible()) << "m " << m << " trial " << trial;
        ++agree_feasible;
      } else if (!loose) {
        EXPECT_EQ(general.status, TensionStatus::Infeasible) << "m " << m << " trial " << trial;
        EXPECT_EQ(d.status, TensionStatus::Infeasible) << "m " << m << " trial " << trial;
        EXPECT_LT(general.margin, 0);
        ++agree_infeasible;
      }
      if (general.feasible()) {
        EXPECT_LE((c.w * general.tension - c.wrench).norm(), 1e-9 * c.wrench.norm());
        EXPECT_GE(general.margin, -kTensionTolerance * 31000);
      }
    }
    EXPECT_GT(agree_feasible, trials / 25) << "m " << m;
    EXPECT_GT(agree_infeasible, trials / 20) << "m " << m;
  }
}

TEST(TensionSolver, GeneralMethodIsTheNearestToTheMiddle) {
  // m = 7: the feasible set is an interval of λ; the nearest point to the middle of the limits
  // is the clamp of the unconstrained optimum.
  std::mt19937 rng(8);
  int checked = 0;
  for (int trial = 0; trial < 2000 && checked < 50; ++trial) {
    const RandomCase c = random_case(rng, 7);
    TensionSolver solver;
    ASSERT_TRUE(solver.factor(c.w));
    const TensionDistribution d = solver.solve(c.wrench, c.tmin, c.tmax);
    if (!d.feasible()) continue;
    ++checked;
    const CableVector particular = solver.pseudo_inverse() * c.wrench;
    const Eigen::VectorXd n = solver.null_basis().col(0);
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 7; ++i) {
      const double a = (c.tmin[i] - particular[i]) / n[i], b = (c.tmax[i] - particular[i]) / n[i];
      lo = std::max(lo, std::min(a, b));
      hi = std::min(hi, std::max(a, b));
    }
    const double free = n.dot(0.5 * (c.tmin + c.tmax) - particular);
    const double expected = std::clamp(free, lo, hi);
    const CableVector tau = particular + expected * solver.null_basis().col(0);
    EXPECT_LT((tau - d.tension).cwiseAbs().maxCoeff(), 1e-6 * 31000) << "trial " << trial;
  }
  EXPECT_GE(checked, 50);
}

}  // namespace
}  // namespace cablecell::compute
