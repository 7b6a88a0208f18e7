// SPDX-License-Identifier: GPL-3.0-or-later
// Online reconfiguration (paper IV.D.2, eq. 13-16): steps within Δr, inside B_r, never worse
// than staying put, every sample feasible, deterministic; infeasible trajectories reported.
#include "cablecell/compute/online.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/interference.hpp"
#include "paper_cell.hpp"
#include "turning_move.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace cablecell::compute {
namespace {

class Online : public ::testing::Test {
 protected:
  Online() : cell_(testing::paper_cell()), geometry_(cell_) {}

  SampledTrajectory move() const { return testing::turning_move(cell_); }

  OnlineOptions options() const {
    OnlineOptions o;
    o.cable_model = model::CableModel::Hefty;
    o.lower = ParameterVector::Constant(4, 3.0);
    o.upper = ParameterVector::Constant(4, 5.0);
    return o;
  }

  // E_on(s) at r for the platform at sample s, lengths changing from `previous_length`.
  double energy_at(const ParameterVector& r, const TrajectorySample& s, const CableVector& previous_length,
                   const OnlineOptions& o, bool* feasible) const {
    const auto solved = solve_pose(geometry_, r, s.platform_pose(), sample_motion(s), o.cable_model);
    *feasible = solved.distribution.feasible();
    return sample_energy(solved.distribution.tension, solved.chords.lengths - previous_length, o.mode);
  }

