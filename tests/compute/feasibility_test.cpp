// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/feasibility.hpp"

#include "cablecell/compute/dynamics.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/wrench_matrix.hpp"

#include "cell_analysis.hpp"
#include "paper_cell.hpp"
#include "ring_cell.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <algorithm>
#include <cmath>
#include <limits>

namespace cablecell::compute {
namespace {

TEST(PerformanceSet, PaperCellHas9216CasesAnd144BoundaryPoses) {
  const auto cell = testing::paper_cell();
  const PerformanceCases cases = discretise(cell.performance);
  EXPECT_EQ(cases.poses.size(), 144u);
  EXPECT_EQ(cases.motions.size(), 64u);
  EXPECT_EQ(cases.case_count(), 9216u);
  EXPECT_EQ(cell.performance_case_count(), 9216u);
  // Every position of the 3 x 3 x 2 grid touches the top or bottom face: all are boundary poses.
  EXPECT_EQ(boundary_poses(cell.performance).size(), 144u);
  // The motions are the corners of the acceleration boxes.
  for (const Motion& m : cases.motions) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(std::abs(m.acceleration[i]), 0.7);
      EXPECT_DOUBLE_EQ(std::abs(m.angular_acceleration[i]), 0.7);
    }
  }
}

TEST(PerformanceSet, BoundaryPosesSkipInteriorPositions) {
  auto cell = testing::paper_cell();
  cell.performance.z = {0, 2.5, 3};  // adds the interior position (0, -1, 1.25)
  EXPECT_EQ(discretise(cell.performance).poses.size(), 27u * 8u);
  EXPECT_EQ(boundary_poses(cell.performance).size(), 26u * 8u);
}

TEST(Feasibility, RingCellTensionFailureNamesTheCasesAndMargins) {
  const testing::RingCellSpec spec;
  testing::CellAnalysis s(testing::ring_cell(spec));
  const double limit = testing::ring_cell_radius_limit(spec);
  FeasibilityOptions options;
  options.cable_model = model::CableModel::Straight;
  const FeasibilityReport ok = s.evaluator.evaluate(testing::parameters({limit - 0.5}), options);
  EXPECT_TRUE(ok.feasible());
  EXPECT_EQ(ok.case_count, 1u);
  EXPECT_GT(ok.tension_margin, 0.0);
  EXPECT_GT(ok.interference_margin, 0.0);

  const FeasibilityReport bad = s.evaluator.evaluate(testing::parameters({limit + 0.5}), options);
  EXPECT_FALSE(bad.feasible());
  EXPECT_EQ(bad.tension_failures, 1u);
  ASSERT_EQ(bad.failures.size(), 1u);
  EXPECT_EQ(bad.failures[0].kind, FailureKind::Tension);
  EXPECT_EQ(bad.failures[0].pose, 0);
  EXPECT_LT(bad.tension_margin, 0.0);
}

TEST(Feasibility, PaperCellWithBasesThreeMetresInIsFeasibleOnAll9216Cases) {
  testing::CellAnalysis s(testing::paper_cell());
  const FeasibilityReport report =
      s.evaluator.evaluate(testing::parameters({3, 3, 3, 3}), FeasibilityOptions{});
  EXPECT_EQ(report.case_count, 9216u);
  EXPECT_TRUE(report.feasible()) << report.tension_failures << " tension failures, "
                                 << report.interference_failures << " interfering poses";
  EXPECT_GT(report.tension_margin, 0.0);
  EXPECT_TRUE(s.evaluator.feasible(testing::parameters({3, 3, 3, 3}), model::CableModel::Hefty));
}

TEST(Feasibility, PaperCellWithBasesPushedTogetherFailsAndTheReportIsThreadCountIndependent) {
  testing::CellAnalysis s(testing::paper_cell());
  // All bases 7.5 m inwards: the exit-point span no longer covers the workspace.
  const ParameterVector r = testing::parameters({7.5, 7.5, 7.5, 7.5});
  FeasibilityReport one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = s.evaluator.evaluate(r, FeasibilityOptions{});
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = s.evaluator.evaluate(r, FeasibilityOptions{});
  }
  ASSERT_FALSE(one.feasible());
  EXPECT_GT(one.tension_failures + one.interference_failures, 0u);
  EXPECT_EQ(one.tension_failures, two.tension_failures);
  EXPECT_EQ(one.interference_failures, two.interference_failures);
  EXPECT_EQ(one.tension_margin, two.tension_margin);
  ASSERT_EQ(one.failures.size(), two.failures.size());
  for (std::size_t i = 0; i < one.failures.size(); ++i) {
    EXPECT_EQ(one.failures[i].pose, two.failures[i].pose);
    EXPECT_EQ(one.failures[i].motion, two.failures[i].motion);
    EXPECT_EQ(one.failures[i].cables, two.failures[i].cables);
  }
  // The yes/no query agrees and stops early.
  EXPECT_FALSE(s.evaluator.feasible(r, model::CableModel::Hefty));
  FeasibilityOptions first;
  first.first_failure_only = true;
  const FeasibilityReport quick = s.evaluator.evaluate(r, first);
  EXPECT_FALSE(quick.feasible());
  EXPECT_FALSE(quick.complete);
}

