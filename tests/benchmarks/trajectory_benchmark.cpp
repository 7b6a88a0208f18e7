// SPDX-License-Identifier: GPL-3.0-or-later
// Sampling the paper trajectory (section V.B, 4181 samples at dt = 0.01 s), stopping and blended,
// and evaluating one sample. Figures in docs/performance.md ("Trajectory").
#include "cablecell/compute/trajectory.hpp"

#include "../support/paper_cell.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

model::Trajectory paper_trajectory(bool blend) {
  auto t = testing::paper_cell().trajectories.at(0);
  t.blend = blend;
  return t;
}

void sample_paper(benchmark::State& state, bool blend) {
  const auto t = paper_trajectory(blend);
  std::size_t samples = 0;
  double duration = 0;
  for (auto _ : state) {
    auto sampled = sample_trajectory(t);
    samples = sampled.value->samples.size();
    duration = sampled.value->duration();
    benchmark::DoNotOptimize(sampled);
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["duration_s"] = duration;
  state.counters["per_sample"] =
      benchmark::Counter(static_cast<double>(samples),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Planning included: validation, segment profiles and, when blending, the choice of overlaps.
void BM_SamplePaperTrajectoryStopping(benchmark::State& state) { sample_paper(state, false); }
void BM_SamplePaperTrajectoryBlended(benchmark::State& state) { sample_paper(state, true); }

void BM_PlanPaperTrajectoryBlended(benchmark::State& state) {
  const auto t = paper_trajectory(true);
  for (auto _ : state) benchmark::DoNotOptimize(plan_trajectory(t));
}

void BM_EvaluateOneSample(benchmark::State& state) {
  const auto plan = *plan_trajectory(paper_trajectory(false)).value;
  double time = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.at(time));
    time += 0.01;
    if (time > plan.duration()) time = 0;
  }
}

BENCHMARK(BM_SamplePaperTrajectoryStopping)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SamplePaperTrajectoryBlended)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanPaperTrajectoryBlended)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateOneSample)->Unit(benchmark::kNanosecond);

}  // namespace
