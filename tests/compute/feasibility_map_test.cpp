// SPDX-License-Identifier: GPL-3.0-or-later
// Maps of the feasible region: every point's worst case against a case-by-case solve through
// another path (solve_pose: required_wrench() and the one-call distribute_tensions()), against
// the evaluator's report, the ring cell's closed-form radius, constructed binding cables, and
// the same map for one and two threads.
#include "cablecell/compute/feasibility_map.hpp"

#include "cell_analysis.hpp"
#include "paper_cell.hpp"
#include "ring_cell.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace cablecell::compute {
namespace {

using testing::parameters;

// The smallest margin over every case, case by case, and the first case that has it.
struct BruteForce {
  double margin = std::numeric_limits<double>::infinity();
  int pose = -1;
  int motion = -1;
  int failures = 0;
};

BruteForce brute_force(const testing::CellAnalysis& s, const ParameterVector& r, model::CableModel model) {
  BruteForce b;
  const PerformanceCases& cases = s.evaluator.cases();
  for (std::size_t p = 0; p < cases.poses.size(); ++p) {
    for (std::size_t k = 0; k < cases.motions.size(); ++k) {
      const PoseTensions t = solve_pose(s.geometry, r, cases.poses[p], cases.motions[k], model);
      if (!t.distribution.feasible()) ++b.failures;
      if (t.distribution.margin < b.margin) {
        b.margin = t.distribution.margin;
        b.pose = static_cast<int>(p);
        b.motion = static_cast<int>(k);
      }
    }
  }
  return b;
}

const testing::CellAnalysis& paper() {
  static const testing::CellAnalysis s(testing::paper_cell());
  return s;
}

TEST(FeasibilityMap, PaperCellMarginsEqualACaseByCaseSolve) {
  const auto& s = paper();
  const MapAxis x{0, 2.6, 3.5, 4};  // r1
  const MapAxis y{3, 2.6, 3.5, 4};  // r4
  NullProgress progress;
  const FeasibilityMap map = feasibility_map(s.evaluator, parameters({0, 3.3, 3.3, 0}), x, y, {}, progress);
  ASSERT_EQ(map.points.size(), 16u);
  ASSERT_TRUE(map.complete);
  // Several points, from the feasible corner to the infeasible one.
  for (const auto& [i, j] : {std::pair{0, 0}, {1, 2}, {3, 3}, {3, 0}}) {
    const ParameterVector r = map.configuration(i, j);
    EXPECT_DOUBLE_EQ(r[0], x.value(i));
    EXPECT_DOUBLE_EQ(r[3], y.value(j));
    EXPECT_DOUBLE_EQ(r[1], 3.3);
    const WorstCase& w = map.at(i, j);
    const BruteForce b = brute_force(s, r, model::CableModel::Hefty);
    // The one-call path agrees with the solver to rounding (docs/method.md).
    EXPECT_NEAR(w.tension_margin, b.margin, 1e-6 * 31000) << "at (" << i << ", " << j << ")";
    EXPECT_EQ(w.tension_failures, static_cast<std::size_t>(b.failures));
    // The map's worst case has the brute-force margin too.
    const PoseTensions at = solve_pose(
        s.geometry, r, s.evaluator.cases().poses[static_cast<std::size_t>(w.tension_pose)],
        s.evaluator.cases().motions[static_cast<std::size_t>(w.tension_motion)], model::CableModel::Hefty);
    EXPECT_NEAR(at.distribution.margin, b.margin, 1e-6 * 31000);

    // The evaluator's report at the same r: margins bit for bit, the same answer.
    FeasibilityOptions options;
    const FeasibilityReport report = s.evaluator.evaluate(r, options);
    EXPECT_EQ(w.tension_margin, report.tension_margin);
    EXPECT_EQ(w.clearance, report.interference_margin);
    EXPECT_EQ(w.feasible(), report.feasible());
    EXPECT_EQ(w.tension_failures, report.tension_failures);
    EXPECT_EQ(w.interference_failures, report.interference_failures);
  }
  // Low corner feasible (inside the certified box of the paper cell), far corner not.
  EXPECT_TRUE(map.at(1, 1).feasible());
  EXPECT_GT(map.at(1, 1).tension_margin, 0.0);
}

// Past an infeasible case the map skips the least widening of cases that cannot miss their
// limits by more; on configurations all over the box the margins stay the full report's bits.
TEST(WorstCase, EqualsTheFullReportAllOverTheParameterBox) {
  const auto& s = paper();
  std::mt19937_64 random(2014);
  std::uniform_real_distribution<double> in_range(0.0, 8.0);
  int infeasible = 0;
  for (int k = 0; k < 24; ++k) {
    const ParameterVector r =
        parameters({in_range(random), in_range(random), in_range(random), in_range(random)});
    const WorstCase w = worst_case(s.evaluator, r, MapOptions{});
    const FeasibilityReport report = s.evaluator.evaluate(r, FeasibilityOptions{});
    EXPECT_EQ(w.tension_margin, report.tension_margin) << k;
    EXPECT_EQ(w.tension_failures, report.tension_failures) << k;
    EXPECT_EQ(w.clearance, report.interference_margin) << k;
    EXPECT_EQ(w.feasible(), report.feasible()) << k;
    // The named worst case has that margin when solved on its own.
    const PoseTensions at = solve_pose(
        s.geometry, r, s.evaluator.cases().poses[static_cast<std::size_t>(w.tension_pose)],
        s.evaluator.cases().motions[static_cast<std::size_t>(w.tension_motion)], model::CableModel::Hefty);
    EXPECT_NEAR(at.distribution.margin, w.tension_margin, 1e-6 * 31000) << k;
    infeasible += w.tension_margin < -1.0 ? 1 : 0;
  }
  EXPECT_GE(infeasible, 12);  // most of the box: the shortcut is exercised
}

TEST(FeasibilityMap, TheSameMapForOneAndTwoThreads) {
  const auto& s = paper();
  const MapAxis x{1, 2.5, 4.5, 5};  // r2
  const MapAxis y{2, 2.5, 4.5, 3};  // r3
  auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    NullProgress progress;
    return feasibility_map(s.evaluator, parameters({3, 0, 0, 3}), x, y, {}, progress);
  };
  const FeasibilityMap one = run(1);
  const FeasibilityMap two = run(2);
  ASSERT_EQ(one.points.size(), 15u);
  ASSERT_EQ(two.points.size(), 15u);
  int feasible = 0;
  for (std::size_t k = 0; k < one.points.size(); ++k) {
    const WorstCase& a = one.points[k];
    const WorstCase& b = two.points[k];
    EXPECT_EQ(a.tension_margin, b.tension_margin);
    EXPECT_EQ(a.clearance, b.clearance);
    EXPECT_EQ(a.tension_pose, b.tension_pose);
    EXPECT_EQ(a.tension_motion, b.tension_motion);
    EXPECT_EQ(a.cable, b.cable);
    EXPECT_EQ(a.upper, b.upper);
    EXPECT_EQ(a.binding, b.binding);
    EXPECT_EQ(a.clearance_pose, b.clearance_pose);
    EXPECT_EQ(a.closest.first, b.closest.first);
    EXPECT_EQ(a.closest.second, b.closest.second);
    EXPECT_EQ(a.tension_failures, b.tension_failures);
    feasible += a.feasible() ? 1 : 0;
  }
  // Both feasible and infeasible points, so the comparison covers both kinds of worst case.
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, 15);
}

