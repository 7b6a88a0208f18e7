// SPDX-License-Identifier: GPL-3.0-or-later
// Tension distribution on the paper cell (docs/paper-cell.md) at the poses of its
// discretised performance set: 144 position-orientation pairs x 64 acceleration cases, r = 4 m.
// Run with --benchmark_repetitions=9 --benchmark_report_aggregates_only=true for medians.
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/dynamics.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/tension_distribution.hpp"
#include "cablecell/compute/wrench_matrix.hpp"

#include "../support/paper_cell.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <random>
#include <span>
#include <vector>

namespace {

using namespace cablecell;
using namespace cablecell::compute;

struct Case {
  int pose = 0;
  Vec6 wrench;
  bool feasible = false;
};

struct Fixture {
  CellGeometry geometry;
  ParameterVector r;
  std::vector<Pose> poses;
  std::vector<CableChords> chords;
  std::vector<WrenchMatrix> w;
  std::vector<Case> cases;  // 64 per pose, in pose order
  CableVector tmin, tmax;

  explicit Fixture(int cables = 8) : geometry(testing::paper_cell()) {
    r = ParameterVector::Constant(4, 4.0);
    tmin = geometry.tension_min();
    tmax = geometry.tension_max();
    const double xs[] = {-4, 0, 4}, ys[] = {-5, -1, 3}, zs[] = {0, 2.5};
    const double tys[] = {-5, 0}, tzs[] = {0, 70.0 / 3, 140.0 / 3, 70};
    for (double x : xs)
      for (double y : ys)
        for (double z : zs)
          for (double ty : tys)
            for (double tz : tzs) {
              Pose p;
              p.position = Vec3(x, y, z);
              p.angles = Vec3(0, testing::deg(ty), testing::deg(tz));
              poses.push_back(p);
            }
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      CablePoints exits = geometry.exit_points(r);
      CablePoints anchors = geometry.anchors();
      if (cables != 8) {
        // Other cable counts: keep the first cables or add random ones on the ceiling.
        CablePoints e(3, cables), a(3, cables);
        for (int i = 0; i < cables; ++i) {
          e.col(i) = i < 8 ? Vec3(exits.col(i)) : Vec3(10 * u(rng), 7 * u(rng), 6.3);
          a.col(i) = i < 8 ? Vec3(anchors.col(i)) : Vec3(u(rng), u(rng), 1 + u(rng));
        }
        exits = e;
        anchors = a;
      }
      chords.push_back(cable_chords(exits, anchors, poses[k]));
      w.push_back(wrench_matrix(chords.back()));
      const Mat3 rot = rotation_matrix(poses[k].angles);
      TensionSolver solver;
      solver.factor(w.back());
      for (int c = 0; c < 64; ++c) {
        Motion m;
        m.acceleration = Vec3((c & 1) ? 0.7 : -0.7, (c & 2) ? 0.7 : -0.7, (c & 4) ? 0.7 : -0.7);
        m.angular_acceleration = Vec3((c & 8) ? 0.7 : -0.7, (c & 16) ? 0.7 : -0.7, (c & 32) ? 0.7 : -0.7);
        Case cs;
        cs.pose = static_cast<int>(k);
        cs.wrench = required_wrench(geometry.platform(), rot, m);
        cs.feasible = solver.solve(cs.wrench, tmin.head(cables).eval(), tmax.head(cables).eval()).feasible();
        cases.push_back(cs);
      }
    }
    if (cables != 8) {
      tmin = CableVector::Constant(cables, 100.0);
      tmax = CableVector::Constant(cables, 31000.0);
    }
  }

