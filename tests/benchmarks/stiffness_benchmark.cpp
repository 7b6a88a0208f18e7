// SPDX-License-Identifier: GPL-3.0-or-later
// The platform stiffness of the paper cell's 8 cables at one pose: the 6 x 6 matrix K for each
// cable model, and the indices (the scaled metric's eigenvalues, K⁻¹ under the reference wrench).
// Target: K and its indices within 1 µs for 8 cables (straight and hefty). Figures go to
// docs/performance.md ("Stiffness").
#include "../support/paper_cell.hpp"
#include "cablecell/analysis/jobs.hpp"
#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/stiffness.hpp"

#include <benchmark/benchmark.h>

#include <array>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

struct Setup {
  CellGeometry geometry{testing::paper_cell()};
  ParameterVector r = ParameterVector::Constant(4, 4.0);
  Pose pose{Vec3(1.0, -1.5, 1.2), Vec3(0.0, testing::deg(-5), testing::deg(30))};
  CableVector tension = CableVector(8);
  CableChords chords;
  Setup() {
    tension << 5000, 15000, 6500, 13500, 8000, 12000, 9500, 11000;
    chords = cable_chords(geometry, r, pose);
  }
};

void BM_StiffnessMatrix8Cables(benchmark::State& state, CableModel model) {
  const Setup s;
  for (auto _ : state) {
    PlatformStiffness k = platform_stiffness(s.geometry, s.chords, s.pose, s.tension, model);
    benchmark::DoNotOptimize(k);
  }
}
BENCHMARK_CAPTURE(BM_StiffnessMatrix8Cables, straight, CableModel::Straight);
BENCHMARK_CAPTURE(BM_StiffnessMatrix8Cables, hefty, CableModel::Hefty);
BENCHMARK_CAPTURE(BM_StiffnessMatrix8Cables, catenary, CableModel::Catenary);

// The catenary with the solutions cable_state() already found for these tensions.
void BM_StiffnessMatrix8CablesCatenaryReused(benchmark::State& state) {
  const Setup s;
  std::array<CatenarySolution, kMaxCables> solutions{};
  (void)cable_state(s.geometry, s.chords, s.tension, CableModel::Catenary, &solutions);
  for (auto _ : state) {
    PlatformStiffness k =
        platform_stiffness(s.geometry, s.chords, s.pose, s.tension, CableModel::Catenary, &solutions);
    benchmark::DoNotOptimize(k);
  }
}
BENCHMARK(BM_StiffnessMatrix8CablesCatenaryReused);

void BM_StiffnessIndices(benchmark::State& state) {
  const Setup s;
  const Mat6 k = platform_stiffness(s.geometry, s.chords, s.pose, s.tension, CableModel::Hefty).matrix;
  const double lc = characteristic_length(s.geometry.anchors());
  for (auto _ : state) {
    StiffnessIndices i = stiffness_indices(k, lc);
    benchmark::DoNotOptimize(i);
  }
}
BENCHMARK(BM_StiffnessIndices);

// What one pose costs a performance-set sweep: K and its indices.
void BM_StiffnessAtOnePose8Cables(benchmark::State& state, CableModel model) {
  const Setup s;
  const double lc = characteristic_length(s.geometry.anchors());
  for (auto _ : state) {
    const PlatformStiffness k = platform_stiffness(s.geometry, s.chords, s.pose, s.tension, model);
    StiffnessIndices i = stiffness_indices(k.matrix, lc);
    benchmark::DoNotOptimize(i);
  }
}
BENCHMARK_CAPTURE(BM_StiffnessAtOnePose8Cables, straight, CableModel::Straight);
BENCHMARK_CAPTURE(BM_StiffnessAtOnePose8Cables, hefty, CableModel::Hefty);

// What `cablecell feasibility` adds: the paper cell's 144 poses at rest, r = (3, 3, 3, 3) m,
// hefty cables, each pose's tension distribution, cable state, stiffness and indices.
void BM_PerformanceSetStiffness(benchmark::State& state) {
  const analysis::Workcell workcell(testing::paper_cell());
  const ParameterVector r = ParameterVector::Constant(4, 3.0);
  compute::NullProgress progress;
  for (auto _ : state) {
    analysis::PerformanceStiffness s =
        analysis::check_performance_stiffness(workcell, r, CableModel::Hefty, progress);
    benchmark::DoNotOptimize(s);
  }
  state.counters["per_pose"] =
      benchmark::Counter(static_cast<double>(workcell.evaluator().cases().poses.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PerformanceSetStiffness)->Unit(benchmark::kMillisecond);

}  // namespace