// The ring cell is wrench-feasible exactly up to a radius in closed form (m g / (8 sin φ) = τ_max);
// beyond it the cables' upper limits bind.
TEST(FeasibilityProfile, RingCellChangesAtTheClosedFormRadius) {
  const testing::RingCellSpec spec;
  const testing::CellAnalysis s(testing::ring_cell(spec));
  const double limit = testing::ring_cell_radius_limit(spec);
  MapOptions options;
  options.cable_model = model::CableModel::Straight;
  NullProgress progress;
  const FeasibilityProfile profile = feasibility_profile(s.evaluator, parameters({limit}), parameters({2.0}),
                                                         -1.0, 1.0, 21, options, progress);
  ASSERT_EQ(profile.points.size(), 21u);
  EXPECT_DOUBLE_EQ(profile.direction[0], 1.0);
  for (std::size_t k = 0; k < profile.points.size(); ++k) {
    const double t = profile.t[k];
    const WorstCase& w = profile.points[k];
    if (t < -1e-9) {
      EXPECT_TRUE(w.feasible()) << "t = " << t;
      EXPECT_GT(w.tension_margin, 0.0);
    } else if (t > 1e-9) {
      EXPECT_FALSE(w.feasible()) << "t = " << t;
      EXPECT_LT(w.tension_margin, 0.0);
      EXPECT_EQ(w.binding, BindingKind::TensionUpper);
    }
  }
  // At the limit radius the static tensions are m g / (8 sin φ) = τ_max: margin zero (the centroid
  // of a one-point polygon).
  EXPECT_NEAR(profile.points[10].tension_margin, 0.0, 1e-6 * spec.tension_max);
}

