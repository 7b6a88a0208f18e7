// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/trajectory.hpp"

#include "cablecell/compute/rotation.hpp"
#include "cablecell/model/validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace cablecell::compute {

namespace {

std::string number(double value) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.12g", value);
  return text.data();
}

// The unsmoothed trapezoid s₀, extended by 0 before the segment and 1 after it, and its derivatives.
double base_position(const TrajectorySegment& g, double u) {
  const double a = g.rate_acceleration, ta = g.acceleration_time, t0 = g.base_duration;
  if (u <= 0) {
    return 0.0;
  }
  if (u <= ta) {
    return 0.5 * a * u * u;
  }
  if (u <= t0 - ta) {
    return 0.5 * a * ta * ta + g.peak_rate * (u - ta);
  }
  if (u < t0) {
    return 1.0 - 0.5 * a * (t0 - u) * (t0 - u);
  }
  return 1.0;
}

double base_rate(const TrajectorySegment& g, double u) {
  const double ta = g.acceleration_time, t0 = g.base_duration;
  if (u <= 0 || u >= t0) {
    return 0.0;
  }
  if (u <= ta) {
    return g.rate_acceleration * u;
  }
  if (u <= t0 - ta) {
    return g.peak_rate;
  }
  return g.rate_acceleration * (t0 - u);
}

double base_rate_acceleration(const TrajectorySegment& g, double u) {
  const double ta = g.acceleration_time, t0 = g.base_duration;
  if (u <= 0 || u >= t0) {
    return 0.0;
  }
  if (u < ta) {
    return g.rate_acceleration;
  }
  if (u <= t0 - ta) {
    return 0.0;
  }
  return -g.rate_acceleration;
}

// The moving average over [u - τ, u] of s₀, ṡ₀ and s̈₀, integrated piece by piece: on each piece
// s₀ is quadratic (Simpson's rule is exact), ṡ₀ linear (the midpoint rule is exact) and s̈₀
// constant. Summing local integrals avoids the cancellation of F₀(u) - F₀(u - τ), which would lose
// digits in proportion to u/τ.
void moving_average(const TrajectorySegment& g, double u, double& s, double& rate,
                    double& rate_acceleration) {
  const double tau = g.smoothing_time, lo = u - tau, hi = u;
  const double ta = g.acceleration_time, t0 = g.base_duration;
  const std::array<double, 6> bounds{lo, 0.0, ta, t0 - ta, t0, hi};
  s = rate = rate_acceleration = 0.0;
  for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
    const double x0 = std::max(lo, bounds[i]), x1 = std::min(hi, bounds[i + 1]);
    if (!(x1 > x0)) {
      continue;
    }
    const double length = x1 - x0, middle = 0.5 * (x0 + x1);
    s += length * (base_position(g, x0) + 4.0 * base_position(g, middle) + base_position(g, x1)) / 6.0;
    rate += length * base_rate(g, middle);
    rate_acceleration += length * base_rate_acceleration(g, middle);
  }
  s /= tau;
  rate /= tau;
  rate_acceleration /= tau;
}

TrajectorySegment make_segment(const Vec6& from, const Vec6& to, const Vec6& max_velocity,
                               const Vec6& max_acceleration, double smoothing_time) {
  TrajectorySegment g;
  g.from = from;
  g.to = to;
  double rate_acceleration = std::numeric_limits<double>::infinity();
  double rate = std::numeric_limits<double>::infinity();
  bool moves = false;
  for (int j = 0; j < 6; ++j) {
    const double distance = std::abs(to[j] - from[j]);
    if (distance == 0.0) {
      continue;
    }
    moves = true;
    rate_acceleration = std::min(rate_acceleration, max_acceleration[j] / distance);
    rate = std::min(rate, max_velocity[j] / distance);
  }
  if (!moves) {
    return g;  // zero length: duration 0, skipped in time
  }
  g.rate_acceleration = rate_acceleration;
  g.smoothing_time = smoothing_time;
  if (rate * rate >= rate_acceleration) {
    // Too short to reach the cruise rate: accelerate to the middle, decelerate from it.
    g.triangular = true;
    g.peak_rate = std::sqrt(rate_acceleration);
    g.acceleration_time = 1.0 / g.peak_rate;
    g.base_duration = 2.0 * g.acceleration_time;
  } else {
    g.peak_rate = rate;
    g.acceleration_time = rate / rate_acceleration;
    g.base_duration = 1.0 / rate + g.acceleration_time;
  }
  g.duration = g.base_duration + smoothing_time;
  return g;
}

