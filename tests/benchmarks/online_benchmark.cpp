// SPDX-License-Identifier: GPL-3.0-or-later
// Online reconfiguration per sample (target: median <= 0.2 ms on one core) and the whole paper
// report (target: <= 10 s wall on the 2-core machine). Figures in docs/performance.md.
#include "cablecell/analysis/trajectory_study.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/online.hpp"

#include "../support/paper_cell.hpp"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>

namespace {

using namespace cablecell;
using namespace cablecell::compute;
using cablecell::analysis::analysis_options;
using cablecell::analysis::study_trajectory;
using cablecell::analysis::TrajectoryStudy;

// The paper report once, for its bounds, r_opt and trajectory.
const TrajectoryStudy& paper_report() {
  static const TrajectoryStudy report = [] {
    const auto cell = testing::paper_cell();
    NullProgress progress;
    return study_trajectory(cell, {}, "", analysis_options(cell), progress);
  }();
  return report;
}

// The whole paper trajectory online from r_opt with interference checks; the counters give the
// per-sample time measured inside reconfigure_online (steady_clock), median and max.
void BM_OnlineReconfigurationPaperTrajectoryOneCore(benchmark::State& state) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const auto& report = paper_report();
  if (report.bounds.lower.size() == 0 || !report.offline.ok) {
    state.SkipWithError(("paper report incomplete: " + report.message).c_str());
    return;
  }
  const auto cell = testing::paper_cell();
  const CellGeometry geometry(cell);
  const InterferenceChecker interference(cell, geometry);
  OnlineOptions options;
  options.cable_model = report.options.cable_model;
  options.mode = report.options.mode;
  options.step = report.options.online_step;
  options.iterations = static_cast<int>(state.range(0));
  options.lower = report.bounds.lower;
  options.upper = report.bounds.upper;
  options.interference = &interference;
  NullProgress progress;
  double median = 0, worst = 0, total = 0;
  for (auto _ : state) {
    const auto result =
        reconfigure_online(geometry, report.trajectory, report.offline.r_opt, options, progress);
    median = result.median_sample_seconds;
    worst = std::max(worst, result.max_sample_seconds);
    total = result.energy.total;
    if (!result.energy.feasible) state.SkipWithError(result.energy.message.c_str());
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(report.trajectory.samples.size()));
  state.counters["median_sample_ms"] = median * 1e3;
  state.counters["max_sample_ms"] = worst * 1e3;
  state.counters["samples"] = static_cast<double>(report.trajectory.samples.size());
  state.counters["E_online_J"] = total;
}
BENCHMARK(BM_OnlineReconfigurationPaperTrajectoryOneCore)
    ->Arg(1)
    ->Arg(3)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond);

// Bounds, offline optimum, trajectory, both fixed energies, the trajectory's own optimum and
// online: the `cablecell report` run.
void BM_PaperReportWall(benchmark::State& state) {
  const auto cell = testing::paper_cell();
  const auto options = analysis_options(cell);
  for (auto _ : state) {
    NullProgress progress;
    const auto report = study_trajectory(cell, {}, "", options, progress);
    if (!report.complete()) state.SkipWithError(report.message.c_str());
    state.counters["bounds_s"] = report.seconds.bounds;
    state.counters["offline_s"] = report.seconds.offline;
    state.counters["trajectory_optimum_s"] = report.seconds.trajectory_optimum;
    state.counters["online_s"] = report.seconds.online;
    state.counters["E_OffM_J"] = report.at_r_min.total;
    state.counters["E_Offline_J"] = report.at_r_opt.total;
    state.counters["E_Online_J"] = report.online.energy.total;
  }
}
BENCHMARK(BM_PaperReportWall)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
