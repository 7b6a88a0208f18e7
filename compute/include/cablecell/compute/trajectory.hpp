// Trajectories through via points with the smoothed trapezoidal velocity profile
// (Khalil & Dombre): one scalar profile per segment drives all six coordinates, so they start
// and end together; the slowest coordinate sets the segment time.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"

#include <vector>

namespace cablecell::compute {

struct TrajectorySample {
  double time = 0;
  int segment = 0;
  Vec6 pose = Vec6::Zero();          // x, y, z (m), θx, θy, θz (rad)
  Vec6 velocity = Vec6::Zero();      // d/dt of pose
  Vec6 acceleration = Vec6::Zero();  // d²/dt² of pose
  Vec3 angular_velocity = Vec3::Zero();      // ω = E(θ) θ̇, world frame
  Vec3 angular_acceleration = Vec3::Zero();  // α = E θ̈ + Ė θ̇
  [[nodiscard]] Pose platform_pose() const { return {pose.head<3>(), pose.tail<3>()}; }
};

struct SampledTrajectory {
  std::vector<TrajectorySample> samples;  // every sample_time, the last one at the final via point
  std::vector<double> via_times;          // time at which each via point is reached
  [[nodiscard]] double duration() const { return via_times.empty() ? 0.0 : via_times.back(); }
};

// Problems (pointer relative to the trajectory, e.g. "/via_points/2") when the limits or the via
// points cannot make a trajectory.
model::Loaded<SampledTrajectory> sample_trajectory(const model::Trajectory& trajectory);

}  // namespace cablecell::compute