// Length of the initial phase where s̈ may be non-zero before the cruise (and, by symmetry, of the
// final one): the part of a segment a blend may overlap.
double ramp_length(const TrajectorySegment& g) {
  return std::min(g.acceleration_time + g.smoothing_time, 0.5 * g.duration);
}

void add_breakpoints(const TrajectorySegment& g, double w0, double w1, std::vector<double>& points) {
  const std::array<double, 4> base{0.0, g.acceleration_time, g.base_duration - g.acceleration_time,
                                   g.base_duration};
  for (const double b : base) {
    for (const double shift : {0.0, g.smoothing_time}) {
      const double t = g.start_time + b + shift;
      if (t > w0 && t < w1) {
        points.push_back(t);
      }
    }
  }
}

struct Rates {
  Vec6 velocity = Vec6::Zero();
  Vec6 acceleration = Vec6::Zero();
};

Rates superposed_rates(const TrajectorySegment& a, const TrajectorySegment& b, double t) {
  Rates r;
  for (const TrajectorySegment* g : {&a, &b}) {
    double s = 0, rate = 0, rate_acceleration = 0;
    g->profile(t - g->start_time, s, rate, rate_acceleration);
    const Vec6 delta = g->to - g->from;
    r.velocity += rate * delta;
    r.acceleration += rate_acceleration * delta;
  }
  return r;
}

bool within(double value, double limit) { return std::abs(value) <= limit * (1.0 + 1e-12) + 1e-15; }

// Whether |v_j| <= v_max,j and |a_j| <= a_max,j on [w0, w1] for the sum of two segments. Between
// breakpoints the acceleration is linear and the velocity quadratic, so the extremes are at the
// piece ends or where a coordinate's acceleration crosses zero: the check is exact, not sampled.
// Each acceleration is read from two interior points and extrapolated to the piece ends, which
// also handles the steps of an unsmoothed profile.
bool blend_limits_hold(const TrajectorySegment& a, const TrajectorySegment& b, double w0, double w1,
                       const Vec6& max_velocity, const Vec6& max_acceleration) {
  std::vector<double> points{w0, w1};
  add_breakpoints(a, w0, w1, points);
  add_breakpoints(b, w0, w1, points);
  std::sort(points.begin(), points.end());
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double p = points[i], q = points[i + 1];
    if (!(q > p)) {
      continue;
    }
    const Rates rp = superposed_rates(a, b, p);
    const Rates rq = superposed_rates(a, b, q);
    const Rates r1 = superposed_rates(a, b, p + (q - p) / 3.0);
    const Rates r2 = superposed_rates(a, b, p + 2.0 * (q - p) / 3.0);
    for (int j = 0; j < 6; ++j) {
      const double step = r2.acceleration[j] - r1.acceleration[j];
      const double acc_p = r1.acceleration[j] - step, acc_q = r2.acceleration[j] + step;
      if (!within(acc_p, max_acceleration[j]) || !within(acc_q, max_acceleration[j])) {
        return false;
      }
      if (!within(rp.velocity[j], max_velocity[j]) || !within(rq.velocity[j], max_velocity[j])) {
        return false;
      }
      if ((acc_p < 0) != (acc_q < 0) && acc_p != acc_q) {
        const double t = p + (q - p) * acc_p / (acc_p - acc_q);
        if (!within(superposed_rates(a, b, t).velocity[j], max_velocity[j])) {
          return false;
        }
      }
    }
  }
  return true;
}

