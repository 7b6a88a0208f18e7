// SPDX-License-Identifier: GPL-3.0-or-later
// A trajectory is reported at its first sample outside the performance set, outside the
// building, or into an obstacle; the paper's own trajectory passes.
#include "cablecell/compute/trajectory_check.hpp"
#include "cablecell/compute/rotation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

namespace cablecell::compute {
namespace {

using cablecell::testing::deg;

SampledTrajectory sampled(const model::Cell& cell) {
  auto s = sample_trajectory(cell.trajectories.front());
  EXPECT_TRUE(s.ok());
  return std::move(*s.value);
}

struct Checked {
  SampledTrajectory trajectory;
  TrajectoryCheck check;
};

Checked check_with_platform(const model::Cell& cell) {
  const CellGeometry geometry(cell);
  const InterferenceChecker platform(cell, geometry);
  Checked out{sampled(cell), {}};
  out.check = check_trajectory(cell, out.trajectory, &platform);
  return out;
}

TEST(TrajectoryCheck, PaperTrajectoryStaysInsideEverything) {
  const Checked c = check_with_platform(cablecell::testing::paper_cell());
  EXPECT_TRUE(c.check.ok()) << c.check.message;
  EXPECT_EQ(c.check.first_bad_sample, -1);
  EXPECT_TRUE(c.check.message.empty());
}

TEST(TrajectoryCheck, FirstSamplePastThePositionBox) {
  model::Cell cell = cablecell::testing::paper_cell();
  cell.trajectories.front().via_points.back()[0] = 4.5;  // x max of the performance set is 4
  const SampledTrajectory t = sampled(cell);
  int expected = -1;
  for (std::size_t s = 0; s < t.samples.size() && expected < 0; ++s) {
    if (t.samples[s].pose[0] > 4.0 + 1e-9) expected = static_cast<int>(s);
  }
  ASSERT_GT(expected, 0);
  const TrajectoryCheck check = check_trajectory(cell, t, nullptr);
  EXPECT_EQ(check.fault, TrajectoryFault::OutsidePerformanceSet);
  EXPECT_EQ(check.first_bad_sample, expected);
  EXPECT_DOUBLE_EQ(check.time, t.samples[static_cast<std::size_t>(expected)].time);
  EXPECT_NE(check.message.find("sample " + std::to_string(expected)), std::string::npos) << check.message;
  EXPECT_NE(check.message.find("/performance/x"), std::string::npos) << check.message;
  EXPECT_NE(check.message.find("outside [-4 m, 4 m]"), std::string::npos) << check.message;
}

TEST(TrajectoryCheck, AnglesAreNamedInDegrees) {
  model::Cell cell = cablecell::testing::paper_cell();
  cell.trajectories.front().via_points[2][5] = deg(80);  // θz max is 70°
  const SampledTrajectory t = sampled(cell);
  const TrajectoryCheck check = check_trajectory(cell, t, nullptr);
  ASSERT_EQ(check.fault, TrajectoryFault::OutsidePerformanceSet);
  const double theta_z = t.samples[static_cast<std::size_t>(check.first_bad_sample)].pose[5];
  EXPECT_GT(theta_z, deg(70));
  EXPECT_LE(t.samples[static_cast<std::size_t>(check.first_bad_sample) - 1].pose[5], deg(70) + 1e-9);
  EXPECT_NE(check.message.find("θz"), std::string::npos) << check.message;
  EXPECT_NE(check.message.find("outside [0°, 70°]"), std::string::npos) << check.message;
  EXPECT_NE(check.message.find("/performance/theta_z"), std::string::npos) << check.message;
}

TEST(TrajectoryCheck, ObstacleOnThePathStopsAtTheFirstContact) {
  model::Cell cell = cablecell::testing::paper_cell();
  // Segment X1 -> X2 passes through its midpoint; the platform box spans z to z + 2 above it.
  const Vec6& x1 = cell.trajectories.front().via_points[0];
  const Vec6& x2 = cell.trajectories.front().via_points[1];
  const Vec3 middle = 0.5 * (x1.head<3>() + x2.head<3>()) + Vec3(0, 0, 1);
  cell.building.obstacles.push_back(
      model::Obstacle{"crate", "crate", model::BoxShape{middle, Vec3::Constant(0.2), Vec3::Zero()}});
  const Checked c = check_with_platform(cell);
  ASSERT_EQ(c.check.fault, TrajectoryFault::HitsObstacle) << c.check.message;
  const auto bad = static_cast<std::size_t>(c.check.first_bad_sample);
  ASSERT_GT(bad, 0U);
  EXPECT_NE(c.check.message.find("'crate'"), std::string::npos) << c.check.message;
  const CellGeometry geometry(cell);
  const InterferenceChecker platform(cell, geometry);
  EXPECT_FALSE(platform.check_platform(c.trajectory.samples[bad].platform_pose()).free());
  EXPECT_TRUE(platform.check_platform(c.trajectory.samples[bad - 1].platform_pose()).free());
  // Independently: the rotated 2 m platform box and the 0.2 m crate first touch at that sample.
  auto gap = [&](std::size_t s) {
    const TrajectorySample& sample = c.trajectory.samples[s];
    const Mat3 r = rotation_matrix(sample.pose.tail<3>());
    return box_box_distance(sample.pose.head<3>() + r * Vec3(0, 0, 1), Vec3::Ones(), r, middle,
                            Vec3::Constant(0.1), Mat3::Identity());
  };
  EXPECT_EQ(gap(bad), 0.0);
  EXPECT_GT(gap(bad - 1), 0.0);
}

TEST(TrajectoryCheck, PlatformThroughTheRoofIsOutsideTheBuilding) {
  model::Cell cell = cablecell::testing::paper_cell();
  // The platform top is z + 2; X3 is at z = 2.5, so a roof at 4.2 m is crossed on the way up.
  cell.building.size.z() = 4.2 - cell.building.min_corner.z();
  const Checked c = check_with_platform(cell);
  ASSERT_EQ(c.check.fault, TrajectoryFault::OutsideBuilding) << c.check.message;
  const auto bad = static_cast<std::size_t>(c.check.first_bad_sample);
  ASSERT_GT(bad, 0U);
  EXPECT_GT(c.trajectory.samples[bad].pose[2], 2.0);
  EXPECT_NE(c.check.message.find("outside the building"), std::string::npos) << c.check.message;
}

}  // namespace
}  // namespace cablecell::compute
