#include "cablecell/analysis/jobs.hpp"

#include "cablecell/compute/performance_set.hpp"

#include <string>

namespace cablecell::analysis {

compute::FeasibilityReport check_performance_set(const Workcell& workcell, const compute::ParameterVector& r,
                                                 const compute::FeasibilityOptions& options,
                                                 compute::ProgressSink& progress, std::stop_token stop) {
  progress.stage("performance set");
  compute::FeasibilityReport report = workcell.evaluator().evaluate(r, options, stop);
  progress.progress(1.0);
  return report;
}

compute::BoundsResult find_bounds(const Workcell& workcell, const compute::BoundsOptions& options,
                                  compute::ProgressSink& progress, std::stop_token stop) {
  return compute::find_bounds(workcell.evaluator(), options, progress, stop);
}

OfflineStudy find_offline_optimum(const Workcell& workcell, const AnalysisOptions& options,
                                  compute::ProgressSink& progress, std::stop_token stop) {
  OfflineStudy out;
  out.bounds = find_bounds(workcell, options.bounds, progress, stop);
  if (!out.bounds.certified()) {
    out.offline.message = "no certified bounds: " + std::string(compute::to_string(out.bounds.status));
    return out;
  }
  out.offline = compute::optimise_offline(
      workcell.geometry(), compute::boundary_poses(workcell.cell().performance), out.bounds.lower,
      out.bounds.upper, options.offline, progress, stop, options.bounds.tolerance);
  return out;
}

}  // namespace cablecell::analysis