// The longest overlap of segment `next`'s start with the end of `previous` (already placed) for
// which the limits hold. Overlaps stay within the two ramps, so at most two segments are ever
// active together.
double blend_overlap(const TrajectorySegment& previous, TrajectorySegment next, const Vec6& max_velocity,
                     const Vec6& max_acceleration) {
  const double longest = std::min(ramp_length(previous), ramp_length(next));
  if (!(longest > 0)) {
    return 0.0;
  }
  auto holds = [&](double overlap) {
    next.start_time = previous.end_time() - overlap;
    return blend_limits_hold(previous, next, next.start_time, previous.end_time(), max_velocity,
                             max_acceleration);
  };
  // Feasibility need not be monotone in the overlap: scan down from the longest, then refine
  // between the first feasible candidate and the next longer one.
  constexpr int kCandidates = 32;
  for (int i = 0; i < kCandidates; ++i) {
    const double overlap = longest * (1.0 - static_cast<double>(i) / kCandidates);
    if (!holds(overlap)) {
      continue;
    }
    if (i == 0) {
      return overlap;
    }
    double lo = overlap, hi = longest * (1.0 - static_cast<double>(i - 1) / kCandidates);
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      (holds(mid) ? lo : hi) = mid;
    }
    return lo;
  }
  return 0.0;
}

// Regular samples i·dt strictly before the end, then one exactly at the end; a duration that is
// a multiple of dt within rounding (relative 1e-12) ends on that multiple, so no sliver interval.
std::size_t regular_sample_count(double duration, double dt) {
  const double steps = duration / dt;
  const double nearest = std::round(steps);
  if (std::abs(steps - nearest) <= 1e-12 * std::max(1.0, steps)) {
    return static_cast<std::size_t>(nearest);
  }
  return static_cast<std::size_t>(std::floor(steps)) + 1;
}

}  // namespace

void TrajectorySegment::profile(double local_time, double& s, double& rate,
                                double& rate_acceleration_out) const {
  if (duration == 0.0) {
    s = local_time >= 0 ? 1.0 : 0.0;
    rate = rate_acceleration_out = 0.0;
    return;
  }
  if (local_time <= 0) {
    s = rate = rate_acceleration_out = 0.0;
    return;
  }
  if (local_time >= duration) {
    s = 1.0;
    rate = rate_acceleration_out = 0.0;
    return;
  }
  // The smoothed profile keeps the trapezoid's point symmetry, s(D - u) = 1 - s(u): evaluating the
  // second half as a mirror of the first keeps s near 1 accurate and the via point exact.
  const bool mirror = local_time > 0.5 * duration;
  const double u = mirror ? duration - local_time : local_time;
  const double tau = smoothing_time;
  if (tau > 0) {
    moving_average(*this, u, s, rate, rate_acceleration_out);
  } else {
    s = base_position(*this, u);
    rate = base_rate(*this, u);
    rate_acceleration_out = base_rate_acceleration(*this, u);
  }
  if (mirror) {
    s = 1.0 - s;
    rate_acceleration_out = -rate_acceleration_out;
  }
}

TrajectorySample TrajectoryPlan::at(double time) const {
  TrajectorySample sample;
  const double t = std::clamp(time, 0.0, duration());
  sample.time = t;
  if (segments.empty()) {
    return sample;
  }
  // Segment ends never decrease, so the finished segments are a prefix.
  const auto first = std::partition_point(segments.begin(), segments.end(),
                                          [t](const TrajectorySegment& g) { return g.end_time() <= t; });
  if (first == segments.end()) {
    sample.segment = static_cast<int>(segments.size()) - 1;
    sample.pose = segments.back().to;
  } else {
    sample.segment = static_cast<int>(first - segments.begin());
    double s = 0, rate = 0, rate_acceleration = 0;
    first->profile(t - first->start_time, s, rate, rate_acceleration);
    // (1 - s)·from + s·to is exact at both ends, so via points are hit bit for bit.
    sample.pose = (1.0 - s) * first->from + s * first->to;
    Vec6 delta = first->to - first->from;
    sample.velocity = rate * delta;
    sample.acceleration = rate_acceleration * delta;
    for (auto g = first + 1; g != segments.end() && g->start_time <= t; ++g) {
      if (g->duration == 0.0) {
        continue;
      }
      sample.segment = static_cast<int>(g - segments.begin());
      g->profile(t - g->start_time, s, rate, rate_acceleration);
      delta = g->to - g->from;
      sample.pose += s * delta;
      sample.velocity += rate * delta;
      sample.acceleration += rate_acceleration * delta;
    }
  }
  const Vec3 angles = sample.pose.tail<3>();
  const Vec3 rates = sample.velocity.tail<3>();
  const Mat3 e = euler_rate_matrix(angles);
  sample.angular_velocity = e * rates;
  sample.angular_acceleration =
      e * sample.acceleration.tail<3>() + euler_rate_matrix_derivative(angles, rates) * rates;
  return sample;
}

