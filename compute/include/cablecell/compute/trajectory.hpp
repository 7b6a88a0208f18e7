// SPDX-License-Identifier: GPL-3.0-or-later
// Trajectories through via points with the smoothed trapezoidal velocity profile
// (Khalil & Dombre): one scalar profile per segment drives all six coordinates, so they start
// and end together; the slowest coordinate sets the segment time.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"

#include <cstddef>
#include <vector>

namespace cablecell::compute {

struct TrajectorySample {
  double time = 0;
  int segment = 0;
  Vec6 pose = Vec6::Zero();                  // x, y, z (m), θx, θy, θz (rad)
  Vec6 velocity = Vec6::Zero();              // d/dt of pose
  Vec6 acceleration = Vec6::Zero();          // d²/dt² of pose
  Vec3 angular_velocity = Vec3::Zero();      // ω = E(θ) θ̇, world frame
  Vec3 angular_acceleration = Vec3::Zero();  // α = E θ̈ + Ė θ̇
  [[nodiscard]] Pose platform_pose() const { return {pose.head<3>(), pose.tail<3>()}; }
};

struct SampledTrajectory {
  std::vector<TrajectorySample> samples;  // every sample_time, the last one at the final via point
  std::vector<double> via_times;          // time at which each via point is reached
  [[nodiscard]] double duration() const { return via_times.empty() ? 0.0 : via_times.back(); }
};

// One segment q(t) = q_k + s(t - start_time)·(q_{k+1} - q_k). The unsmoothed profile s₀ is a
// trapezoid in ṡ (acceleration s̈ = ±rate_acceleration for acceleration_time, cruise at
// peak_rate), or a triangle when the segment is too short to reach the cruise rate; the smoothed
// s is the moving average of s₀ over smoothing_time, so duration = base_duration + smoothing_time.
// A segment between identical via points has duration 0.
struct TrajectorySegment {
  Vec6 from = Vec6::Zero();
  Vec6 to = Vec6::Zero();
  double start_time = 0;         // s, on the trajectory's clock
  double rate_acceleration = 0;  // s̈_max = min_j a_max,j / |Δq_j| (1/s²)
  double peak_rate = 0;          // ṡ reached: min_j v_max,j / |Δq_j|, or √s̈_max for a triangle (1/s)
  double acceleration_time = 0;  // of s₀ (s)
  double base_duration = 0;      // of s₀ (s)
  double smoothing_time = 0;     // τ (s)
  double duration = 0;           // base_duration + smoothing_time, 0 for a zero-length segment
  bool triangular = false;       // no cruise phase
  [[nodiscard]] double end_time() const { return start_time + duration; }
  // s, ṡ, s̈ at `local_time` from the segment's start (0 before it, 1 after it).
  void profile(double local_time, double& s, double& rate, double& rate_acceleration_out) const;
};

// The planned trajectory, continuous in time: `at` evaluates it anywhere in [0, duration()].
// Stopping (blend = false): segment k+1 starts when segment k ends, so the platform stops at every
// via point. Blending: segment k+1 starts during segment k's deceleration and the two profiles are
// added (superposition), with the overlap chosen as long as the velocity and acceleration limits of
// every coordinate still hold (checked exactly on the piecewise-polynomial sum); the platform then
// passes near the intermediate via points without stopping. A zero-length segment (a repeated via
// point) makes the platform stop there even when blending.
struct TrajectoryPlan {
  std::vector<TrajectorySegment> segments;  // one per pair of consecutive via points
  std::vector<double> via_times;            // stopping: when each via point is reached; blending: the middle
                                            // of the overlap around an intermediate via point
  Vec6 max_velocity = Vec6::Zero();         // v_max,j = a_max,j · time_to_max_velocity
  Vec6 max_acceleration = Vec6::Zero();     // a_max,j
  double sample_time = 0;
  [[nodiscard]] double duration() const { return via_times.empty() ? 0.0 : via_times.back(); }
  // The state at `time` (clamped to [0, duration()]); `segment` is the newest segment that has started.
  [[nodiscard]] TrajectorySample at(double time) const;
  // Samples at 0, sample_time, 2·sample_time, ... and one exactly at duration().
  [[nodiscard]] std::size_t sample_count() const;
};

// At most this many samples: beyond it the sample time is refused rather than filling memory. A
// trajectory study keeps about kStudyBytesPerSample per sample (the three cases' tensions and
// lengths, the samples.csv row, the plots; measured on the paper cell: 450 MB at 100 001
// samples), so the limit is about 4.5 GB and a few minutes on one core: an hour at 1 kHz fits
// four times over.
inline constexpr std::size_t kMaxTrajectorySamples = 1'000'000;
inline constexpr double kStudyBytesPerSample = 4.5e3;

// Problems (pointer relative to the trajectory, e.g. "/via_points/2/0", "/max_acceleration/1",
// "/smoothing_time", "/sample_time") when the limits or the via points cannot make a trajectory:
// fewer than 2 via points, a non-finite coordinate, a non-positive or non-finite limit, a
// smoothing time outside [0, time_to_max_velocity], or more than kMaxTrajectorySamples samples.
model::Loaded<TrajectoryPlan> plan_trajectory(const model::Trajectory& trajectory);

// plan_trajectory, then every sample of it.
model::Loaded<SampledTrajectory> sample_trajectory(const model::Trajectory& trajectory);

}  // namespace cablecell::compute
