// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/compute/rotation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace cablecell::compute {
namespace {

model::Trajectory paper_trajectory() { return testing::paper_cell().trajectories.at(0); }

model::Trajectory line(const Vec6& from, const Vec6& to, double smoothing_time) {
  model::Trajectory t;
  t.via_points = {from, to};
  t.smoothing_time = smoothing_time;
  return t;
}

Vec6 vec(double x, double y, double z, double ax, double ay, double az) {
  Vec6 v;
  v << x, y, z, ax, ay, az;
  return v;
}

TrajectoryPlan plan_of(const model::Trajectory& t) {
  auto planned = plan_trajectory(t);
  EXPECT_TRUE(planned.ok()) << (planned.problems.empty() ? "" : planned.problems.front().to_string());
  return planned.value.value_or(TrajectoryPlan{});
}

SampledTrajectory samples_of(const model::Trajectory& t) {
  auto sampled = sample_trajectory(t);
  EXPECT_TRUE(sampled.ok()) << (sampled.problems.empty() ? "" : sampled.problems.front().to_string());
  return sampled.value.value_or(SampledTrajectory{});
}

// |v_j| <= v_max,j and |a_j| <= a_max,j on every sample and on a dense grid between them.
void expect_within_limits(const model::Trajectory& t, const TrajectoryPlan& plan,
                          const SampledTrajectory& sampled) {
  const Vec6 v_max = t.max_acceleration * t.time_to_max_velocity;
  auto check = [&](const TrajectorySample& s) {
    for (int j = 0; j < 6; ++j) {
      ASSERT_LE(std::abs(s.velocity[j]), v_max[j] + 1e-9) << "coordinate " << j << " at t = " << s.time;
      ASSERT_LE(std::abs(s.acceleration[j]), t.max_acceleration[j] + 1e-9)
          << "coordinate " << j << " at t = " << s.time;
    }
  };
  for (const auto& s : sampled.samples) check(s);
  constexpr int kDense = 20000;
  for (int i = 0; i <= kDense; ++i) check(plan.at(plan.duration() * i / kDense));
}

// Between samples the pose moves at most v_max·dt, the velocity at most a_max·dt and, when
// smoothed, the acceleration at most jerk_factor·a_max·dt/τ.
void expect_continuous(const model::Trajectory& t, const SampledTrajectory& sampled, double jerk_factor) {
  const Vec6 v_max = t.max_acceleration * t.time_to_max_velocity;
  for (std::size_t i = 1; i < sampled.samples.size(); ++i) {
    const auto& a = sampled.samples[i - 1];
    const auto& b = sampled.samples[i];
    const double dt = b.time - a.time;
    ASSERT_GT(dt, 0.0);
    ASSERT_LE(dt, t.sample_time + 1e-12);
    for (int j = 0; j < 6; ++j) {
      ASSERT_LE(std::abs(b.pose[j] - a.pose[j]), v_max[j] * dt * (1 + 1e-9) + 1e-12) << j << " at " << b.time;
      ASSERT_LE(std::abs(b.velocity[j] - a.velocity[j]), t.max_acceleration[j] * dt * (1 + 1e-9) + 1e-12)
          << j << " at " << b.time;
      if (t.smoothing_time > 0) {
        ASSERT_LE(std::abs(b.acceleration[j] - a.acceleration[j]),
                  jerk_factor * t.max_acceleration[j] * dt / t.smoothing_time * (1 + 1e-9) + 1e-12)
            << j << " at " << b.time;
      }
    }
  }
}

// --------------------------------------------------------------------------- the paper trajectory

// By hand: every coordinate has a_max = 0.7 and v_max = 0.7 · 0.5 = 0.35, so the largest
// displacement of each segment sets its time, Δ/v_max + t_vmax + τ: the three segments move
// 6 m (y), 3 m (y) and 5 m (y), so T = 14/0.35 + 3·(0.5 + 0.1) = 41.8 s and, at dt = 0.01 s,
// 4181 samples (0, 0.01, ..., 41.8). A count above 5000 would need about 50 s: it does not
// follow from the paper's via points and limits with this profile.
TEST(PaperTrajectory, DurationAndSampleCountMatchTheHandCalculation) {
  const auto t = paper_trajectory();
  const auto plan = plan_of(t);
  const auto sampled = samples_of(t);
  ASSERT_EQ(plan.segments.size(), 3u);
  ASSERT_EQ(sampled.via_times.size(), 4u);
  EXPECT_NEAR(sampled.via_times[0], 0.0, 0.0);
  EXPECT_NEAR(sampled.via_times[1], 6 / 0.35 + 0.6, 1e-12);
  EXPECT_NEAR(sampled.via_times[2], 6 / 0.35 + 3 / 0.35 + 1.2, 1e-12);
  EXPECT_NEAR(sampled.duration(), 41.8, 1e-12);
  EXPECT_EQ(sampled.samples.size(), 4181u);
  EXPECT_EQ(plan.sample_count(), 4181u);
  EXPECT_EQ(sampled.samples.back().time, sampled.duration());
  EXPECT_NEAR(sampled.samples[4179].time, 41.79, 1e-12);
  for (const auto& g : plan.segments) {
    EXPECT_FALSE(g.triangular);
    EXPECT_NEAR(g.acceleration_time, 0.5, 1e-15);
  }
}

TEST(PaperTrajectory, RespectsItsLimitsAndIsContinuous) {
  const auto t = paper_trajectory();
  const auto plan = plan_of(t);
  const auto sampled = samples_of(t);
  expect_within_limits(t, plan, sampled);
  // The cruise phases are longer than τ, so no two acceleration steps share a smoothing window.
  expect_continuous(t, sampled, 1.0);
  // The limiting coordinate (y) reaches v_max and a_max.
  double peak_velocity = 0, peak_acceleration = 0;
  for (const auto& s : sampled.samples) {
    peak_velocity = std::max(peak_velocity, std::abs(s.velocity[1]));
    peak_acceleration = std::max(peak_acceleration, std::abs(s.acceleration[1]));
  }
  EXPECT_NEAR(peak_velocity, 0.35, 1e-12);
  EXPECT_NEAR(peak_acceleration, 0.7, 1e-12);
}

TEST(PaperTrajectory, StopsExactlyAtEveryViaPoint) {
  const auto t = paper_trajectory();
  const auto plan = plan_of(t);
  for (std::size_t k = 0; k < t.via_points.size(); ++k) {
    const auto s = plan.at(plan.via_times[k]);
    for (int j = 0; j < 6; ++j)
      EXPECT_EQ(s.pose[j], t.via_points[k][j]) << "via point " << k << " coordinate " << j;
    EXPECT_EQ(s.velocity.norm(), 0.0) << "via point " << k;
    EXPECT_EQ(s.acceleration.norm(), 0.0) << "via point " << k;
  }
  const auto sampled = samples_of(t);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(sampled.samples.front().pose[j], t.via_points.front()[j]);
    EXPECT_EQ(sampled.samples.back().pose[j], t.via_points.back()[j]);
  }
  // Segment indices follow the via times.
  for (const auto& s : sampled.samples) {
    const int k = s.segment;
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 3);
    EXPECT_GE(s.time, sampled.via_times[static_cast<std::size_t>(k)] - 1e-12);
    if (s.time < sampled.duration()) {
      EXPECT_LT(s.time, sampled.via_times[static_cast<std::size_t>(k) + 1]);
    }
  }
}

