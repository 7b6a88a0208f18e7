// SPDX-License-Identifier: GPL-3.0-or-later
// The reconfiguration analysis on the paper cell: one full feasibility check (9216 cases with
// interference), the bound search, the offline optimum. Targets in docs/performance.md.
#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/offline.hpp"

#include "../support/cell_analysis.hpp"
#include "../support/paper_cell.hpp"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

testing::CellAnalysis& setup() {
  static testing::CellAnalysis s(testing::paper_cell());
  return s;
}

ParameterVector paper_r(double v) {
  ParameterVector r(4);
  r.setConstant(v);
  return r;
}

// Full report (every case solved, margins, interference), one core.
void BM_FeasibilityFullReportOneCore(benchmark::State& state) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  auto& s = setup();
  const auto r = paper_r(3.0);  // feasible: every case is visited
  for (auto _ : state) benchmark::DoNotOptimize(s.evaluator.evaluate(r, FeasibilityOptions{}));
  state.counters["cases"] = 9216;
}
BENCHMARK(BM_FeasibilityFullReportOneCore)->Unit(benchmark::kMillisecond);

// Yes/no on a feasible configuration (every case must be visited), one core.
void BM_FeasibilityYesNoOneCore(benchmark::State& state) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  auto& s = setup();
  const auto r = paper_r(3.0);  // feasible: every case is visited
  for (auto _ : state) benchmark::DoNotOptimize(s.evaluator.feasible(r, model::CableModel::Hefty));
}
BENCHMARK(BM_FeasibilityYesNoOneCore)->Unit(benchmark::kMillisecond);

// What a pose and what a case cost, for the loader's estimate of a performance set's check time
// (model/src/validation.cpp): the paper cell with one motion at each of 20 x 20 x 5 x 2 x 4
// poses, and with 7^6 motions at one pose. Yes/no, one core, every case visited.
model::Cell paper_cell_sampled(int position_samples, int motion_samples) {
  model::Cell cell = testing::paper_cell();
  auto& p = cell.performance;
  for (model::Range* r : {&p.x, &p.y}) r->samples = position_samples;
  p.z.samples = position_samples > 1 ? 5 : 1;
  if (position_samples == 1) {
    p.x.max = p.x.min = 0;
    p.y.max = p.y.min = 0;
    p.z.max = p.z.min = 1;
    p.theta_y.samples = p.theta_z.samples = 1;
    p.theta_y.max = p.theta_y.min;
    p.theta_z.max = p.theta_z.min;
  }
  for (model::Range* r : {&p.acc_x, &p.acc_y, &p.acc_z, &p.alpha_x, &p.alpha_y, &p.alpha_z}) {
    r->samples = motion_samples;
    if (motion_samples == 1) r->min = r->max = 0;
  }
  return cell;
}

// Yes/no on `s` at r = 3 m, one core; `counter` is the time per case of the cell's set.
void yes_no_per_case(benchmark::State& state, const testing::CellAnalysis& s, const char* counter) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const auto r = paper_r(3.0);
  bool feasible = false;
  for (auto _ : state) benchmark::DoNotOptimize(feasible = s.evaluator.feasible(r, model::CableModel::Hefty));
  if (!feasible) state.SkipWithError("r = 3 m should be feasible on every case");
  state.counters[counter] =
      benchmark::Counter(static_cast<double>(s.cell.performance_case_count()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FeasibilityYesNoPerPose(benchmark::State& state) {
  static testing::CellAnalysis s(paper_cell_sampled(20, 1));  // one case a pose
  yes_no_per_case(state, s, "per_pose");
}
BENCHMARK(BM_FeasibilityYesNoPerPose)->Unit(benchmark::kMillisecond);

void BM_FeasibilityYesNoPerCase(benchmark::State& state) {
  static testing::CellAnalysis s(paper_cell_sampled(1, 7));
  yes_no_per_case(state, s, "per_case");
}
BENCHMARK(BM_FeasibilityYesNoPerCase)->Unit(benchmark::kMillisecond);

void BM_BoundsWithCertification(benchmark::State& state) {
  auto& s = setup();
  NullProgress progress;
  double upper_seconds = 0;
  for (auto _ : state) {
    const auto b = find_bounds(s.evaluator, BoundsOptions{}, progress);
    upper_seconds = b.seconds_upper;
    benchmark::DoNotOptimize(b);
  }
  state.counters["r_max_seconds"] = upper_seconds;
}
BENCHMARK(BM_BoundsWithCertification)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_OfflineOptimum(benchmark::State& state) {
  auto& s = setup();
  NullProgress progress;
  const auto b = find_bounds(s.evaluator, BoundsOptions{}, progress);
  const auto poses = boundary_poses(s.cell.performance);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        optimise_offline(s.geometry, poses, b.lower, b.upper, OfflineOptions{}, progress));
  }
}
BENCHMARK(BM_OfflineOptimum)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
