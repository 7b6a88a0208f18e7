// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/jobs.hpp"

#include "trajectory_lookup.hpp"

#include "cablecell/analysis/pose_evaluation.hpp"
#include "cablecell/compute/performance_set.hpp"
#include "cablecell/compute/trajectory_check.hpp"

#include <stdexcept>
#include <string>
#include <utility>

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

compute::TrajectoryOptimum trajectory_optimum_in_box(
    const Workcell& workcell, const compute::SampledTrajectory& trajectory,
    const compute::ParameterVector& lower, const compute::ParameterVector& upper,
    const AnalysisOptions& options, compute::TrajectoryCriterion criterion,
    std::vector<compute::ParameterVector> seeds, compute::ProgressSink& progress, std::stop_token stop) {
  compute::TrajectoryOptimumOptions o;
  o.cable_model = options.cable_model;
  o.mode = options.mode;
  o.criterion = criterion;
  o.interference = &workcell.interference();
  for (auto& seed : seeds) {
    if (seed.size() == lower.size()) o.seeds.push_back(std::move(seed));
  }
  try {
    return compute::optimise_for_trajectory(workcell.geometry(), trajectory, lower, upper, o, progress, stop);
  } catch (const std::invalid_argument& e) {
    compute::TrajectoryOptimum out;
    out.criterion = criterion;
    out.mode = options.mode;
    out.lower = lower;
    out.upper = upper;
    out.message = e.what();
    return out;
  }
}

TrajectoryOptimumStudy find_trajectory_optimum(const Workcell& workcell, const std::string& trajectory_id,
                                               const AnalysisOptions& options,
                                               compute::TrajectoryCriterion criterion,
                                               compute::ProgressSink& progress, std::stop_token stop) {
  TrajectoryOptimumStudy out;
  const model::Cell& cell = workcell.cell();
  const model::Trajectory* trajectory = find_study_trajectory(cell, trajectory_id, out.message);
  if (trajectory == nullptr) {
    out.bad_input = true;
    return out;
  }
  out.trajectory_id = trajectory->id;
  const auto index = static_cast<std::size_t>(trajectory - cell.trajectories.data());
  auto sampled = compute::sample_trajectory(*trajectory);
  if (!sampled.ok()) {
    out.message = "trajectory '" + trajectory->id + "' cannot be sampled:";
    for (const auto& p : sampled.problems) {
      out.message +=
          " /trajectories/" + std::to_string(index) + p.pointer + ": " + p.value + " — " + p.message + ";";
    }
    out.bad_input = true;
    return out;
  }
  out.trajectory = std::move(*sampled.value);
  const compute::TrajectoryCheck check =
      compute::check_trajectory(cell, out.trajectory, &workcell.interference());
  if (!check.ok()) {
    out.message = "trajectory '" + trajectory->id + "' (/trajectories/" + std::to_string(index) + ") " +
                  compute::to_string(check.fault) + ": " + check.message;
    out.bad_input = true;
    return out;
  }

  const OfflineStudy offline = find_offline_optimum(workcell, options, progress, stop);
  out.bounds = offline.bounds;
  out.offline = offline.offline;
  if (stop.stop_requested()) {
    out.message = "cancelled";
    return out;
  }
  if (!out.bounds.certified()) {
    out.message = "no certified bounds: " + std::string(compute::to_string(out.bounds.status));
    return out;
  }
  std::vector<compute::ParameterVector> seeds;
  if (out.offline.ok) seeds.push_back(out.offline.r_opt);
  out.optimum = trajectory_optimum_in_box(workcell, out.trajectory, out.bounds.lower, out.bounds.upper,
                                          options, criterion, seeds, progress, stop);
  out.at_r_min = compute::trajectory_criterion(workcell.geometry(), out.trajectory, out.bounds.lower,
                                               options.cable_model, criterion, options.mode);
  if (out.offline.ok) {
    out.at_r_opt = compute::trajectory_criterion(workcell.geometry(), out.trajectory, out.offline.r_opt,
                                                 options.cable_model, criterion, options.mode);
  }
  out.ok = out.optimum.ok;
  if (!out.ok) out.message = out.optimum.message;
  return out;
}

}  // namespace cablecell::analysis