TEST(PaperTrajectory, CoordinatesMoveTogetherOnAStraightLine) {
  const auto t = paper_trajectory();
  const auto sampled = samples_of(t);
  for (const auto& s : sampled.samples) {
    const auto k = static_cast<std::size_t>(s.segment);
    const Vec6 delta = t.via_points[k + 1] - t.via_points[k];
    const double fraction = (s.pose[1] - t.via_points[k][1]) / delta[1];  // y moves in every segment
    ASSERT_GE(fraction, -1e-12);
    ASSERT_LE(fraction, 1 + 1e-12);
    for (int j = 0; j < 6; ++j) ASSERT_NEAR(s.pose[j], t.via_points[k][j] + fraction * delta[j], 1e-12);
  }
}

// --------------------------------------------------------------------------- one segment, analytic

TEST(TrajectorySegment, LongSegmentIsATrapezoid) {
  const auto plan = plan_of(line(Vec6::Zero(), vec(3, 0, 0, 0, 0, 0), 0.0));
  ASSERT_EQ(plan.segments.size(), 1u);
  EXPECT_FALSE(plan.segments[0].triangular);
  EXPECT_NEAR(plan.duration(), 3 / 0.35 + 0.35 / 0.7, 1e-12);
  // Acceleration phase: x = a t²/2; cruise at v_max; the middle is half way.
  EXPECT_NEAR(plan.at(0.25).pose[0], 0.5 * 0.7 * 0.25 * 0.25, 1e-14);
  EXPECT_NEAR(plan.at(0.25).velocity[0], 0.7 * 0.25, 1e-14);
  EXPECT_NEAR(plan.at(0.25).acceleration[0], 0.7, 1e-14);
  EXPECT_NEAR(plan.at(2.0).velocity[0], 0.35, 1e-14);
  EXPECT_NEAR(plan.at(2.0).acceleration[0], 0.0, 1e-14);
  EXPECT_NEAR(plan.at(2.0).pose[0], 0.5 * 0.35 * 0.5 + 0.35 * 1.5, 1e-12);
  EXPECT_NEAR(plan.at(0.5 * plan.duration()).pose[0], 1.5, 1e-12);
  EXPECT_NEAR(plan.at(plan.duration() - 0.1).acceleration[0], -0.7, 1e-14);
}