// A cable with a limit of its own that nothing else can meet binds, on the side asked.
TEST(WorstCase, BindsTheCableWhoseLimitWasTightened) {
  for (const bool upper : {true, false}) {
    model::Cell cell = testing::paper_cell();
    model::CableType weak = cell.cable_types.front();
    weak.id = "tight";
    if (upper) {
      weak.tension_max = 1500;  // cable-3 cannot carry its share of the 2 t platform
    } else {
      weak.tension_min = 24000;  // cable-6 must pull harder than the others can balance
    }
    cell.cable_types.push_back(weak);
    const int cable = upper ? 2 : 5;
    cell.cables[static_cast<std::size_t>(cable)].type = "tight";
    const testing::CellAnalysis s(cell);
    const WorstCase w = worst_case(s.evaluator, parameters({3, 3.3, 3.3, 3}), MapOptions{});
    EXPECT_FALSE(w.feasible());
    EXPECT_LT(w.tension_margin, 0.0);
    EXPECT_EQ(w.binding, upper ? BindingKind::TensionUpper : BindingKind::TensionLower);
    EXPECT_EQ(w.cable, cable);
    EXPECT_EQ(w.upper, upper);
    EXPECT_NE(w.conflict_mask & (1U << static_cast<unsigned>(cable)), 0U);
    EXPECT_EQ(w.interference_failures, 0u);
  }
}

// With the platform at the height of the ring every chord is horizontal and W loses rank; a
// metre higher the cables pull it down and no tension holds it. The first is the worst case,
// whichever pose comes first, and every case counts as a failure.
TEST(WorstCase, ARankDeficientPoseIsWorseThanAnyMiss) {
  for (const double second : {1.0, -1.0}) {
    const testing::RingCellSpec spec;
    model::Cell cell = testing::ring_cell(spec);
    cell.performance.z = {std::min(spec.height, spec.height + second),
                          std::max(spec.height, spec.height + second), 2};
    const testing::CellAnalysis s(cell);
    ASSERT_EQ(s.evaluator.cases().poses.size(), 2u);
    MapOptions options;
    options.cable_model = model::CableModel::Straight;
    options.check_interference = false;
    const WorstCase w = worst_case(s.evaluator, parameters({3.0}), options);
    EXPECT_TRUE(std::isinf(w.tension_margin) && w.tension_margin < 0);
    EXPECT_EQ(w.binding, BindingKind::RankDeficient);
    ASSERT_GE(w.tension_pose, 0);
    EXPECT_EQ(s.evaluator.cases().poses[static_cast<std::size_t>(w.tension_pose)].position.z(), spec.height);
    FeasibilityOptions report_options;
    report_options.cable_model = model::CableModel::Straight;
    report_options.check_interference = false;
    const FeasibilityReport report = s.evaluator.evaluate(parameters({3.0}), report_options);
    EXPECT_EQ(w.tension_failures, report.tension_failures);
    EXPECT_EQ(w.feasible(), report.feasible());
    // The report lists the rank-deficient cases as failures but leaves them out of its margin.
    EXPECT_TRUE(std::isfinite(report.tension_margin));
  }
}

