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