TEST(TrajectorySegment, ShortSegmentIsATriangle) {
  // 0.1 m < v_max²/a_max = 0.175 m: the peak velocity sqrt(a Δ) stays below v_max.
  const auto plan = plan_of(line(Vec6::Zero(), vec(0, 0, 0.1, 0, 0, 0), 0.0));
  ASSERT_EQ(plan.segments.size(), 1u);
  EXPECT_TRUE(plan.segments[0].triangular);
  const double duration = 2 * std::sqrt(0.1 / 0.7);
  EXPECT_NEAR(plan.duration(), duration, 1e-12);
  EXPECT_NEAR(plan.at(0.5 * duration).velocity[2], std::sqrt(0.7 * 0.1), 1e-12);
  EXPECT_NEAR(plan.at(0.5 * duration).pose[2], 0.05, 1e-12);
  EXPECT_NEAR(plan.at(0.25 * duration).acceleration[2], 0.7, 1e-12);
  EXPECT_NEAR(plan.at(0.75 * duration).acceleration[2], -0.7, 1e-12);
}

TEST(TrajectorySegment, SmoothingAddsItsTimeAndRampsTheAcceleration) {
  const double tau = 0.2;
  const auto sharp = plan_of(line(Vec6::Zero(), vec(3, 0, 0, 0, 0, 0), 0.0));
  const auto smooth = plan_of(line(Vec6::Zero(), vec(3, 0, 0, 0, 0, 0), tau));
  EXPECT_NEAR(smooth.duration(), sharp.duration() + tau, 1e-12);
  const auto triangle_sharp = plan_of(line(Vec6::Zero(), vec(0, 0, 0.1, 0, 0, 0), 0.0));
  const auto triangle_smooth = plan_of(line(Vec6::Zero(), vec(0, 0, 0.1, 0, 0, 0), tau));
  EXPECT_NEAR(triangle_smooth.duration(), triangle_sharp.duration() + tau, 1e-12);
  // The step to a_max becomes a linear ramp over τ; the limits are kept, and reached.
  EXPECT_NEAR(smooth.at(0.25 * tau).acceleration[0], 0.25 * 0.7, 1e-12);
  EXPECT_NEAR(smooth.at(0.5 * tau).acceleration[0], 0.5 * 0.7, 1e-12);
  EXPECT_NEAR(smooth.at(tau).acceleration[0], 0.7, 1e-12);
  EXPECT_NEAR(smooth.at(0.5).acceleration[0], 0.7, 1e-12);
  EXPECT_NEAR(smooth.at(0.5 + 0.5 * tau).acceleration[0], 0.35, 1e-12);
  EXPECT_NEAR(smooth.at(2.0).velocity[0], 0.35, 1e-12);
  EXPECT_EQ(smooth.at(smooth.duration()).pose[0], 3.0);
}