  std::vector<int> select(int which) const {  // 0 all, 1 feasible, 2 infeasible
    std::vector<int> out;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (which == 0 || (which == 1) == cases[i].feasible) out.push_back(static_cast<int>(i));
    }
    return out;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// Whole call, W built from the chords of the pose: wrench_matrix + factor + solve.
void BM_WholeCall(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<int> ids = f.select(static_cast<int>(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) {
    const Case& c = f.cases[static_cast<std::size_t>(ids[k])];
    const WrenchMatrix w = wrench_matrix(f.chords[static_cast<std::size_t>(c.pose)]);
    benchmark::DoNotOptimize(distribute_tensions(w, c.wrench, f.tmin, f.tmax));
    k = (k + 1) % ids.size();
  }
  state.counters["cases"] = static_cast<double>(ids.size());
}
BENCHMARK(BM_WholeCall)->Arg(1)->Arg(2)->Arg(0)->ArgName("feasible1_infeasible2_all0");

// Whole call from the pose: chords (exit points, anchors in the world) + W + factor + solve.
void BM_WholeCallFromPose(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<int> ids = f.select(1);
  std::size_t k = 0;
  for (auto _ : state) {
    const Case& c = f.cases[static_cast<std::size_t>(ids[k])];
    const WrenchMatrix w =
        wrench_matrix(cable_chords(f.geometry, f.r, f.poses[static_cast<std::size_t>(c.pose)]));
    benchmark::DoNotOptimize(distribute_tensions(w, c.wrench, f.tmin, f.tmax));
    k = (k + 1) % ids.size();
  }
}
BENCHMARK(BM_WholeCallFromPose);

void BM_Factor(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t k = 0;
  TensionSolver solver;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.factor(f.w[k]));
    benchmark::ClobberMemory();
    k = (k + 1) % f.w.size();
  }
}
BENCHMARK(BM_Factor);

// Per wrench with W factored: the 64 acceleration cases of each pose (time per case).
void BM_SolvePerWrench(benchmark::State& state) {
  const Fixture& f = fixture();
  const int which = static_cast<int>(state.range(0));
  std::vector<TensionSolver> solvers(f.w.size());
  for (std::size_t k = 0; k < f.w.size(); ++k) solvers[k].factor(f.w[k]);
  const std::vector<int> ids = f.select(which);
  std::size_t k = 0;
  for (auto _ : state) {
    const Case& c = f.cases[static_cast<std::size_t>(ids[k])];
    benchmark::DoNotOptimize(solvers[static_cast<std::size_t>(c.pose)].solve(c.wrench, f.tmin, f.tmax));
    k = (k + 1) % ids.size();
  }
}
BENCHMARK(BM_SolvePerWrench)->Arg(1)->Arg(2)->Arg(0)->ArgName("feasible1_infeasible2_all0");

// Per wrench with W factored, the 64 acceleration cases of each pose in order (all 9216 cases),
// cold or warm-started with one PolygonHint per pose (how the feasibility report solves them).
template <bool Summary, bool Warm>
void BM_PoseSequence(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<TensionSolver> solvers(f.w.size());
  for (std::size_t k = 0; k < f.w.size(); ++k) solvers[k].factor(f.w[k]);
  std::size_t k = 0;
  PolygonHint hint;
  PolygonHint* const use = Warm ? &hint : nullptr;
  std::uint64_t hits = 0, solves = 0, repairs = 0;
  for (auto _ : state) {
    const Case& c = f.cases[k];
    if (k % 64 == 0) {
      hits += hint.hits();
      solves += hint.hits() + hint.misses();
      repairs += hint.repairs();
      hint = PolygonHint();
    }
    const TensionSolver& solver = solvers[static_cast<std::size_t>(c.pose)];
    if constexpr (Summary) {
      benchmark::DoNotOptimize(solver.summarise(c.wrench, f.tmin, f.tmax, use));
    } else {
      benchmark::DoNotOptimize(solver.solve(c.wrench, f.tmin, f.tmax, use));
    }
    k = (k + 1) % f.cases.size();
  }
  if (Warm) {
    state.counters["hit_rate"] =
        static_cast<double>(hits) / static_cast<double>(std::max<std::uint64_t>(solves, 1));
    // The misses decided by the shorter walk from the most recent cycle.
    state.counters["repair_rate"] =
        static_cast<double>(repairs) / static_cast<double>(std::max<std::uint64_t>(solves - hits, 1));
  }
}
BENCHMARK(BM_PoseSequence<false, true>)->Name("BM_SolvePerWrenchHinted");
BENCHMARK(BM_PoseSequence<true, true>)->Name("BM_SummarisePerWrenchHinted");
BENCHMARK(BM_PoseSequence<false, false>)->Name("BM_SolvePerWrenchSequence");
BENCHMARK(BM_PoseSequence<true, false>)->Name("BM_SummarisePerWrenchSequence");

