#include "cablecell/analysis/jobs.hpp"

#include "cablecell/analysis/pose_evaluation.hpp"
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

PerformanceStiffness check_performance_stiffness(const Workcell& workcell, const compute::ParameterVector& r,
                                                 model::CableModel cable_model,
                                                 compute::ProgressSink& progress, std::stop_token stop) {
  progress.stage("stiffness over the performance set");
  const auto& poses = workcell.evaluator().cases().poses;
  PerformanceStiffness out;
  out.pose_count = poses.size();
  PoseOptions options;
  options.cable_model = cable_model;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (stop.stop_requested()) {
      out.complete = false;
      break;
    }
    const PoseEvaluation e = evaluate_pose(workcell, r, poses[k], options);
    progress.progress(static_cast<double>(k + 1) / static_cast<double>(poses.size()));
    out.characteristic_length = e.characteristic_length;
    out.reference = e.reference;
    if (!e.stiffness_indices) continue;
    const compute::StiffnessIndices& s = *e.stiffness_indices;
    const int pose = static_cast<int>(k);
    ++out.evaluated;
    if (!s.stable) ++out.unstable;
    if (out.min_eigenvalue_pose < 0 || s.min_eigenvalue < out.min_eigenvalue) {
      out.min_eigenvalue = s.min_eigenvalue;
      out.min_eigenvalue_pose = pose;
    }
    if (out.max_displacement_pose < 0 || s.displacement > out.max_displacement) {
      out.max_displacement = s.displacement;
      out.max_displacement_pose = pose;
    }
    if (out.max_rotation_pose < 0 || s.rotation > out.max_rotation) {
      out.max_rotation = s.rotation;
      out.max_rotation_pose = pose;
    }
  }
  return out;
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