// The closed form equals the moving average of the unsmoothed trapezoid, integrated numerically.
TEST(TrajectorySegment, SmoothedPositionIsTheMovingAverageOfTheTrapezoid) {
  const Vec6 to = vec(1.2, -0.4, 0.3, 0.2, 0.1, -0.5);
  for (const double tau : {0.1, 0.35, 0.5}) {
    const auto sharp = plan_of(line(Vec6::Zero(), to, 0.0));
    const auto smooth = plan_of(line(Vec6::Zero(), to, tau));
    for (double t = 0.0; t <= smooth.duration(); t += smooth.duration() / 37) {
      constexpr int kIntervals = 2000;  // Simpson on [t - τ, t]; t outside [0, T₀] clamps to the ends
      const double h = tau / kIntervals;
      Vec6 integral = Vec6::Zero();
      for (int i = 0; i <= kIntervals; ++i) {
        const double w = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
        integral += w * sharp.at(t - tau + i * h).pose;
      }
      const Vec6 average = integral * h / 3.0 / tau;
      for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(smooth.at(t).pose[j], average[j], 1e-9) << "τ = " << tau << ", t = " << t;
    }
  }
}

TEST(TrajectorySegment, SlowestCoordinateSetsTheTime) {
  auto t = line(Vec6::Zero(), vec(3, 1, 0, 0, 0, 0.5), 0.0);
  EXPECT_NEAR(plan_of(t).duration(), 3 / 0.35 + 0.5, 1e-12);
  // With y four times weaker, y's 1 m takes as long as 4 m at the default limit.
  t.max_acceleration[1] = 0.7 / 4;
  EXPECT_NEAR(plan_of(t).duration(), 4 / 0.35 + 0.5, 1e-12);
  // An angle can be the slowest: 5 rad at 0.35 rad/s.
  t.via_points[1][5] = 5.0;
  t.max_acceleration[1] = 0.7;
  EXPECT_NEAR(plan_of(t).duration(), 5 / 0.35 + 0.5, 1e-12);
}

// --------------------------------------------------------------------------- random trajectories

model::Trajectory random_trajectory(std::mt19937& rng, bool blend) {
  std::uniform_real_distribution<double> position(-4, 4), angle(-1.2, 1.2), limit(0.2, 2.0), unit(0, 1);
  std::uniform_int_distribution<int> count(2, 6);
  model::Trajectory t;
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    Vec6 v = vec(position(rng), position(rng), position(rng), angle(rng), angle(rng), angle(rng));
    if (k > 0 && unit(rng) < 0.3)
      v = t.via_points.back() + 0.05 * (v - t.via_points.back());  // short: triangles
    t.via_points.push_back(v);
  }
  for (int j = 0; j < 6; ++j) t.max_acceleration[j] = limit(rng);
  t.time_to_max_velocity = 0.2 + 0.8 * unit(rng);
  t.smoothing_time = unit(rng) < 0.2 ? 0.0 : t.time_to_max_velocity * unit(rng);
  t.sample_time = 0.01;
  t.blend = blend;
  return t;
}

