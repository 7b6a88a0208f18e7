// SPDX-License-Identifier: GPL-3.0-or-later
// Energy along a trajectory (paper eq. 18-19): the three counting modes by hand, and the winch
// work of a rest-to-rest vertical lift against the closed form m g h.
#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cablecell::compute {
namespace {

CableVector vec(std::initializer_list<double> values) {
  CableVector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v[i++] = x;
  return v;
}

TEST(SampleEnergy, ModesByHand) {
  const CableVector tension = vec({100, 200, 300, 400});
  const CableVector change = vec({-0.01, 0.02, 0.0, -0.005});
  // Absolute: 100·0.01 + 200·0.02 + 0 + 400·0.005 = 1 + 4 + 2 = 7 J.
  EXPECT_DOUBLE_EQ(sample_energy(tension, change, EnergyMode::Absolute), 7.0);
  // Motoring: only the shortening cables 1 and 4: 1 + 2 = 3 J.
  EXPECT_DOUBLE_EQ(sample_energy(tension, change, EnergyMode::Motoring), 3.0);
  // Regenerative (signed): 1 - 4 + 0 + 2 = -1 J (paying out cable 2 gives 4 J back).
  EXPECT_DOUBLE_EQ(sample_energy(tension, change, EnergyMode::Regenerative), -1.0);
  EXPECT_STREQ(to_string(EnergyMode::Motoring), "motoring");
}

TEST(SampleEnergy, MotionOfASample) {
  TrajectorySample s;
  s.acceleration << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  s.angular_velocity = Vec3(1, 2, 3);
  s.angular_acceleration = Vec3(4, 5, 6);
  const Motion m = sample_motion(s);
  EXPECT_EQ(m.acceleration, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(m.angular_velocity, Vec3(1, 2, 3));
  EXPECT_EQ(m.angular_acceleration, Vec3(4, 5, 6));
  EXPECT_EQ(m.external_wrench, Vec6::Zero());
}

// A rest-to-rest vertical lift by h in time T: z(t) = z0 + h (t/T - sin(2πt/T)/(2π)), whose
// velocity and acceleration vanish at both ends.
SampledTrajectory vertical_lift(const Vec3& start, double h, double duration, double dt) {
  SampledTrajectory t;
  const auto n = static_cast<int>(std::lround(duration / dt));
  const double w = 2 * std::numbers::pi / duration;
  for (int k = 0; k <= n; ++k) {
    const double time = duration * k / n;
    TrajectorySample s;
    s.time = time;
    s.pose.head<3>() = start;
    s.pose[2] += h * (time / duration - std::sin(w * time) / (2 * std::numbers::pi));
    s.velocity[2] = h / duration * (1 - std::cos(w * time));
    s.acceleration[2] = h / duration * w * std::sin(w * time);
    t.samples.push_back(s);
  }
  t.via_times = {0.0, duration};
  return t;
}

// The paper cell's exit points sit at r = 4 m (mid-travel), the platform under the middle.
ParameterVector mid_configuration() { return ParameterVector::Constant(4, 4.0); }

// With massless straight cables and fixed exit points, the cables' power on the platform is
// -Σ τ_i dl_i/dt = (W τ)·(v, ω) = m (a + g e_z)·v, so over a rest-to-rest lift the winches do
// exactly m g h, whatever the tension distribution (internal forces in ker W do no work). The
// discrete sum Σ τ(s)Δl(s) converges to it at first order in dt (relative error 1.1e-4 at
// dt = 4 ms, 2.8e-5 at 1 ms).
TEST(EnergyAtFixedConfiguration, VerticalLiftDoesMghWithStraightCables) {
  const model::Cell cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  const double h = 1.5, mass = cell.platform.mass;
  const double mgh = mass * model::kGravity * h;  // 29 430 J
  const Vec3 start(0.0, -1.0, 0.5);

  double previous_error = 0;
  for (const double dt : {0.004, 0.001}) {
    const auto lift = vertical_lift(start, h, 8.0, dt);
    const auto regen = energy_at_fixed_configuration(
        geometry, lift, mid_configuration(), model::CableModel::Straight, EnergyMode::Regenerative, "lift");
    ASSERT_TRUE(regen.feasible) << regen.message;
    EXPECT_EQ(regen.first_infeasible, -1);
    EXPECT_EQ(regen.samples.size(), lift.samples.size());
    EXPECT_EQ(regen.label, "lift");
    const double error = std::abs(regen.total - mgh) / mgh;
    EXPECT_LT(error, 0.04 * dt) << "dt " << dt << ": " << regen.total << " J vs m g h = " << mgh << " J";
    if (previous_error > 0) {
      EXPECT_LT(error, previous_error);  // converges as dt shrinks
    }
    previous_error = error;

    // Every cable shortens while the platform rises under the exit points, so all three modes agree.
    const auto absolute = energy_at_fixed_configuration(geometry, lift, mid_configuration(),
                                                        model::CableModel::Straight, EnergyMode::Absolute);
    const auto motoring = energy_at_fixed_configuration(geometry, lift, mid_configuration(),
                                                        model::CableModel::Straight, EnergyMode::Motoring);
    EXPECT_NEAR(absolute.total, regen.total, 1e-9 * mgh);
    EXPECT_NEAR(motoring.total, regen.total, 1e-9 * mgh);
    for (std::size_t s = 1; s < regen.samples.size(); ++s) {
      EXPECT_TRUE(((regen.samples[s].length - regen.samples[s - 1].length).array() <= 0).all())
          << "sample " << s;
    }
  }

  // Lowering it back: the regenerative count gives m g h back, the absolute count pays it again.
  auto lower = vertical_lift(start, h, 8.0, 0.002);
  for (auto& s : lower.samples) {
    s.pose[2] = 2 * start.z() + h - s.pose[2];
    s.velocity[2] = -s.velocity[2];
    s.acceleration[2] = -s.acceleration[2];
  }
  const auto regen = energy_at_fixed_configuration(geometry, lower, mid_configuration(),
                                                   model::CableModel::Straight, EnergyMode::Regenerative);
  const auto absolute = energy_at_fixed_configuration(geometry, lower, mid_configuration(),
                                                      model::CableModel::Straight, EnergyMode::Absolute);
  const auto motoring = energy_at_fixed_configuration(geometry, lower, mid_configuration(),
                                                      model::CableModel::Straight, EnergyMode::Motoring);
  EXPECT_NEAR(regen.total, -mgh, 2e-4 * mgh);
  EXPECT_NEAR(absolute.total, mgh, 2e-4 * mgh);
  EXPECT_DOUBLE_EQ(motoring.total, 0.0);
}

// The tensions and lengths reported are those of solve_pose at each sample.
TEST(EnergyAtFixedConfiguration, SamplesMatchSolvePose) {
  const model::Cell cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  const auto lift = vertical_lift(Vec3(0.5, -1.0, 0.5), 1.0, 4.0, 0.01);
  const auto e = energy_at_fixed_configuration(geometry, lift, mid_configuration(), model::CableModel::Hefty,
                                               EnergyMode::Absolute);
  ASSERT_TRUE(e.feasible) << e.message;
  double total = 0;
  for (const std::size_t s : {std::size_t{0}, std::size_t{150}, lift.samples.size() - 1}) {
    const auto& sample = lift.samples[s];
    const auto solved = solve_pose(geometry, mid_configuration(), sample.platform_pose(),
                                   sample_motion(sample), model::CableModel::Hefty);
    EXPECT_TRUE(solved.distribution.feasible());
    EXPECT_TRUE(e.samples[s].tension.isApprox(solved.distribution.tension, 1e-12));
    EXPECT_TRUE(e.samples[s].length.isApprox(solved.chords.lengths, 1e-12));
  }
  EXPECT_DOUBLE_EQ(e.samples[0].energy, 0.0);
  for (std::size_t s = 1; s < e.samples.size(); ++s) {
    const CableVector change = e.samples[s].length - e.samples[s - 1].length;
    EXPECT_DOUBLE_EQ(e.samples[s].energy, sample_energy(e.samples[s].tension, change, EnergyMode::Absolute));
    total += e.samples[s].energy;
  }
  EXPECT_DOUBLE_EQ(e.total, total);
  // Hefty cables: the winches lift the cables' own weight too, so the work exceeds m g h.
  EXPECT_GT(e.total, cell.platform.mass * model::kGravity * 1.0);
}

// A sample the cables cannot hold (a downward acceleration beyond g needs pushing cables) stops
// the count there and is reported.
TEST(EnergyAtFixedConfiguration, StopsAtTheFirstInfeasibleSample) {
  const model::Cell cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  auto lift = vertical_lift(Vec3(0.0, -1.0, 0.5), 1.0, 2.0, 0.01);
  lift.samples[37].acceleration[2] = -2.0 * model::kGravity;
  const auto e = energy_at_fixed_configuration(geometry, lift, mid_configuration(), model::CableModel::Hefty,
                                               EnergyMode::Absolute, "r_mid");
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.first_infeasible, 37);
  ASSERT_EQ(e.samples.size(), 38U);
  EXPECT_FALSE(e.samples.back().feasible);
  EXPECT_NE(e.message.find("sample 37"), std::string::npos) << e.message;
  double total = 0;
  for (std::size_t s = 0; s < 37; ++s) {
    EXPECT_TRUE(e.samples[s].feasible);
    total += e.samples[s].energy;
  }
  EXPECT_DOUBLE_EQ(e.total, total);
  EXPECT_GT(e.total, 0.0);
}

}  // namespace
}  // namespace cablecell::compute
