// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: trajectory planning and sampling on any via points and limits, extremes
// included (huge and tiny doubles, denormals, repeated via points, non-finite values that must be
// refused). plan_trajectory either refuses with problems or gives a plan whose segments follow each
// other, which ends exactly on the last via point, starts exactly on the first one and stops
// exactly on every via point when not blending (when every move takes time on the plan's clock),
// and has at most kMaxTrajectorySamples samples; its samples are finite and in time order. Never a
// crash, a hang or memory without bound.
//
// Input, read from the front (missing bytes read as 0): a flags byte (bit 0: blend), the via point
// count (mod 65), per via point a mode byte (0: the previous point again, 1: the previous point with
// one coordinate changed, else six numbers), the six accelerations, the time to maximum velocity,
// the smoothing time (a mode byte; odd: a fraction of the time to maximum velocity) and the sample
// time. Each number is a selector byte and its bytes (see Input::number).
#include "cablecell/compute/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace {

using cablecell::compute::TrajectoryPlan;
using cablecell::compute::Vec6;

// Sampling beyond this many samples is skipped to keep a run fast (planning is always done).
constexpr std::size_t kSampledAtMost = 20'000;

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8U)); }
  // Specials that planning must handle (zero, signed zero, denormals, the extremes, non-finite
  // values), small multiples of 1/256, decimal numbers over the whole exponent range, or raw bits.
  double number() {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    static constexpr double kSpecial[] = {0.0,
                                          -0.0,
                                          1.0,
                                          -1.0,
                                          0.5,
                                          1e-9,
                                          1e9,
                                          1e-300,
                                          -1e300,
                                          1e300,
                                          std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::min(),
                                          std::numeric_limits<double>::max(),
                                          -std::numeric_limits<double>::max(),
                                          kInf,
                                          std::numeric_limits<double>::quiet_NaN()};
    const std::uint8_t selector = byte();
    if (selector < 16) return kSpecial[selector];
    if (selector < 128) return static_cast<std::int16_t>(u16()) / 256.0;
    if (selector < 192) {
      const double mantissa = static_cast<std::int16_t>(u16()) / 1000.0;
      const int exponent = static_cast<std::int8_t>(byte()) * 330 / 128;  // about -330 to 327
      return mantissa * std::pow(10.0, exponent);
    }
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= std::uint64_t{byte()} << (8U * static_cast<unsigned>(k));
    double value = 0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

cablecell::model::Trajectory trajectory_from(Input& in) {
  cablecell::model::Trajectory t;
  t.id = "fuzz";
  t.blend = (in.byte() & 1U) != 0;
  const int count = in.byte() % 65;
  for (int k = 0; k < count; ++k) {
    const std::uint8_t mode = in.byte();
    Vec6 v = t.via_points.empty() ? Vec6::Zero() : Vec6(t.via_points.back());
    if (mode == 0 && !t.via_points.empty()) {
      // the same via point again: a zero-length segment
    } else if (mode == 1) {
      v[in.byte() % 6] = in.number();
    } else {
      for (int j = 0; j < 6; ++j) v[j] = in.number();
    }
    t.via_points.push_back(v);
  }
  for (int j = 0; j < 6; ++j) t.max_acceleration[j] = in.number();
  t.time_to_max_velocity = in.number();
  const std::uint8_t smoothing = in.byte();
  t.smoothing_time = (smoothing & 1U) != 0 ? t.time_to_max_velocity * (in.byte() / 255.0) : in.number();
  t.sample_time = in.number();
  return t;
}

[[noreturn]] void fail(const char* what, double detail = 0) {
  std::fprintf(stderr, "trajectory_fuzzer: %s (%.17g)\n", what, detail);
  std::abort();
}

void check_plan(const cablecell::model::Trajectory& t, const TrajectoryPlan& plan) {
  const auto& via = t.via_points;
  if (plan.segments.size() + 1 != via.size() || plan.via_times.size() != via.size()) {
    fail("a segment per pair of via points and a time per via point", static_cast<double>(via.size()));
  }
  const double duration = plan.duration();
  if (!std::isfinite(duration) || duration < 0) fail("duration", duration);
  if (plan.sample_count() > cablecell::compute::kMaxTrajectorySamples) {
    fail("more samples than kMaxTrajectorySamples", static_cast<double>(plan.sample_count()));
  }
  for (std::size_t k = 1; k < plan.via_times.size(); ++k) {
    if (!(plan.via_times[k] >= plan.via_times[k - 1])) fail("via times go back", plan.via_times[k]);
  }
  // at() looks segments up by their end: the ends must never decrease.
  for (std::size_t k = 1; k < plan.segments.size(); ++k) {
    if (!(plan.segments[k].end_time() >= plan.segments[k - 1].end_time())) {
      fail("segment ends go back", plan.segments[k].end_time());
    }
  }
  if (plan.at(duration).pose != via.back()) fail("the end is not the last via point");
  // Limits that allow a move far shorter than the clock's resolution where it starts (a/d beyond
  // the largest double, or a duration below the start time's last digit) make the platform jump
  // between its via points: there is no time at which it is at the first of them. Planning accepts
  // such limits; the exact via points are then checked only when every move takes time.
  const bool every_move_takes_time =
      std::all_of(plan.segments.begin(), plan.segments.end(),
                  [](const auto& g) { return g.from == g.to || g.end_time() > g.start_time; });
  if (!every_move_takes_time) return;
  if (plan.at(0.0).pose != via.front()) fail("the start is not the first via point");
  if (!t.blend) {
    for (std::size_t k = 0; k < via.size(); ++k) {
      const auto sample = plan.at(plan.via_times[k]);
      if (sample.pose != via[k]) fail("a stop misses its via point", static_cast<double>(k));
      if (!sample.velocity.isZero(0.0))
        fail("the platform does not stop at a via point", static_cast<double>(k));
    }
  }
}

void check_samples(const cablecell::model::Trajectory& t, std::size_t expected) {
  const auto sampled = cablecell::compute::sample_trajectory(t);
  if (!sampled.ok()) fail("a trajectory that plans does not sample");
  const auto& samples = sampled.value->samples;
  if (samples.size() != expected)
    fail("sample count differs from the plan's", static_cast<double>(samples.size()));
  const double duration = sampled.value->duration();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    if (!(s.time >= 0 && s.time <= duration)) fail("a sample outside the trajectory", s.time);
    if (i > 0 && !(s.time > samples[i - 1].time)) fail("samples out of time order", s.time);
    if (!s.pose.allFinite() || !s.velocity.allFinite() || !s.acceleration.allFinite() ||
        !s.angular_velocity.allFinite() || !s.angular_acceleration.allFinite()) {
      fail("a non-finite sample at", s.time);
    }
  }
  if (samples.back().time != duration) fail("the last sample is not at the end", samples.back().time);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  auto t = trajectory_from(in);
  const auto planned = cablecell::compute::plan_trajectory(t);
  if (!planned.ok()) {
    if (planned.problems.empty()) fail("a refusal must say why");
    if (planned.value) fail("a refused plan must not be returned");
    return 0;
  }
  check_plan(t, *planned.value);
  std::size_t count = planned.value->sample_count();
  if (count > kSampledAtMost) {
    // Sample it anyway at a coarser time step the input picks.
    t.sample_time = planned.value->duration() / (1 + in.u16() % kSampledAtMost);
    const auto coarser = cablecell::compute::plan_trajectory(t);
    if (!coarser.ok()) return 0;
    count = coarser.value->sample_count();
    if (count > kSampledAtMost) return 0;
  }
  check_samples(t, count);
  return 0;
}