  model::Cell cell_;
  CellGeometry geometry_;
};

TEST_F(Online, StepsStayInTheStepBoxAndBoundsAndNeverLoseToStayingPut) {
  const auto trajectory = move();
  const OnlineOptions o = options();
  const ParameterVector start = ParameterVector::Constant(4, 4.0);
  NullProgress progress;
  const auto result = reconfigure_online(geometry_, trajectory, start, o, progress);
  ASSERT_TRUE(result.energy.feasible) << result.energy.message;
  ASSERT_EQ(result.energy.samples.size(), trajectory.samples.size());
  EXPECT_EQ(result.energy.label, "online");
  EXPECT_EQ(result.energy.samples.front().r, start);

  double total = 0, moved = 0;
  for (std::size_t s = 1; s < trajectory.samples.size(); ++s) {
    const auto& now = result.energy.samples[s];
    const auto& before = result.energy.samples[s - 1];
    ASSERT_TRUE(now.feasible) << "sample " << s;
    EXPECT_LE((now.r - before.r).cwiseAbs().maxCoeff(), o.step + 1e-12) << "sample " << s;
    EXPECT_TRUE(((now.r - o.lower).array() >= -1e-12).all() && ((o.upper - now.r).array() >= -1e-12).all());
    moved = std::max(moved, (now.r - start).cwiseAbs().maxCoeff());

    bool feasible_here = false, stay_feasible = false;
    const double e_here = energy_at(now.r, trajectory.samples[s], before.length, o, &feasible_here);
    const double e_stay = energy_at(before.r, trajectory.samples[s], before.length, o, &stay_feasible);
    EXPECT_TRUE(feasible_here);
    EXPECT_NEAR(now.energy, e_here, 1e-9 * (1 + std::abs(e_here)));
    if (stay_feasible) {
      EXPECT_LE(now.energy, e_stay + 1e-12) << "sample " << s;
    }
    total += now.energy;
  }
  EXPECT_NEAR(result.energy.total, total, 1e-9 * total);
  EXPECT_GT(moved, 10 * o.step) << "the optimiser should move the exit points along the way";
  EXPECT_GT(result.median_sample_seconds, 0.0);
  EXPECT_GE(result.max_sample_seconds, result.median_sample_seconds);
  EXPECT_FALSE(result.cancelled);

  // Online is greedy per sample; on this move it still beats staying at the start configuration.
  const auto fixed = energy_at_fixed_configuration(geometry_, trajectory, start, o.cable_model, o.mode);
  ASSERT_TRUE(fixed.feasible);
  EXPECT_LT(result.energy.total, fixed.total);
}

TEST_F(Online, Deterministic) {
  const auto trajectory = move();
  NullProgress progress;
  const ParameterVector start = ParameterVector::Constant(4, 4.0);
  const auto a = reconfigure_online(geometry_, trajectory, start, options(), progress);
  const auto b = reconfigure_online(geometry_, trajectory, start, options(), progress);
  ASSERT_EQ(a.energy.samples.size(), b.energy.samples.size());
  for (std::size_t s = 0; s < a.energy.samples.size(); ++s)
    EXPECT_EQ(a.energy.samples[s].r, b.energy.samples[s].r);
  EXPECT_EQ(a.energy.total, b.energy.total);
}

// Started in a corner of B_r, the step box is clipped by the bounds and r never leaves them.
TEST_F(Online, StartOnTheBoundsStaysInside) {
  const auto trajectory = move();
  OnlineOptions o = options();
  ParameterVector start(4);
  start << 3.0, 5.0, 5.0, 3.0;
  NullProgress progress;
  const auto result = reconfigure_online(geometry_, trajectory, start, o, progress);
  ASSERT_TRUE(result.energy.feasible) << result.energy.message;
  for (const auto& s : result.energy.samples) {
    EXPECT_TRUE(((s.r - o.lower).array() >= 0).all() && ((o.upper - s.r).array() >= 0).all()) << s.time;
  }
}

// With more iterations one sample's step reaches the minimum of E_on over the step box, found
// independently by a grid; with the default 3 it is never worse than staying put.
TEST_F(Online, OneSampleAgainstAGridOverTheStepBox) {
  auto trajectory = move();
  const std::size_t s = 300;  // accelerating phase
  SampledTrajectory two;
  two.samples = {trajectory.samples[s - 1], trajectory.samples[s]};
  ParameterVector start(4);
  start << 4.0, 4.2, 3.9, 4.1;
  OnlineOptions o = options();
  NullProgress progress;

  const auto before = solve_pose(geometry_, start, two.samples[0].platform_pose(),
                                 sample_motion(two.samples[0]), o.cable_model);
  double grid_min = std::numeric_limits<double>::infinity();
  const int n = 6;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        for (int l = 0; l <= n; ++l) {
          ParameterVector r = start;
          const int idx[4] = {i, j, k, l};
          for (int q = 0; q < 4; ++q) r[q] += o.step * (2.0 * idx[q] / n - 1.0);
          bool feasible = false;
          const double e = energy_at(r, two.samples[1], before.chords.lengths, o, &feasible);
          if (feasible) grid_min = std::min(grid_min, e);
        }
  bool stay_feasible = false;
  const double stay = energy_at(start, two.samples[1], before.chords.lengths, o, &stay_feasible);
  ASSERT_TRUE(stay_feasible);
  ASSERT_LT(grid_min, 0.5 * stay) << "moving the exit points must pay on this sample";

  const auto three = reconfigure_online(geometry_, two, start, o, progress);
  ASSERT_TRUE(three.energy.feasible);
  EXPECT_LE(three.energy.samples[1].energy, stay);

  o.iterations = 40;
  const auto many = reconfigure_online(geometry_, two, start, o, progress);
  ASSERT_TRUE(many.energy.feasible);
  EXPECT_LE(many.energy.samples[1].energy, grid_min + 0.02 * (stay - grid_min));

  // dτ/dr recomputed at every evaluation (the exact gradient) lands on the same minimum.
  o.tension_jacobian_each_evaluation = true;
  const auto exact = reconfigure_online(geometry_, two, start, o, progress);
  EXPECT_NEAR(exact.energy.samples[1].energy, many.energy.samples[1].energy, 0.02 * (stay - grid_min));
}

TEST_F(Online, InterferenceFreeWhenAChecker) {
  const auto trajectory = move();
  const InterferenceChecker checker(cell_, geometry_);
  OnlineOptions o = options();
  o.interference = &checker;
  NullProgress progress;
  const auto result =
      reconfigure_online(geometry_, trajectory, ParameterVector::Constant(4, 4.0), o, progress);
  ASSERT_TRUE(result.energy.feasible) << result.energy.message;
  for (std::size_t s = 0; s < result.energy.samples.size(); s += 25) {
    const auto& x = result.energy.samples[s];
    const auto chords = cable_chords(geometry_, x.r, trajectory.samples[s].platform_pose());
    EXPECT_TRUE(checker.check(chords, trajectory.samples[s].platform_pose()).free()) << "sample " << s;
  }
}

// A sample the cables cannot hold anywhere in the step box stops the run there.
TEST_F(Online, ReportsTheFirstInfeasibleSample) {
  auto trajectory = move();
  trajectory.samples[120].acceleration[2] = -2.0 * model::kGravity;
  NullProgress progress;
  const auto result =
      reconfigure_online(geometry_, trajectory, ParameterVector::Constant(4, 4.0), options(), progress);
  EXPECT_FALSE(result.energy.feasible);
  EXPECT_EQ(result.energy.first_infeasible, 120);
  ASSERT_EQ(result.energy.samples.size(), 121U);
  EXPECT_FALSE(result.energy.samples.back().feasible);
  EXPECT_NE(result.energy.message.find("sample 120"), std::string::npos) << result.energy.message;
  for (std::size_t s = 0; s < 120; ++s) EXPECT_TRUE(result.energy.samples[s].feasible);
}

TEST_F(Online, StopTokenCancels) {
  const auto trajectory = move();
  std::stop_source source;
  source.request_stop();
  NullProgress progress;
  const auto result = reconfigure_online(geometry_, trajectory, ParameterVector::Constant(4, 4.0), options(),
                                         progress, source.get_token());
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.energy.samples.size(), 1U);
}

TEST_F(Online, BadInputNamesTheValue) {
  const auto trajectory = move();
  NullProgress progress;
  OnlineOptions o = options();
  try {
    (void)reconfigure_online(geometry_, trajectory, ParameterVector::Constant(4, 6.0), o, progress);
    FAIL() << "a start outside B_r must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("r1: start 6"), std::string::npos) << e.what();
  }
  o.step = 0;
  EXPECT_THROW(
      (void)reconfigure_online(geometry_, trajectory, ParameterVector::Constant(4, 4.0), o, progress),
      std::invalid_argument);
  EXPECT_EQ(online_max_evaluations(3), 7);
}

}  // namespace
}  // namespace cablecell::compute