// list_worst keeps the same counts and lists, of each kind, the failures with the least margin or
// clearance: the same as sorting the full list (every failure listed in pose order).
TEST(Feasibility, ListWorstGivesTheLeastMarginsOfTheFullList) {
  testing::CellAnalysis s(testing::paper_cell());
  const ParameterVector r = testing::parameters({7.5, 7.5, 7.5, 7.5});
  FeasibilityOptions everything;
  everything.max_listed = std::numeric_limits<std::size_t>::max();
  const FeasibilityReport full = s.evaluator.evaluate(r, everything);
  std::vector<double> margins, clearances;
  for (const FailingCase& f : full.failures)
    (f.kind == FailureKind::Interference ? clearances : margins).push_back(f.margin);
  ASSERT_EQ(margins.size(), full.tension_failures);
  ASSERT_GT(margins.size(), 5u);
  ASSERT_GT(clearances.size(), 5u);
  std::sort(margins.begin(), margins.end());
  std::sort(clearances.begin(), clearances.end());

  FeasibilityOptions worst;
  worst.list_worst = true;
  worst.max_listed = 5;
  const FeasibilityReport five = s.evaluator.evaluate(r, worst);
  EXPECT_EQ(five.tension_failures, full.tension_failures);
  EXPECT_EQ(five.interference_failures, full.interference_failures);
  EXPECT_EQ(five.interference_contacts, clearances.size());
  EXPECT_EQ(full.interference_contacts, clearances.size());
  EXPECT_EQ(five.tension_margin, full.tension_margin);
  ASSERT_EQ(five.failures.size(), 10u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NE(five.failures[k].kind, FailureKind::Interference) << k;
    EXPECT_EQ(five.failures[k].margin, margins[k]) << k;
    EXPECT_EQ(five.failures[5 + k].kind, FailureKind::Interference) << k;
    EXPECT_EQ(five.failures[5 + k].margin, clearances[k]) << k;
  }
  EXPECT_EQ(five.failures.front().margin, full.tension_margin);
}

