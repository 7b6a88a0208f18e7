// SPDX-License-Identifier: GPL-3.0-or-later
// The offline optimum for the paper trajectory (4181 samples) in the paper cell's certified box
// B_r, r_opt as a seed (target: <= 5 s wall on the 2-core machine), for both criteria, and one
// evaluation of the criterion along the trajectory. Figures in docs/performance.md.
#include "cablecell/analysis/jobs.hpp"
#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/trajectory_optimum.hpp"

#include "../support/paper_cell.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

// The box, r_opt and the trajectory, found once: only the trajectory optimum is timed.
struct PaperSetup {
  analysis::Workcell workcell{testing::paper_cell()};
  analysis::OfflineStudy offline;
  SampledTrajectory trajectory;
  PaperSetup() {
    NullProgress progress;
    offline = analysis::find_offline_optimum(workcell, workcell.options(), progress);
    trajectory = *sample_trajectory(workcell.cell().trajectories.front()).value;
  }
};

const PaperSetup& paper() {
  static const PaperSetup setup;
  return setup;
}

void optimum(benchmark::State& state, TrajectoryCriterion criterion) {
  const PaperSetup& p = paper();
  if (!p.offline.offline.ok) {
    state.SkipWithError(p.offline.offline.message.c_str());
    return;
  }
  TrajectoryOptimumOptions o;
  o.cable_model = p.workcell.options().cable_model;
  o.mode = p.workcell.options().mode;
  o.criterion = criterion;
  o.seeds = {p.offline.offline.r_opt};
  for (auto _ : state) {
    NullProgress progress;
    const TrajectoryOptimum t = optimise_for_trajectory(
        p.workcell.geometry(), p.trajectory, p.offline.bounds.lower, p.offline.bounds.upper, o, progress);
    if (!t.ok) state.SkipWithError(t.message.c_str());
    state.counters["evaluations"] = t.evaluations;
    state.counters["value"] = t.value;
    state.counters["energy_J"] = t.energy.total;
    state.counters["per_evaluation_ms"] = 1e3 * t.seconds / t.evaluations;
  }
}

void BM_TrajectoryOptimumPaperEnergyWall(benchmark::State& state) {
  optimum(state, TrajectoryCriterion::Energy);
}
void BM_TrajectoryOptimumPaperTensionsWall(benchmark::State& state) {
  optimum(state, TrajectoryCriterion::SumOfTensions);
}

// One whole-trajectory evaluation of the energy at r_opt, one thread.
void BM_TrajectoryCriterionPaperOneEvaluation(benchmark::State& state) {
  const PaperSetup& p = paper();
  const auto& options = p.workcell.options();
  for (auto _ : state) {
    benchmark::DoNotOptimize(trajectory_criterion(p.workcell.geometry(), p.trajectory,
                                                  p.offline.offline.r_opt, options.cable_model,
                                                  TrajectoryCriterion::Energy, options.mode));
  }
  state.counters["per_sample"] =
      benchmark::Counter(static_cast<double>(p.trajectory.samples.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_TrajectoryOptimumPaperEnergyWall)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_TrajectoryOptimumPaperTensionsWall)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_TrajectoryCriterionPaperOneEvaluation)->Unit(benchmark::kMillisecond);

}  // namespace