TEST(RandomTrajectories, RespectLimitsPassViaPointsAndAreContinuous) {
  std::mt19937 rng(20140531);
  for (int trial = 0; trial < 40; ++trial) {
    const auto t = random_trajectory(rng, false);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const auto plan = plan_of(t);
    const auto sampled = samples_of(t);
    expect_within_limits(t, plan, sampled);
    // Two acceleration steps (up and down) can share one smoothing window in a short segment.
    expect_continuous(t, sampled, 2.0);
    for (std::size_t k = 0; k < t.via_points.size(); ++k) {
      const auto s = plan.at(plan.via_times[k]);
      for (int j = 0; j < 6; ++j) ASSERT_EQ(s.pose[j], t.via_points[k][j]);
      ASSERT_EQ(s.velocity.norm(), 0.0);
    }
    ASSERT_EQ(sampled.samples.back().time, sampled.duration());
    ASSERT_EQ(sampled.samples.size(), plan.sample_count());
  }
}

TEST(RandomTrajectories, BlendedOnesRespectLimitsAndAreNotSlower) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const auto t = random_trajectory(rng, true);
    SCOPED_TRACE("trial " + std::to_string(trial));
    auto stopping = t;
    stopping.blend = false;
    const auto plan = plan_of(t);
    const auto sampled = samples_of(t);
    expect_within_limits(t, plan, sampled);
    // Superposing two segments adds their jerks.
    expect_continuous(t, sampled, 4.0);
    ASSERT_LE(plan.duration(), plan_of(stopping).duration() + 1e-12);
    for (int j = 0; j < 6; ++j) {
      ASSERT_EQ(sampled.samples.front().pose[j], t.via_points.front()[j]);
      ASSERT_EQ(sampled.samples.back().pose[j], t.via_points.back()[j]);
    }
  }
}

// --------------------------------------------------------------------------- blending

TEST(Blending, CollinearSegmentsMergeIntoOne) {
  // 0 → 2 → 4 along x: the full overlap of the deceleration and the next acceleration keeps the
  // speed at v_max, so the blend takes exactly as long as the single segment 0 → 4.
  model::Trajectory t;
  t.via_points = {Vec6::Zero(), vec(2, 0, 0, 0, 0, 0), vec(4, 0, 0, 0, 0, 0)};
  t.blend = true;
  const auto blended = plan_of(t);
  const auto single = plan_of(line(Vec6::Zero(), vec(4, 0, 0, 0, 0, 0), t.smoothing_time));
  EXPECT_NEAR(blended.duration(), single.duration(), 1e-9);
  EXPECT_NEAR(blended.duration(), 4 / 0.35 + 0.6, 1e-9);
  for (int i = 0; i <= 200; ++i) {
    const double time = single.duration() * i / 200;
    EXPECT_NEAR(blended.at(time).pose[0], single.at(time).pose[0], 1e-9) << time;
    EXPECT_NEAR(blended.at(time).velocity[0], single.at(time).velocity[0], 1e-9) << time;
  }
  EXPECT_NEAR(blended.at(blended.via_times[1]).pose[0], 2.0, 1e-9);
  EXPECT_NEAR(blended.at(blended.via_times[1]).velocity[0], 0.35, 1e-9);
}

TEST(Blending, ReversalKeepsTheAccelerationLimit) {
  // 0 → 2 → 0 along x: decelerating and accelerating back add up, so a full overlap would reach
  // 2·a_max; the overlap is cut to what the limit allows (at least the smoothing ramp τ).
  model::Trajectory t;
  t.via_points = {Vec6::Zero(), vec(2, 0, 0, 0, 0, 0), Vec6::Zero()};
  t.blend = true;
  const auto plan = plan_of(t);
  auto stopping = t;
  stopping.blend = false;
  const double saved = plan_of(stopping).duration() - plan.duration();
  EXPECT_GE(saved, t.smoothing_time - 1e-9);
  EXPECT_LT(saved, t.time_to_max_velocity + t.smoothing_time);
  expect_within_limits(t, plan, samples_of(t));
  double peak = 0;
  for (int i = 0; i <= 20000; ++i)
    peak = std::max(peak, std::abs(plan.at(plan.duration() * i / 20000).acceleration[0]));
  EXPECT_NEAR(peak, 0.7, 1e-9);
}