// The report's shortcuts (the pose's part of the required wrench hoisted, summarise() instead
// of solve(), the walk warm-started from the pose's previous polygons, the pose's wrenches
// summarised together four per vector) give the same bits as the plain calls on every case,
// feasible or not.
TEST(Feasibility, ReportShortcutsMatchRequiredWrenchAndSolveBitForBit) {
  testing::CellAnalysis s(testing::paper_cell());
  const auto& cases = s.evaluator.cases();
  int infeasible = 0, compared = 0;
  std::uint64_t hits = 0, misses = 0, repairs = 0, batch_hits = 0, batch_misses = 0;
  for (const double v : {3.0, 7.5, 9.0}) {
    const ParameterVector r = testing::parameters({v, v, v, v});
    for (const Pose& pose : cases.poses) {
      const CableChords chords = cable_chords(s.geometry, r, pose);
      const Mat3 rotation = rotation_matrix(pose.angles);
      const CableLoading loading = cable_loading(s.geometry, chords, model::CableModel::Hefty);
      const detail::PoseWrench pose_wrench(s.geometry.platform(), rotation);
      TensionSolver solver;
      solver.factor(wrench_matrix(chords));
      PolygonHint summary_hint, solve_hint;
      std::vector<Vec6> wrenches;
      std::vector<TensionSummary> expected_summaries;
      std::vector<TensionDistribution> distributions_one_by_one;
      for (const Motion& motion : cases.motions) {
        const Vec6 expected = required_wrench(s.geometry.platform(), rotation, motion);
        const Vec6 hoisted = pose_wrench(motion);
        for (int i = 0; i < 6; ++i) ASSERT_EQ(hoisted[i], expected[i]) << i;
        const Vec6 f = expected - loading.weight_wrench;
        const TensionDistribution d = solver.solve(f, loading.chord_min, loading.chord_max);
        const TensionSummary summary = solver.summarise(f, loading.chord_min, loading.chord_max);
        ASSERT_EQ(summary.status, d.status);
        ASSERT_EQ(summary.conflict_mask, d.conflict_mask);
        ASSERT_EQ(summary.margin, d.margin);
        const TensionSummary warm = solver.summarise(f, loading.chord_min, loading.chord_max, &summary_hint);
        ASSERT_EQ(warm.status, d.status);
        ASSERT_EQ(warm.conflict_mask, d.conflict_mask);
        ASSERT_EQ(warm.margin, d.margin);
        const TensionDistribution e = solver.solve(f, loading.chord_min, loading.chord_max, &solve_hint);
        ASSERT_EQ(e.status, d.status);
        ASSERT_EQ(e.margin, d.margin);
        ASSERT_EQ(e.binding_mask, d.binding_mask);
        ASSERT_EQ(e.vertex_count, d.vertex_count);
        for (int i = 0; i < 8; ++i) ASSERT_EQ(e.tension[i], d.tension[i]) << i;
        infeasible += d.feasible() ? 0 : 1;
        ++compared;
        wrenches.push_back(f);
        expected_summaries.push_back(summary);
        distributions_one_by_one.push_back(d);
      }
      // The pose's wrenches together, four at a time in vector lanes.
      std::vector<TensionSummary> batch(wrenches.size());
      PolygonHint batch_hint;
      solver.summarise(wrenches, loading.chord_min, loading.chord_max, batch, &batch_hint);
      for (std::size_t k = 0; k < wrenches.size(); ++k) {
        ASSERT_EQ(batch[k].status, expected_summaries[k].status) << k;
        ASSERT_EQ(batch[k].conflict_mask, expected_summaries[k].conflict_mask) << k;
        ASSERT_EQ(batch[k].margin, expected_summaries[k].margin) << k;
      }
      // Places holding another answer, as a caller's reused buffer does: every field is rewritten
      // (the vertices past vertex_count are no part of the answer).
      TensionDistribution stale;
      stale.status = TensionStatus::RankDeficient;
      stale.tension = CableVector::Constant(10, std::nan(""));
      stale.vertices.fill(Vec2::Constant(std::nan("")));
      stale.vertex_count = kMaxPolygonVertices;
      stale.area = stale.margin = std::nan("");
      stale.binding_mask = stale.conflict_mask = ~0U;
      std::vector<TensionDistribution> distributions(wrenches.size(), stale);
      solver.solve(wrenches, loading.chord_min, loading.chord_max, distributions);
      for (std::size_t k = 0; k < wrenches.size(); ++k) {
        const TensionDistribution& e = distributions[k];
        const TensionDistribution& d = distributions_one_by_one[k];
        ASSERT_EQ(e.status, d.status) << k;
        ASSERT_EQ(e.margin, d.margin) << k;
        ASSERT_EQ(e.conflict_mask, d.conflict_mask) << k;
        ASSERT_EQ(e.binding_mask, d.binding_mask) << k;
        ASSERT_EQ(e.area, d.area) << k;
        ASSERT_EQ(e.vertex_count, d.vertex_count) << k;
        ASSERT_TRUE(std::ranges::equal(e.polygon(), d.polygon())) << k;
        ASSERT_EQ(e.tension.size(), d.tension.size()) << k;
        for (int i = 0; i < 8; ++i) ASSERT_EQ(e.tension[i], d.tension[i]) << k << " " << i;
      }
      if (v == 3.0) {
        batch_hits += batch_hint.hits();
        batch_misses += batch_hint.misses();
      }
      if (v == 3.0) {  // every case feasible there
        hits += summary_hint.hits();
        misses += summary_hint.misses();
        repairs += summary_hint.repairs();
      }
    }
  }
  EXPECT_EQ(compared, 3 * 9216);
  // The warm start decides most feasible cases: the walk runs only for polygons not seen lately.
  EXPECT_GT(hits, 9 * 9216 / 10) << hits;
  // Most misses are decided by the shorter walk from the pose's most recent cycle (453 of 597); a
  // pose's first wrench, with an empty hint, always needs the whole walk.
  EXPECT_GT(repairs, misses / 2) << repairs << " of " << misses;
  EXPECT_LE(repairs, misses - cases.poses.size());
  EXPECT_GT(infeasible, 0);  // the fall-backs to solve() were exercised too
  // Four at a time, the remembered polygons decide as many (8632 hits and 584 misses here).
  EXPECT_GT(batch_hits, 9 * 9216 / 10) << batch_hits;
  EXPECT_LT(batch_misses, misses + 100) << batch_misses << " against " << misses;
}

TEST(Feasibility, SolvePoseBalancesTheRequiredWrench) {
  const auto cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  const Pose pose{Vec3(1, -1, 1), Vec3(0, -0.05, 0.4)};
  Motion motion;
  motion.acceleration = Vec3(0.3, -0.2, 0.5);
  const PoseTensions t =
      solve_pose(geometry, testing::parameters({5, 5, 5, 5}), pose, motion, model::CableModel::Straight);
  ASSERT_TRUE(t.distribution.feasible());
  for (int i = 0; i < 8; ++i) {
    EXPECT_GE(t.distribution.tension[i], 100.0 - 1e-6);
    EXPECT_LE(t.distribution.tension[i], 31000.0 + 1e-6);
  }
}

}  // namespace
}  // namespace cablecell::compute
