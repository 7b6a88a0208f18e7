// SPDX-License-Identifier: GPL-3.0-or-later
// Maps of the feasible region on the paper cell: the 64 x 64 map of r1 x r4 over their whole
// ranges (r2 = r3 = 3.3 m, near the certified box's centre) on two cores (wall time) and on one,
// and one point's worst case. Targets in docs/performance.md.
#include "cablecell/compute/feasibility_map.hpp"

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

void map_64(benchmark::State& state, std::size_t threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  auto& s = setup();
  const ParameterVector fixed = testing::parameters({0, 3.3, 3.3, 0});
  const MapAxis x{0, 0, 8, 64};
  const MapAxis y{3, 0, 8, 64};
  std::size_t feasible = 0;
  for (auto _ : state) {
    NullProgress progress;
    const FeasibilityMap map = feasibility_map(s.evaluator, fixed, x, y, {}, progress);
    feasible = 0;
    for (const WorstCase& w : map.points) feasible += w.feasible() ? 1U : 0U;
    benchmark::DoNotOptimize(feasible);
  }
  state.counters["points"] = 64 * 64;
  state.counters["feasible_points"] = static_cast<double>(feasible);
  state.counters["per_point"] = benchmark::Counter(
      64 * 64, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Map64x64TwoCores(benchmark::State& state) { map_64(state, 2); }
BENCHMARK(BM_Map64x64TwoCores)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

void BM_Map64x64OneCore(benchmark::State& state) { map_64(state, 1); }
BENCHMARK(BM_Map64x64OneCore)->Unit(benchmark::kSecond)->Iterations(1);

// One point, feasible (every case solved within the limits) and infeasible (most cases need the
// least widening).
void BM_WorstCase(benchmark::State& state) {
  auto& s = setup();
  const double v = state.range(0) == 0 ? 3.0 : 4.0;
  const ParameterVector r = testing::parameters({v, 3.3, 3.3, v});
  for (auto _ : state) benchmark::DoNotOptimize(worst_case(s.evaluator, r, MapOptions{}));
}
BENCHMARK(BM_WorstCase)->ArgName("infeasible")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
