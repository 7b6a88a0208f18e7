// SPDX-License-Identifier: GPL-3.0-or-later
// The offline optimum for a given trajectory: against brute-force grids of the energy and of the
// sum of tensions (computed sample by sample from solve_pose), every sample feasible at the
// answer, infeasible corners of the box handled as a constraint, and bad inputs named.
#include "cablecell/compute/trajectory_optimum.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/interference.hpp"
#include "paper_cell.hpp"
#include "turning_move.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cablecell::compute {
namespace {

class TrajectoryOptimumTest : public ::testing::Test {
 protected:
  TrajectoryOptimumTest() : cell_(testing::paper_cell()), geometry_(cell_) {}

  SampledTrajectory move() const { return testing::turning_move(cell_); }

  // The criterion by hand, sample by sample: Σ_s Σ_i τ_i |Δl_i| (or Σ_s Σ_i τ_i), +infinity when
  // a sample is infeasible.
  double by_hand(const SampledTrajectory& t, const ParameterVector& r, TrajectoryCriterion criterion) const {
    double sum = 0;
    CableVector previous;
    for (std::size_t s = 0; s < t.samples.size(); ++s) {
      const auto& x = t.samples[s];
      const auto solved =
          solve_pose(geometry_, r, x.platform_pose(), sample_motion(x), model::CableModel::Hefty);
      if (!solved.distribution.feasible()) return std::numeric_limits<double>::infinity();
      const CableVector& tau = solved.distribution.tension;
      if (criterion == TrajectoryCriterion::SumOfTensions) {
        sum += tau.sum();
      } else if (s > 0) {
        for (Eigen::Index i = 0; i < tau.size(); ++i)
          sum += tau[i] * std::abs(solved.chords.lengths[i] - previous[i]);
      }
      previous = solved.chords.lengths;
    }
    return sum;
  }

  // Brute force over an n-point grid per free parameter of [lower, upper]: the smallest value and
  // the largest, with where the smallest is.
  struct Brute {
    double best = std::numeric_limits<double>::infinity();
    ParameterVector best_r;
    int feasible = 0;
    std::vector<double> values;
  };
  Brute brute_force(const SampledTrajectory& t, const ParameterVector& lower, const ParameterVector& upper,
                    int n, TrajectoryCriterion criterion, Eigen::Index first = 0,
                    Eigen::Index second = 1) const {
    Brute b;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        ParameterVector r = lower;
        r[first] = lower[first] + (upper[first] - lower[first]) * i / (n - 1);
        r[second] = lower[second] + (upper[second] - lower[second]) * j / (n - 1);
        const double v = by_hand(t, r, criterion);
        b.values.push_back(v);
        if (!std::isfinite(v)) continue;
        ++b.feasible;
        if (v < b.best) {
          b.best = v;
          b.best_r = r;
        }
      }
    }
    return b;
  }

  static void expect_every_sample_feasible(const TrajectoryOptimum& o, std::size_t samples) {
    ASSERT_TRUE(o.energy.feasible) << o.energy.message;
    ASSERT_EQ(o.energy.samples.size(), samples);
    for (const auto& s : o.energy.samples) EXPECT_TRUE(s.feasible) << s.time;
    EXPECT_GE(o.tension_margin, 0);
  }

  model::Cell cell_;
  CellGeometry geometry_;
};

