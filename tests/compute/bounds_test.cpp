// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/offline.hpp"

#include "cell_analysis.hpp"
#include "paper_cell.hpp"
#include "ring_cell.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace cablecell::compute {
namespace {

BoundsOptions straight_options() {
  BoundsOptions o;
  o.cable_model = model::CableModel::Straight;
  o.step = 0.5;
  o.tolerance = 1e-4;
  return o;
}

TEST(Bounds, RingCellUpperBoundFollowsTheTensionLimit) {
  const testing::RingCellSpec spec;
  testing::CellAnalysis s(testing::ring_cell(spec));
  const double limit = testing::ring_cell_radius_limit(spec);
  ASSERT_GT(limit, spec.radius_min + 1.0);
  ASSERT_LT(limit, spec.radius_max - 1.0);

  // The closed form itself: just inside feasible, just outside not.
  ParameterVector inside(1), outside(1);
  inside << limit - 1e-3;
  outside << limit + 1e-3;
  EXPECT_TRUE(s.evaluator.feasible(inside, model::CableModel::Straight));
  EXPECT_FALSE(s.evaluator.feasible(outside, model::CableModel::Straight));

  NullProgress progress;
  const BoundsResult b = find_bounds(s.evaluator, straight_options(), progress);
  ASSERT_EQ(b.status, BoundsStatus::Certified);
  EXPECT_FALSE(b.shrunk);
  EXPECT_NEAR(b.lower[0], spec.radius_min, 1e-12);  // the parameter's own limit
  EXPECT_LE(b.upper[0], limit);                     // the bound is on the feasible side
  EXPECT_GT(b.upper[0], limit - 2e-4);              // within the tolerance
  EXPECT_GT(b.evaluations, 5);
}

TEST(Bounds, RingCellWithoutAnyFeasiblePointSaysSo) {
  testing::RingCellSpec spec;
  spec.tension_max = 1000.0;  // 8 τ_max < m g: the load cannot be held at any radius
  testing::CellAnalysis s(testing::ring_cell(spec));
  NullProgress progress;
  const BoundsResult b = find_bounds(s.evaluator, straight_options(), progress);
  EXPECT_EQ(b.status, BoundsStatus::NoFeasiblePoint);
  EXPECT_FALSE(b.certified());
  ASSERT_FALSE(b.notes.empty());
}

TEST(Bounds, CancellationReturnsPromptly) {
  testing::CellAnalysis s(testing::paper_cell());
  std::stop_source source;
  source.request_stop();
  NullProgress progress;
  const BoundsResult b = find_bounds(s.evaluator, BoundsOptions{}, progress, source.get_token());
  EXPECT_EQ(b.status, BoundsStatus::Cancelled);
  // Promptly: in work done, not in seconds (a loaded machine stretches seconds). A stop asked
  // before the start costs at most the check of the start configuration.
  EXPECT_LE(b.evaluations, 1);
  EXPECT_EQ(b.certification_points, 0);
}

// Sinks are called from worker threads (ThreadSanitizer caught plain counters here): atomics, and
// the highest fraction rather than the last, which threads may report out of order.
class CountingProgress final : public ProgressSink {
 public:
  void progress(double fraction) override {
    ++calls;
    double seen = highest.load();
    while (fraction > seen && !highest.compare_exchange_weak(seen, fraction)) {
    }
  }
  void stage(std::string_view) override { ++stages; }
  std::atomic<int> calls{0}, stages{0};
  std::atomic<double> highest{0.0};
};

TEST(Bounds, PaperCellBoxIsCertifiedAndTheOfflineOptimumLiesOnItsUpperBounds) {
  testing::CellAnalysis s(testing::paper_cell());
  CountingProgress progress;
  BoundsOptions options;  // hefty cables, dr = 0.1 m as in the paper
  const BoundsResult b = find_bounds(s.evaluator, options, progress);
  ASSERT_EQ(b.status, BoundsStatus::Certified) << (b.notes.empty() ? "" : b.notes.back());
  EXPECT_GE(progress.stages.load(), 4);
  EXPECT_DOUBLE_EQ(progress.highest.load(), 1.0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_GE(b.lower[k], 0.0);
    EXPECT_LE(b.upper[k], 8.0);
    EXPECT_GT(b.upper[k] - b.lower[k], 0.1) << "parameter " << k;
  }
  // Every corner of the certified box is feasible on the full 9216 cases.
  for (unsigned corner = 0; corner < 16; ++corner) {
    ParameterVector r = b.lower;
    for (int k = 0; k < 4; ++k) {
      if ((corner >> k) & 1U) r[k] = b.upper[k];
    }
    EXPECT_TRUE(s.evaluator.feasible(r, model::CableModel::Hefty)) << "corner " << corner;
  }
  // The paper's observation for suspended cells (eq. 20): r_opt = r_max.
  OfflineOptions offline_options;
  const OfflineResult offline = optimise_offline(s.geometry, boundary_poses(s.cell.performance), b.lower,
                                                 b.upper, offline_options, progress);
  ASSERT_TRUE(offline.ok) << offline.message;
  EXPECT_TRUE(offline.on_upper_bounds) << "distance " << offline.distance_to_upper;
  EXPECT_EQ(offline.poses.size(), 144u);
  for (std::size_t k = 0; k < offline.poses.size(); ++k) {
    EXPECT_LE(offline.f_star[k], offline.f_opt[k] * (1 + 1e-9)) << "pose " << k;
  }
  EXPECT_LE(offline.criterion, offline.cross_check_criterion * (1 + 1e-9) + 1e-12);
  // The sum of tensions at r_min is larger than at r_opt (why offline reconfiguration pays).
  double at_min = 0;
  for (const auto& pose : offline.poses)
    at_min += sum_of_tensions(s.geometry, b.lower, pose, model::CableModel::Hefty);
  EXPECT_GT(at_min, offline.f_sum_opt);
}

}  // namespace
}  // namespace cablecell::compute