std::size_t TrajectoryPlan::sample_count() const {
  if (via_times.empty() || !(sample_time > 0)) {
    return 0;
  }
  return regular_sample_count(duration(), sample_time) + 1;
}

model::Loaded<TrajectoryPlan> plan_trajectory(const model::Trajectory& trajectory) {
  model::Loaded<TrajectoryPlan> result;
  auto& problems = result.problems;
  // The loader's rules, magnitudes included: within them every planned rate and ω² stays finite.
  problems = model::trajectory_problems(trajectory, "");
  const auto& via = trajectory.via_points;
  const double t_vmax = trajectory.time_to_max_velocity;
  const double tau = trajectory.smoothing_time;
  const double dt = trajectory.sample_time;
  if (!problems.empty()) {
    return result;
  }

  TrajectoryPlan plan;
  plan.max_acceleration = trajectory.max_acceleration;
  plan.max_velocity = trajectory.max_acceleration * t_vmax;
  plan.sample_time = dt;
  plan.via_times.push_back(0.0);
  double start = 0.0;
  for (std::size_t k = 0; k + 1 < via.size(); ++k) {
    TrajectorySegment g = make_segment(via[k], via[k + 1], plan.max_velocity, plan.max_acceleration, tau);
    double via_time = start;
    if (trajectory.blend && k > 0 && g.duration > 0 && plan.segments.back().duration > 0) {
      const TrajectorySegment& previous = plan.segments.back();
      const double overlap = blend_overlap(previous, g, plan.max_velocity, plan.max_acceleration);
      start = previous.end_time() - overlap;
      via_time = start + 0.5 * overlap;
    }
    if (k > 0) {
      plan.via_times.push_back(via_time);
    }
    g.start_time = start;
    start = g.end_time();
    plan.segments.push_back(g);
  }
  plan.via_times.push_back(plan.segments.back().end_time());

  const double duration = plan.duration();
  if (!std::isfinite(duration)) {
    problems.push_back(
        {"/via_points", number(duration) + " s",
         "the accelerations are too small for the moves between the via points: the duration is not finite"});
    return result;
  }
  const double estimate = duration / dt;
  const bool countable = estimate < 1e15;  // beyond, the count itself is not representable exactly
  if (!countable || regular_sample_count(duration, dt) + 1 > kMaxTrajectorySamples) {
    const std::string count =
        countable ? std::to_string(regular_sample_count(duration, dt) + 1) : number(estimate);
    std::array<char, 32> memory{};
    std::snprintf(memory.data(), memory.size(), "%.3g GB", estimate * kStudyBytesPerSample / 1e9);
    problems.push_back({"/sample_time", number(dt),
                        "gives " + count + " samples over " + number(duration) +
                            " s, which would need about " + memory.data() + " of memory; at most " +
                            std::to_string(kMaxTrajectorySamples) + " samples are analysed"});
    return result;
  }
  result.value = std::move(plan);
  return result;
}

model::Loaded<SampledTrajectory> sample_trajectory(const model::Trajectory& trajectory) {
  model::Loaded<SampledTrajectory> result;
  auto planned = plan_trajectory(trajectory);
  result.problems = std::move(planned.problems);
  if (!planned.value) {
    return result;
  }
  const TrajectoryPlan& plan = *planned.value;
  SampledTrajectory sampled;
  sampled.via_times = plan.via_times;
  const std::size_t regular = regular_sample_count(plan.duration(), plan.sample_time);
  sampled.samples.reserve(regular + 1);
  for (std::size_t i = 0; i < regular; ++i) {
    sampled.samples.push_back(plan.at(static_cast<double>(i) * plan.sample_time));
  }
  sampled.samples.push_back(plan.at(plan.duration()));
  result.value = std::move(sampled);
  return result;
}

}  // namespace cablecell::compute