// r1, r2 free in [lower, upper], r3 and r4 fixed by the box: a 2-D problem a grid can check.
TEST_F(TrajectoryOptimumTest, EnergyIsAtMostEveryBruteForceGridPoint) {
  const auto t = move();
  const ParameterVector lower = (ParameterVector(4) << 3.0, 3.0, 4.0, 4.0).finished();
  const ParameterVector upper = (ParameterVector(4) << 5.0, 5.0, 4.0, 4.0).finished();
  TrajectoryOptimumOptions o;
  NullProgress progress;
  const TrajectoryOptimum opt = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(opt.ok) << opt.message;
  expect_every_sample_feasible(opt, t.samples.size());
  // The answer is inside the box and its value is the energy counted at it, to the bit.
  for (Eigen::Index k = 0; k < 4; ++k) {
    EXPECT_GE(opt.r[k], lower[k]);
    EXPECT_LE(opt.r[k], upper[k]);
  }
  EXPECT_EQ(opt.value, opt.energy.total);
  EXPECT_NEAR(opt.value, by_hand(t, opt.r, TrajectoryCriterion::Energy), 1e-9 * opt.value);
  EXPECT_EQ(opt.grid_size, 16);  // 4 x 4: the fixed parameters take one point each

  const Brute b = brute_force(t, lower, upper, 21, TrajectoryCriterion::Energy);
  ASSERT_EQ(b.feasible, 21 * 21);
  // Within 1e-9 relative of every grid point (rounding of sums over 181 samples), and the
  // grid's best within 0.5 % of the optimum (its 0.1 m spacing).
  for (const double v : b.values) EXPECT_LE(opt.value, v * (1 + 1e-9));
  EXPECT_LE(b.best, opt.value * 1.005);
  // The local solve and the derivative-free cross-check agree.
  EXPECT_NEAR(opt.cross_check_value, opt.value, 1e-3 * opt.value);
  EXPECT_NEAR(opt.local_value, opt.value, 1e-3 * opt.value);
}

TEST_F(TrajectoryOptimumTest, SumOfTensionsIsAtMostEveryBruteForceGridPoint) {
  const auto t = move();
  const ParameterVector lower = (ParameterVector(4) << 3.0, 3.0, 4.0, 4.0).finished();
  const ParameterVector upper = (ParameterVector(4) << 5.0, 5.0, 4.0, 4.0).finished();
  TrajectoryOptimumOptions o;
  o.criterion = TrajectoryCriterion::SumOfTensions;
  NullProgress progress;
  const TrajectoryOptimum opt = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(opt.ok) << opt.message;
  expect_every_sample_feasible(opt, t.samples.size());
  EXPECT_EQ(opt.value, opt.sum_of_tensions);
  EXPECT_NEAR(opt.value, by_hand(t, opt.r, TrajectoryCriterion::SumOfTensions), 1e-9 * opt.value);
  const Brute b = brute_force(t, lower, upper, 21, TrajectoryCriterion::SumOfTensions);
  for (const double v : b.values) EXPECT_LE(opt.value, v * (1 + 1e-9));
  EXPECT_LE(b.best, opt.value * 1.005);
  // The energy is still reported at the tensions' optimum, and is no lower than the energy optimum.
  o.criterion = TrajectoryCriterion::Energy;
  const TrajectoryOptimum energy = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(energy.ok) << energy.message;
  EXPECT_LE(energy.energy.total, opt.energy.total * (1 + 1e-9));
  EXPECT_LE(opt.sum_of_tensions, energy.sum_of_tensions * (1 + 1e-9));
}

TEST_F(TrajectoryOptimumTest, EveryEnergyModeBeatsItsGrid) {
  const auto t = move();
  const ParameterVector lower = (ParameterVector(4) << 3.0, 3.0, 4.0, 4.0).finished();
  const ParameterVector upper = (ParameterVector(4) << 5.0, 5.0, 4.0, 4.0).finished();
  NullProgress progress;
  for (const EnergyMode mode : {EnergyMode::Motoring, EnergyMode::Regenerative}) {
    TrajectoryOptimumOptions o;
    o.mode = mode;
    const TrajectoryOptimum opt = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
    ASSERT_TRUE(opt.ok) << opt.message;
    EXPECT_EQ(opt.energy.mode, mode);
    EXPECT_EQ(opt.value, opt.energy.total);
    for (int i = 0; i <= 8; ++i) {
      for (int j = 0; j <= 8; ++j) {
        ParameterVector r = lower;
        r[0] = 3.0 + 0.25 * i;
        r[1] = 3.0 + 0.25 * j;
        const auto e = energy_at_fixed_configuration(geometry_, t, r, model::CableModel::Hefty, mode);
        ASSERT_TRUE(e.feasible);
        EXPECT_LE(opt.value, e.total + 1e-9 * std::abs(e.total)) << to_string(mode) << " " << i << " " << j;
      }
    }
  }
}