TEST(Blending, PaperTrajectoryDoesNotStopAtIntermediateViaPoints) {
  auto t = paper_trajectory();
  t.blend = true;
  const auto plan = plan_of(t);
  const auto sampled = samples_of(t);
  expect_within_limits(t, plan, sampled);
  expect_continuous(t, sampled, 4.0);
  EXPECT_LT(plan.duration(), 41.8 - 2 * t.smoothing_time);
  // Moving from the first sample after the start to the last before the end.
  for (std::size_t i = 1; i + 1 < sampled.samples.size(); ++i) {
    ASSERT_GT(sampled.samples[i].velocity.norm(), 1e-4) << "stopped at t = " << sampled.samples[i].time;
  }
  for (std::size_t k = 1; k + 1 < t.via_points.size(); ++k) {
    const auto s = plan.at(plan.via_times[k]);
    EXPECT_LT((s.pose - t.via_points[k]).head<3>().norm(), 0.2) << "via point " << k;
  }
}

TEST(Blending, RepeatedViaPointForcesAStop) {
  model::Trajectory t;
  t.via_points = {Vec6::Zero(), vec(2, 0, 0, 0, 0, 0), vec(2, 0, 0, 0, 0, 0), vec(4, 0, 0, 0, 0, 0)};
  t.blend = true;
  const auto plan = plan_of(t);
  ASSERT_EQ(plan.via_times.size(), 4u);
  EXPECT_EQ(plan.via_times[1], plan.via_times[2]);
  EXPECT_EQ(plan.segments[1].duration, 0.0);
  const auto s = plan.at(plan.via_times[1]);
  EXPECT_EQ(s.pose[0], 2.0);
  EXPECT_EQ(s.velocity.norm(), 0.0);
  EXPECT_NEAR(plan.duration(), 2 * (2 / 0.35 + 0.6), 1e-12);
}

TEST(Stopping, RepeatedViaPointIsAZeroDurationSegment) {
  model::Trajectory t;
  t.via_points = {vec(1, 1, 1, 0, 0, 0), vec(1, 1, 1, 0, 0, 0), vec(2, 1, 1, 0, 0, 0)};
  const auto sampled = samples_of(t);
  ASSERT_EQ(sampled.via_times.size(), 3u);
  EXPECT_EQ(sampled.via_times[0], 0.0);
  EXPECT_EQ(sampled.via_times[1], 0.0);
  EXPECT_NEAR(sampled.duration(), 1 / 0.35 + 0.6, 1e-12);
  EXPECT_EQ(sampled.samples.front().segment, 1);
  // All via points equal: one sample, at rest.
  t.via_points = {vec(1, 1, 1, 0, 0, 0), vec(1, 1, 1, 0, 0, 0)};
  const auto still = samples_of(t);
  ASSERT_EQ(still.samples.size(), 1u);
  EXPECT_EQ(still.duration(), 0.0);
  EXPECT_EQ(still.samples[0].pose, t.via_points[0]);
}

// --------------------------------------------------------------------------- sampling

TEST(Sampling, LastSampleIsAppendedAtTheEnd) {
  auto t = paper_trajectory();
  t.sample_time = 0.03;  // 41.8 / 0.03 = 1393.3: samples 0 … 41.79, then 41.8
  const auto sampled = samples_of(t);
  ASSERT_EQ(sampled.samples.size(), 1395u);
  EXPECT_NEAR(sampled.samples[1393].time, 41.79, 1e-12);
  EXPECT_EQ(sampled.samples.back().time, sampled.duration());
  t.sample_time = 0.1;  // 418 steps exactly: no extra sample
  EXPECT_EQ(samples_of(t).samples.size(), 419u);
}

// --------------------------------------------------------------------------- angular rates

Vec3 vee(const Mat3& m) {
  return {0.5 * (m(2, 1) - m(1, 2)), 0.5 * (m(0, 2) - m(2, 0)), 0.5 * (m(1, 0) - m(0, 1))};
}