// The 64 acceleration cases of each pose in one call (TensionSolver::summarise() or solve() of a
// span), a fresh hint per pose; the time per case is the "per_case" counter. Order 0: the
// fixture's (the linear acceleration's x sign changes fastest); 1: the feasibility report's
// (discretise(): the angular acceleration's z sign fastest).
template <bool Summary>
void BM_PerWrenchBatch(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<TensionSolver> solvers(f.w.size());
  for (std::size_t k = 0; k < f.w.size(); ++k) solvers[k].factor(f.w[k]);
  std::vector<Vec6> wrenches;
  for (std::size_t k = 0; k < f.cases.size(); ++k) {
    std::size_t c = k % 64;
    if (state.range(0) == 1) {  // six bits reversed
      std::size_t r = 0;
      for (int b = 0; b < 6; ++b) r |= ((c >> b) & 1U) << (5 - b);
      c = r;
    }
    wrenches.push_back(f.cases[k - k % 64 + c].wrench);
  }
  std::array<TensionSummary, 64> summaries;
  std::vector<TensionDistribution> distributions(64);
  std::size_t pose = 0;
  std::uint64_t hits = 0, solves = 0;
  for (auto _ : state) {
    PolygonHint hint;
    const auto these = std::span<const Vec6>(wrenches).subspan(64 * pose, 64);
    if constexpr (Summary) {
      solvers[pose].summarise(these, f.tmin, f.tmax, summaries, &hint);
      benchmark::DoNotOptimize(summaries);
    } else {
      solvers[pose].solve(these, f.tmin, f.tmax, distributions, &hint);
      benchmark::DoNotOptimize(distributions.data());
      benchmark::ClobberMemory();
    }
    hits += hint.hits();
    solves += 64;
    pose = (pose + 1) % f.w.size();
  }
  state.counters["per_case"] =
      benchmark::Counter(64, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["hit_rate"] =
      static_cast<double>(hits) / static_cast<double>(std::max<std::uint64_t>(solves, 1));
}
BENCHMARK(BM_PerWrenchBatch<true>)->Name("BM_SummarisePerWrenchBatch")->Arg(0)->Arg(1)->ArgName("order");
BENCHMARK(BM_PerWrenchBatch<false>)->Name("BM_SolvePerWrenchBatch")->Arg(0)->Arg(1)->ArgName("order");

// Yes/no only.
void BM_FeasiblePerWrench(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<TensionSolver> solvers(f.w.size());
  for (std::size_t k = 0; k < f.w.size(); ++k) solvers[k].factor(f.w[k]);
  const std::vector<int> ids = f.select(static_cast<int>(state.range(0)));
  std::size_t k = 0;
  for (auto _ : state) {
    const Case& c = f.cases[static_cast<std::size_t>(ids[k])];
    benchmark::DoNotOptimize(solvers[static_cast<std::size_t>(c.pose)].feasible(c.wrench, f.tmin, f.tmax));
    k = (k + 1) % ids.size();
  }
}
BENCHMARK(BM_FeasiblePerWrench)->Arg(1)->Arg(2)->Arg(0)->ArgName("feasible1_infeasible2_all0");

// The general method for other cable counts (6: direct; 10: the dual active-set QP).
void BM_GeneralWholeCall(benchmark::State& state) {
  static const Fixture f6(6), f10(10);
  const Fixture& f = state.range(0) == 6 ? f6 : f10;
  const std::vector<int> ids = f.select(state.range(1) == 1 ? 1 : 2);
  if (ids.empty()) {
    state.SkipWithError("no such cases");
    return;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const Case& c = f.cases[static_cast<std::size_t>(ids[k])];
    benchmark::DoNotOptimize(
        distribute_tensions(f.w[static_cast<std::size_t>(c.pose)], c.wrench, f.tmin, f.tmax));
    k = (k + 1) % ids.size();
  }
  state.counters["cases"] = static_cast<double>(ids.size());
}
BENCHMARK(BM_GeneralWholeCall)
    ->Args({10, 1})
    ->Args({10, 2})
    ->Args({6, 2})
    ->ArgNames({"m", "feasible1_infeasible2"});

}  // namespace
