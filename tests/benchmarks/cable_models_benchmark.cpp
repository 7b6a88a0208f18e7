// SPDX-License-Identifier: GPL-3.0-or-later
// Cable models for the paper cell's 8 cables at one pose: the catenary solve (warm and cold
// start) and the hefty loading. Figures go to docs/performance.md ("Cable models").
#include "../support/paper_cell.hpp"
#include "cablecell/compute/cable_models.hpp"

#include <benchmark/benchmark.h>

#include <array>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

struct Setup {
  CellGeometry geometry{testing::paper_cell()};
  ParameterVector r = ParameterVector::Constant(4, 4.0);
  CableVector tension = CableVector(8);
  Setup() { tension << 5000, 15000, 6500, 13500, 8000, 12000, 9500, 11000; }
  [[nodiscard]] CableChords chords(double dx) const {
    Pose p;
    p.position = Vec3(1.0 + dx, -1.5, 1.2);
    p.angles = Vec3(0.0, testing::deg(-5), testing::deg(30));
    return cable_chords(geometry, r, p);
  }
};

// Along a trajectory each pose warm-starts from the previous one: alternate two poses 5 mm
// apart (the online step Δr), each solve starting from the other's solutions.
void BM_CatenaryWarm8Cables(benchmark::State& state) {
  const Setup s;
  const std::array<CableChords, 2> chords{s.chords(0.0), s.chords(0.005)};
  std::array<CatenarySolution, kMaxCables> solutions{};
  (void)cable_state(s.geometry, chords[1], s.tension, CableModel::Catenary, &solutions);
  std::size_t k = 0;
  for (auto _ : state) {
    CableState st = cable_state(s.geometry, chords[k], s.tension, CableModel::Catenary, &solutions);
    benchmark::DoNotOptimize(st);
    k ^= 1u;
  }
  int iterations = 0;
  for (int i = 0; i < 8; ++i) iterations += solutions[static_cast<std::size_t>(i)].iterations;
  state.counters["newton_iterations_per_cable"] = iterations / 8.0;
}
BENCHMARK(BM_CatenaryWarm8Cables);

// End tensions, lengths and sag of the 8 cables from a cold start (catenary: closed form +
// stretch, then Newton; hefty: closed form).
void BM_CableState8Cables(benchmark::State& state, CableModel model) {
  const Setup s;
  const CableChords chords = s.chords(0.0);
  for (auto _ : state) {
    CableState st = cable_state(s.geometry, chords, s.tension, model);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK_CAPTURE(BM_CableState8Cables, catenary_cold, CableModel::Catenary);
BENCHMARK_CAPTURE(BM_CableState8Cables, hefty, CableModel::Hefty);

void BM_HeftyLoading8Cables(benchmark::State& state) {
  const Setup s;
  const CableChords chords = s.chords(0.0);
  for (auto _ : state) {
    CableLoading loading = cable_loading(s.geometry, chords, CableModel::Hefty);
    benchmark::DoNotOptimize(loading);
  }
}
BENCHMARK(BM_HeftyLoading8Cables);

// One cable, for scale: 12.5 m across, 5.4 m down, 6 kN horizontal.
void BM_SolveCatenaryOneCableCold(benchmark::State& state) {
  for (auto _ : state) {
    CatenarySolution c = solve_catenary(12.5, -5.4, 6000.0, 3.3955, 6.59e6);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_SolveCatenaryOneCableCold);

}  // namespace