Vec3 finite_difference_angular_velocity(const TrajectoryPlan& plan, double time, double h) {
  const Mat3 r = rotation_matrix(plan.at(time).pose.tail<3>());
  const Mat3 r_dot = (rotation_matrix(plan.at(time + h).pose.tail<3>()) -
                      rotation_matrix(plan.at(time - h).pose.tail<3>())) /
                     (2 * h);
  return vee(r_dot * r.transpose());  // ω× = Ṙ Rᵀ
}

TEST(AngularRates, MatchFiniteDifferencesOfTheRotation) {
  model::Trajectory t;
  t.via_points = {Vec6::Zero(), vec(1, 0.5, 0.2, 0.8, -0.6, 1.5), vec(0, 0, 0, -0.5, 0.4, -1.0)};
  t.blend = true;  // rates of both segments at once during the overlap
  const auto plan = plan_of(t);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> when(0.01, plan.duration() - 0.01);
  double largest = 0;
  for (int i = 0; i < 200; ++i) {
    const double time = when(rng);
    const auto s = plan.at(time);
    const Vec3 omega = finite_difference_angular_velocity(plan, time, 1e-5);
    EXPECT_LT((s.angular_velocity - omega).norm(), 1e-8) << "t = " << time;
    // α = dω/dt, differenced from the ω just checked; the step is small because the angular
    // acceleration has kinks where the smoothing ramps start and end.
    const double h = 1e-6;
    const Vec3 alpha = (plan.at(time + h).angular_velocity - plan.at(time - h).angular_velocity) / (2 * h);
    EXPECT_LT((s.angular_acceleration - alpha).norm(), 1e-5) << "t = " << time;
    largest = std::max(largest, s.angular_acceleration.norm());
  }
  EXPECT_GT(largest, 0.5);  // the check saw real angular accelerations
}

// --------------------------------------------------------------------------- problems

bool has_problem(const model::Problems& problems, const std::string& pointer, const std::string& text = {}) {
  return std::any_of(problems.begin(), problems.end(), [&](const model::Problem& p) {
    return p.pointer == pointer && (text.empty() || p.to_string().find(text) != std::string::npos);
  });
}

