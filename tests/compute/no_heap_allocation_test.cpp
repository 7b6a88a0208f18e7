// SPDX-License-Identifier: GPL-3.0-or-later
// The tension distribution's hot paths allocate nothing: this executable replaces the global
// operator new and counts the calls made while a path runs. One executable of its own, so the
// replacement touches no other test.
#include "allocation_counter.hpp"
#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/dynamics.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/tension_distribution.hpp"
#include "cablecell/compute/wrench_matrix.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include <cstdlib>
#include <new>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

using cablecell::testing::allocations_in;

TEST(NoHeapAllocation, CountingSeesAnAllocation) {
  // The counter works: a vector that grows allocates.
  const long n = allocations_in([] {
    std::vector<double> v(100, 1.0);
    EXPECT_EQ(v.size(), 100u);
  });
  EXPECT_GE(n, 1);
}

TEST(NoHeapAllocation, TensionDistributionPathsOnThePaperCell) {
  const CellGeometry geometry(cablecell::testing::paper_cell());
  const CablePoints exits = geometry.exit_points(ParameterVector::Constant(4, 4.0));
  const CableVector tmin = geometry.tension_min(), tmax = geometry.tension_max();
  int feasible = 0, infeasible = 0;
  for (const double x : {-4.0, 0.0, 4.0}) {
    for (const double z : {0.0, 2.5}) {
      Pose pose;
      pose.position = Vec3(x, -5, z);
      pose.angles = Vec3(0, cablecell::testing::deg(-5), cablecell::testing::deg(70));
      const CableChords chords = cable_chords(exits, geometry.anchors(), pose);
      const Mat3 rotation = rotation_matrix(pose.angles);
      TensionSolver solver;
      PolygonHint hint;
      std::array<Vec6, 64> wrenches;
      for (int k = 0; k < 64; ++k) {
        Motion motion;
        for (int a = 0; a < 3; ++a) {
          motion.acceleration[a] = (k >> a) & 1 ? 2.5 : -2.5;  // strong enough for a few infeasible cases
          motion.angular_acceleration[a] = (k >> (a + 3)) & 1 ? 0.7 : -0.7;
        }
        const Vec6 f = required_wrench(geometry.platform(), rotation, motion);
        wrenches[static_cast<std::size_t>(k)] = f;
        bool is_feasible = false;
        const long n = allocations_in([&] {
          const WrenchMatrix w = wrench_matrix(chords);
          const TensionDistribution one = distribute_tensions(w, f, tmin, tmax);
          ASSERT_TRUE(solver.factor(w));
          const TensionDistribution cold = solver.solve(f, tmin, tmax);
          const TensionDistribution warm = solver.solve(f, tmin, tmax, &hint);
          const TensionSummary summary = solver.summarise(f, tmin, tmax, &hint);
          is_feasible = solver.feasible(f, tmin, tmax);
          EXPECT_EQ(one.status, cold.status);
          EXPECT_EQ(warm.status, cold.status);
          EXPECT_EQ(summary.status, cold.status);
        });
        EXPECT_EQ(n, 0) << "pose x " << x << " z " << z << " case " << k;
        (is_feasible ? feasible : infeasible) += 1;
      }
      // The pose's 64 wrenches together, four per vector (with and without a hint).
      std::array<TensionSummary, 64> together, alone;
      std::vector<TensionDistribution> whole(64);  // allocated here, outside the count
      PolygonHint batch_hint;
      const long n = allocations_in([&] {
        solver.summarise(wrenches, tmin, tmax, together, &batch_hint);
        solver.summarise(wrenches, tmin, tmax, alone);
        solver.solve(wrenches, tmin, tmax, whole);
      });
      EXPECT_EQ(n, 0) << "pose x " << x << " z " << z << " batch";
      for (std::size_t k = 0; k < wrenches.size(); ++k) {
        EXPECT_EQ(together[k].status, solver.summarise(wrenches[k], tmin, tmax).status) << k;
        EXPECT_EQ(alone[k].margin, together[k].margin) << k;
        EXPECT_EQ(whole[k].margin, together[k].margin) << k;
      }
      EXPECT_GT(batch_hint.hits(), 16U);  // the lanes ran (29 of 64 at least here: many cases are infeasible)
    }
  }
  // Both the plain path and the least-violation bisection were covered.
  EXPECT_GT(feasible, 0);
  EXPECT_GT(infeasible, 0);
}

// The cable models at one pose: the hefty loading that feeds the distribution, and the catenary
// warm-started from the previous pose's solutions (the trajectory path).
TEST(NoHeapAllocation, CableModelsAtAPose) {
  const CellGeometry geometry(cablecell::testing::paper_cell());
  const CablePoints exits = geometry.exit_points(ParameterVector::Constant(4, 4.0));
  std::array<CatenarySolution, kMaxCables> solutions{};
  Pose pose;
  pose.position = Vec3(1.0, -1.5, 1.2);
  const CableChords first = cable_chords(exits, geometry.anchors(), pose);
  const CableVector tension =
      distribute_tensions(wrench_matrix(first),
                          required_wrench(geometry.platform(), Mat3::Identity(), Motion{}),
                          geometry.tension_min(), geometry.tension_max())
          .tension;
  (void)cable_state(geometry, first, tension, CableModel::Catenary, &solutions);
  pose.position.x() += 0.005;
  const CableChords next = cable_chords(exits, geometry.anchors(), pose);
  double catenary_tension = 0;
  const long n = allocations_in([&] {
    const CableLoading loading = cable_loading(geometry, next, CableModel::Hefty);
    const CableState state = cable_state(geometry, next, tension, CableModel::Catenary, &solutions);
    catenary_tension = state.tension_exit[0] + loading.chord_max[0];
  });
  EXPECT_EQ(n, 0);
  EXPECT_GT(catenary_tension, 0);
}

}  // namespace