// With r3 = r4 = 8 m the move's first pose cannot be balanced once r1 passes about 7 m, and the
// energy keeps falling towards r1 = 8 m: the optimum lies on the feasibility constraint, at most
// every feasible point of a brute-force grid and with every sample feasible.
TEST_F(TrajectoryOptimumTest, InfeasiblePartsOfTheBoxAreAConstraint) {
  const auto t = move();
  const ParameterVector lower = (ParameterVector(4) << 4.0, 4.0, 8.0, 8.0).finished();
  const ParameterVector upper = (ParameterVector(4) << 8.0, 8.0, 8.0, 8.0).finished();
  TrajectoryOptimumOptions o;
  NullProgress progress;
  const TrajectoryOptimum opt = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(opt.ok) << opt.message;
  expect_every_sample_feasible(opt, t.samples.size());
  EXPECT_LT(opt.grid_feasible, opt.grid_size);  // some of the grid is infeasible
  const Brute b = brute_force(t, lower, upper, 21, TrajectoryCriterion::Energy);
  ASSERT_GT(b.feasible, 0);
  ASSERT_LT(b.feasible, 21 * 21);
  for (const double v : b.values) EXPECT_LE(opt.value, v * (1 + 1e-9));
  EXPECT_LE(b.best, opt.value * 1.01);
  // Here the optimum is inside: the energy rises again towards r1 = 4 m, and more steeply into the
  // infeasible corner.
  EXPECT_GT(opt.r[0], 4.2);
  EXPECT_LT(opt.r[0], 7.0);
}

// Every 10th sample of the paper trajectory with r1 = r4 = 4 m: the energy falls as r3 grows
// until a sample's tensions can no longer be met (near r3 = 4.6 m), so the optimum sits on the
// feasibility constraint.
TEST_F(TrajectoryOptimumTest, TheOptimumCanSitOnTheFeasibilityConstraint) {
  const auto full = *sample_trajectory(cell_.trajectories.front()).value;
  SampledTrajectory t;
  for (std::size_t s = 0; s < full.samples.size(); s += 10) t.samples.push_back(full.samples[s]);
  const ParameterVector lower = (ParameterVector(4) << 4.0, 3.0, 3.0, 4.0).finished();
  const ParameterVector upper = (ParameterVector(4) << 4.0, 6.0, 6.0, 4.0).finished();
  TrajectoryOptimumOptions o;
  NullProgress progress;
  const TrajectoryOptimum opt = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(opt.ok) << opt.message;
  expect_every_sample_feasible(opt, t.samples.size());
  const Brute b = brute_force(t, lower, upper, 21, TrajectoryCriterion::Energy, 1, 2);
  ASSERT_GT(b.feasible, 0);
  ASSERT_LT(b.feasible, 21 * 21);
  for (const double v : b.values) EXPECT_LE(opt.value, v * (1 + 1e-9));
  EXPECT_LE(b.best, opt.value * 1.005);
  // Within a few newtons of a limit, and 1 cm further along r3 a sample is infeasible.
  EXPECT_LT(opt.tension_margin, 20.0);
  ParameterVector beyond = opt.r;
  beyond[2] += 0.01;
  EXPECT_FALSE(std::isfinite(by_hand(t, beyond, TrajectoryCriterion::Energy)));

  // Asking for 200 N of margin moves the optimum back inside, at a higher energy.
  o.tension_margin = 200;
  const TrajectoryOptimum inside = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(inside.ok) << inside.message;
  EXPECT_GE(inside.tension_margin, 200.0);
  EXPECT_LT(inside.tension_margin, 210.0);
  EXPECT_LT(inside.r[2], opt.r[2] - 0.05);
  EXPECT_GT(inside.value, opt.value);
}

TEST_F(TrajectoryOptimumTest, ASeedIsNeverBeaten) {
  const auto t = move();
  const ParameterVector lower = ParameterVector::Constant(4, 3.0);
  const ParameterVector upper = ParameterVector::Constant(4, 5.0);
  TrajectoryOptimumOptions o;
  o.grid_points = 2;
  o.starts = 0;
  o.cross_check = false;
  const ParameterVector seed = (ParameterVector(4) << 4.2, 3.7, 4.9, 3.1).finished();
  o.seeds = {seed};
  NullProgress progress;
  const TrajectoryOptimum opt = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(opt.ok) << opt.message;
  EXPECT_EQ(opt.grid_size, 16);
  const double at_seed =
      energy_at_fixed_configuration(geometry_, t, seed, model::CableModel::Hefty, EnergyMode::Absolute).total;
  EXPECT_LE(opt.value, at_seed);
  EXPECT_LE(opt.value, opt.grid_best_value);
  EXPECT_EQ(opt.evaluations, 17);  // the grid and the seed, nothing else
}