TEST(TrajectoryProblems, NameTheFieldAndValue) {
  auto t = paper_trajectory();
  t.via_points.resize(1);
  auto r = sample_trajectory(t);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.value.has_value());
  EXPECT_TRUE(has_problem(r.problems, "/via_points", "1 via points"));

  t = paper_trajectory();
  t.via_points[2][4] = std::nan("");
  t.max_acceleration[1] = 0.0;
  t.max_acceleration[4] = -std::numeric_limits<double>::infinity();
  t.smoothing_time = -0.1;
  t.sample_time = 0.0;
  r = sample_trajectory(t);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.problems.size(), 5u);
  EXPECT_TRUE(has_problem(r.problems, "/via_points/2/4", "NaN"));
  EXPECT_TRUE(has_problem(r.problems, "/max_acceleration/1", "0 — must be > 0 (an acceleration in m/s²)"));
  EXPECT_TRUE(has_problem(r.problems, "/max_acceleration/4", "-inf"));
  EXPECT_TRUE(has_problem(r.problems, "/smoothing_time", "-0.1"));
  EXPECT_TRUE(has_problem(r.problems, "/sample_time", "0 —"));

  t = paper_trajectory();
  t.smoothing_time = 0.6;
  r = sample_trajectory(t);
  EXPECT_TRUE(
      has_problem(r.problems, "/smoothing_time", "must not exceed the time to maximum velocity (0.5 s)"));

  t = paper_trajectory();
  t.time_to_max_velocity = 0.0;
  r = sample_trajectory(t);
  EXPECT_TRUE(has_problem(r.problems, "/time_to_max_velocity", "0 —"));

  // The loader's magnitude limits: beyond them a rate or ω² could overflow.
  t = line(vec(-1e308, 0, 0, 0, 0, 0), vec(1e308, 0, 0, 0, 0, 0), 0.1);
  r = sample_trajectory(t);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has_problem(r.problems, "/via_points/0/0", "-1e+308 — must be at most 10000 m in size"));
  t = line(vec(0, 0, 0, 0, 0, 0), vec(0, 0, 0, 0, 1e200, 0), 0.0);
  t.max_acceleration = Vec6::Constant(1e200);
  r = sample_trajectory(t);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has_problem(r.problems, "/via_points/1/4", "must be at most 1e+05 degrees in size"));
  EXPECT_TRUE(has_problem(r.problems, "/max_acceleration/4", "1e+200 — must be at most 1000 in size"));
  // At the limits every rate stays finite: 1e5 degrees turned at 1e3 rad/s² over 1e6 s.
  t = line(vec(0, 0, 0, 0, 0, 0), vec(0, 0, 0, 0, -1745.3292519943295, 0), 0.0);
  t.max_acceleration = Vec6::Constant(1e3);
  t.time_to_max_velocity = 1e6;
  t.sample_time = 1e-4;
  const auto fastest = sample_trajectory(t);
  ASSERT_TRUE(fastest.ok());
  double peak = 0;
  for (const auto& s : fastest.value->samples) {
    ASSERT_TRUE(s.angular_acceleration.allFinite()) << s.time;
    peak = std::max(peak, std::abs(s.velocity[4]));
  }
  // Triangular profile: the peak rate is sqrt(a d) = sqrt(1e3 * 1745.33) = 1321.1 rad/s, reached
  // within half a sample (a dt / 2 = 0.05 rad/s).
  EXPECT_NEAR(peak, std::sqrt(1e3 * 1745.3292519943295), 0.05);
  // Accelerations so small that a / d leaves the doubles: the move would never end.
  t = line(vec(0, 0, 0, 0, 0, 0), vec(1e4, 0, 0, 0, 0, 0), 0.1);
  t.max_acceleration = Vec6::Constant(std::numeric_limits<double>::denorm_min());
  r = sample_trajectory(t);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has_problem(r.problems, "/via_points", "inf s — the accelerations are too small"));
  // Small but finite: refused for the sample count, not allocated.
  t.max_acceleration = Vec6::Constant(1e-300);
  r = sample_trajectory(t);
  EXPECT_TRUE(has_problem(r.problems, "/sample_time", "samples over 2e+304 s"));

  t = paper_trajectory();
  t.sample_time = 1e-6;  // 41.8 s at 1 µs
  r = sample_trajectory(t);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(
      has_problem(r.problems, "/sample_time",
                  "gives 41800001 samples over 41.8 s, which would need about 188 GB of memory; at most "
                  "1000000 samples are analysed"));
  t.sample_time = 41.8 / 999999;  // exactly at the limit: accepted (planned, not sampled here)
  EXPECT_TRUE(plan_trajectory(t).ok());
  EXPECT_EQ(plan_trajectory(t).value->sample_count(), 1000000u);
  t.sample_time = 41.8 / 1000000;
  EXPECT_FALSE(plan_trajectory(t).ok());

  // Moves far below a drive's resolution: a / d leaves the doubles and the move would take no
  // time; refused with the loader's rule.
  t = line(vec(0, 0, 0, 0, 0, 0), vec(2.2e-308, 0, 0, 0, 0, 0), 0.0);
  r = sample_trajectory(t);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has_problem(r.problems, "/via_points/1/0",
                          "moves 2.2e-308 m from via point 0: a move must be 0 or at least 1e-09 m"));
  t = line(vec(1, 0, 0, 0, 0, 0), vec(1, 0, 0, 0, 0, 1e-10), 0.0);
  EXPECT_TRUE(has_problem(plan_trajectory(t).problems, "/via_points/1/5", "degrees"));
  t = line(vec(1, 0, 0, 0, 0, 0), vec(1 + 2e-9, 0, 0, 0, 0, 0), 0.0);  // beyond the rule: planned
  EXPECT_TRUE(plan_trajectory(t).ok());
}

}  // namespace
}  // namespace cablecell::compute