// At r = (8, 8, 8, 8) cables 1 and 5 cut the cube (docs/method.md, "Interference").
TEST(WorstCase, InterferenceBindsWhereACableCutsThePlatform) {
  const WorstCase w = worst_case(paper().evaluator, parameters({8, 8, 8, 8}), MapOptions{});
  EXPECT_EQ(w.binding, BindingKind::Interference);
  EXPECT_EQ(w.interference_failures, 47u);
  EXPECT_LT(w.clearance, 0.0);
  EXPECT_EQ(w.closest.kind, ContactKind::CablePlatform);
  EXPECT_TRUE(w.closest.first == 0 || w.closest.first == 4) << w.closest.first;
  EXPECT_EQ(w.closest.clearance, w.clearance);
  // Without the interference check the tension limit decides.
  MapOptions tension_only;
  tension_only.check_interference = false;
  const WorstCase t = worst_case(paper().evaluator, parameters({8, 8, 8, 8}), tension_only);
  EXPECT_NE(t.binding, BindingKind::Interference);
  EXPECT_EQ(t.interference_failures, 0u);
  EXPECT_TRUE(std::isinf(t.clearance));
  EXPECT_EQ(t.tension_margin, w.tension_margin);
}

TEST(FeasibilityMap, StopsWhenAskedAndSaysSo) {
  std::stop_source stop;
  stop.request_stop();
  NullProgress progress;
  const FeasibilityMap map = feasibility_map(paper().evaluator, parameters({3, 3, 3, 3}), MapAxis{0, 2, 4, 3},
                                             MapAxis{3, 2, 4, 3}, {}, progress, stop.get_token());
  EXPECT_FALSE(map.complete);
  ASSERT_EQ(map.points.size(), 9u);
  for (const WorstCase& w : map.points) {
    EXPECT_FALSE(w.evaluated);
    EXPECT_FALSE(w.feasible());
    EXPECT_EQ(w.binding, BindingKind::None);
  }
}

TEST(FeasibilityMap, RefusesBadAxesAndSizes) {
  NullProgress progress;
  const auto& e = paper().evaluator;
  const ParameterVector r = parameters({3, 3, 3, 3});
  EXPECT_THROW((void)feasibility_map(e, r, MapAxis{0, 2, 4, 3}, MapAxis{4, 2, 4, 3}, {}, progress),
               std::invalid_argument);
  EXPECT_THROW((void)feasibility_map(e, r, MapAxis{0, 2, 4, 3}, MapAxis{0, 2, 4, 3}, {}, progress),
               std::invalid_argument);
  EXPECT_THROW((void)feasibility_map(e, r, MapAxis{0, 2, 4, 1}, MapAxis{1, 2, 4, 3}, {}, progress),
               std::invalid_argument);
  EXPECT_THROW(
      (void)feasibility_map(e, parameters({3, 3}), MapAxis{0, 2, 4, 3}, MapAxis{1, 2, 4, 3}, {}, progress),
      std::invalid_argument);
  EXPECT_THROW((void)feasibility_profile(e, r, parameters({0, 0, 0, 0}), 0, 1, 3, {}, progress),
               std::invalid_argument);
  EXPECT_THROW((void)feasibility_profile(e, r, parameters({1, 0, 0, 0}), 1, 0, 3, {}, progress),
               std::invalid_argument);
}

TEST(MapAxis, EndsAreExactAndStepsEven) {
  const MapAxis a{0, 0.1, 0.7, 4};
  EXPECT_EQ(a.value(0), 0.1);
  EXPECT_EQ(a.value(3), 0.7);
  EXPECT_NEAR(a.value(1), 0.3, 1e-15);
  EXPECT_NEAR(a.value(2), 0.5, 1e-15);
}

TEST(LineSpanInBox, ClipsTheLineToTheBox) {
  const ParameterVector lo = parameters({0, 0, 0, 0});
  const ParameterVector hi = parameters({8, 8, 8, 8});
  // Along (1, 0, 0, 1)/√2 from (3, 3, 3, 5): r1 + r4 grow together, r4 reaches 8 after 3 m and
  // r1 reaches 0 after -3 m, in units of the parameters' own steps: t = ±3√2.
  const auto [a, b] = line_span_in_box(parameters({3, 3, 3, 5}), parameters({1, 0, 0, 1}), lo, hi);
  EXPECT_NEAR(a, -3 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b, 3 * std::sqrt(2.0), 1e-12);
  const auto [c, d] = line_span_in_box(parameters({9, 3, 3, 3}), parameters({0, 1, 0, 0}), lo, hi);
  EXPECT_GT(c, d);  // the line misses the box
}

}  // namespace
}  // namespace cablecell::compute