TEST_F(TrajectoryOptimumTest, NoFeasibleConfigurationSaysWhichSample) {
  const auto t = move();
  // r1 = r4 = 7.5..8 m with r3 = 8 m: no tensions balance the move's first pose.
  const ParameterVector lower = (ParameterVector(4) << 7.5, 0.0, 8.0, 8.0).finished();
  const ParameterVector upper = (ParameterVector(4) << 8.0, 8.0, 8.0, 8.0).finished();
  TrajectoryOptimumOptions o;
  NullProgress progress;
  const TrajectoryOptimum opt = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  EXPECT_FALSE(opt.ok);
  EXPECT_EQ(opt.grid_feasible, 0);
  EXPECT_NE(opt.message.find("no configuration in the box"), std::string::npos) << opt.message;
  EXPECT_NE(opt.message.find("is infeasible"), std::string::npos) << opt.message;
  EXPECT_NE(opt.message.find("sample "), std::string::npos) << opt.message;
}

TEST_F(TrajectoryOptimumTest, BadInputsNameTheFieldAndValue) {
  const auto t = move();
  const ParameterVector lower = ParameterVector::Constant(4, 3.0);
  ParameterVector upper = ParameterVector::Constant(4, 5.0);
  TrajectoryOptimumOptions o;
  NullProgress progress;
  auto message = [&](const SampledTrajectory& trajectory, const ParameterVector& lo,
                     const ParameterVector& hi, const TrajectoryOptimumOptions& options) {
    try {
      (void)optimise_for_trajectory(geometry_, trajectory, lo, hi, options, progress);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  upper[2] = 2.5;
  const std::string empty = message(t, lower, upper, o);
  EXPECT_NE(empty.find("the box is empty"), std::string::npos) << empty;
  EXPECT_NE(empty.find("parameter r3"), std::string::npos) << empty;
  EXPECT_NE(empty.find("2.5"), std::string::npos) << empty;
  upper[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(t, lower, upper, o).find("not finite: parameter r3"), std::string::npos);
  EXPECT_NE(message(t, lower, ParameterVector::Constant(3, 5.0), o).find("for the cell's 4 parameters"),
            std::string::npos);
  EXPECT_NE(message(SampledTrajectory{}, lower, ParameterVector::Constant(4, 5.0), o).find("no samples"),
            std::string::npos);
  TrajectoryOptimumOptions bad = o;
  bad.grid_points = 1;
  EXPECT_NE(message(t, lower, ParameterVector::Constant(4, 5.0), bad).find("grid_points = 1"),
            std::string::npos);
  bad = o;
  bad.max_evaluations = 0;
  EXPECT_NE(message(t, lower, ParameterVector::Constant(4, 5.0), bad).find("max_evaluations = 0"),
            std::string::npos);
  bad = o;
  bad.tension_margin = -1;
  EXPECT_NE(message(t, lower, ParameterVector::Constant(4, 5.0), bad).find("tension_margin = -1"),
            std::string::npos);
  bad = o;
  bad.seeds = {ParameterVector::Constant(2, 4.0)};
  EXPECT_NE(message(t, lower, ParameterVector::Constant(4, 5.0), bad).find("seeds[0]"), std::string::npos);
}

TEST_F(TrajectoryOptimumTest, ACancelledSearchSaysSo) {
  const auto t = move();
  std::stop_source source;
  source.request_stop();
  NullProgress progress;
  const TrajectoryOptimum opt =
      optimise_for_trajectory(geometry_, t, ParameterVector::Constant(4, 3.0),
                              ParameterVector::Constant(4, 5.0), {}, progress, source.get_token());
  EXPECT_FALSE(opt.ok);
  EXPECT_TRUE(opt.cancelled);
  EXPECT_EQ(opt.message, "cancelled");
}

// The certified box is interference-free at the performance set's grid poses only; the answer
// must be at every sample. A small obstacle placed on one cable of the unconstrained optimum, half
// way along the move, makes that optimum interfere: the answer is then another configuration,
// clear of the obstacle at every sample by the closed-form segment-box distance.
TEST_F(TrajectoryOptimumTest, TheAnswerIsInterferenceFreeAtEverySample) {
  const auto t = move();
  const ParameterVector lower = (ParameterVector(4) << 3.0, 3.0, 4.0, 4.0).finished();
  const ParameterVector upper = (ParameterVector(4) << 5.0, 5.0, 4.0, 4.0).finished();
  NullProgress progress;
  TrajectoryOptimumOptions o;
  const TrajectoryOptimum free_run = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
  ASSERT_TRUE(free_run.ok) << free_run.message;
  EXPECT_FALSE(free_run.interference_checked);

  // Without obstacles the paper cell's answer stays where it was, now checked.
  {
    const InterferenceChecker checker(cell_, geometry_);
    o.interference = &checker;
    const TrajectoryOptimum checked = optimise_for_trajectory(geometry_, t, lower, upper, o, progress);
    ASSERT_TRUE(checked.ok) << checked.message;
    EXPECT_TRUE(checked.interference_checked);
    EXPECT_EQ(checked.interference_rejected, 0);
    EXPECT_EQ(checked.r, free_run.r);
    EXPECT_GT(checked.interference_margin, 0.0);
  }

  // A 4 cm cube on cable 0, three quarters of the way up from its anchor, at the middle sample.
  const auto& middle = t.samples[t.samples.size() / 2];
  const CableChords at_optimum = cable_chords(geometry_, free_run.r, middle.platform_pose());
  const Vec3 centre =
      at_optimum.anchors.col(0) + 0.75 * (at_optimum.exit_points.col(0) - at_optimum.anchors.col(0));
  const Vec3 half(0.02, 0.02, 0.02);
  model::Cell blocked = cell_;
  blocked.building.obstacles.push_back({"block", "Block", model::BoxShape{centre, 2 * half, Vec3::Zero()}});
  const CellGeometry geometry(blocked);
  const InterferenceChecker checker(blocked, geometry);
  o.interference = &checker;
  const TrajectoryOptimum opt = optimise_for_trajectory(geometry, t, lower, upper, o, progress);
  ASSERT_TRUE(opt.ok) << opt.message;
  EXPECT_TRUE(opt.interference_checked);
  EXPECT_GE(opt.interference_rejected, 1);
  EXPECT_NE(opt.r, free_run.r);
  EXPECT_GE(opt.value, free_run.value * (1 - 1e-12));
  expect_every_sample_feasible(opt, t.samples.size());
  const double radius = 0.5 * blocked.cable_types.front().diameter;
  double least = std::numeric_limits<double>::infinity();
  for (const auto& sample : t.samples) {
    const CableChords c = cable_chords(geometry, opt.r, sample.platform_pose());
    for (Eigen::Index i = 0; i < c.anchors.cols(); ++i)
      least = std::min(least, segment_box_distance(c.anchors.col(i), c.exit_points.col(i), centre, half,
                                                   Mat3::Identity()) -
                                  radius);
  }
  EXPECT_GT(least, 0.0);
  EXPECT_GE(opt.interference_margin, 0.0);
  EXPECT_LE(opt.interference_margin, least + 1e-9);
}

TEST(TrajectoryCriterionNames, BothWays) {
  TrajectoryCriterion c = TrajectoryCriterion::Energy;
  EXPECT_TRUE(trajectory_criterion_from_string("tensions", c));
  EXPECT_EQ(c, TrajectoryCriterion::SumOfTensions);
  EXPECT_STREQ(to_string(c), "tensions");
  EXPECT_TRUE(trajectory_criterion_from_string("energy", c));
  EXPECT_EQ(c, TrajectoryCriterion::Energy);
  EXPECT_FALSE(trajectory_criterion_from_string("Energy", c));
}

}  // namespace
}  // namespace cablecell::compute
