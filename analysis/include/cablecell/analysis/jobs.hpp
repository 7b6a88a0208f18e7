// SPDX-License-Identifier: GPL-3.0-or-later
// The jobs a user runs on a workcell, the same for the command line and the designer. Each
// reports progress to a sink, stops when its stop token asks and returns its result by value.
#pragma once

#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/offline.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/stiffness.hpp"
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/compute/trajectory_optimum.hpp"

#include <cstddef>
#include <limits>
#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::analysis {

// One configuration over the whole discretised performance set (paper IV.C.1).
compute::FeasibilityReport check_performance_set(const Workcell& workcell, const compute::ParameterVector& r,
                                                 const compute::FeasibilityOptions& options,
                                                 compute::ProgressSink& progress, std::stop_token stop = {});

// The platform stiffness over the performance set's poses (docs/method.md, "Stiffness"): at
// each pose the static case of `cablecell tensions` (no acceleration, the set's angular velocity
// and external wrench), and the worst index over the poses with a feasible tension distribution.
struct PerformanceStiffness {
  std::size_t pose_count = 0;
  std::size_t evaluated = 0;           // poses with a feasible static tension distribution
  std::size_t unstable = 0;            // of those, poses whose stiffness is not positive definite
  double characteristic_length = 1.0;  // L_c (m)
  compute::ReferenceWrench reference;
  // Smallest eigenvalue of the scaled metric over the poses (N/m), and the pose (index into
  // PerformanceCases::poses, -1 when no pose was evaluated).
  double min_eigenvalue = std::numeric_limits<double>::infinity();
  int min_eigenvalue_pose = -1;
  // Largest displacement (m) and rotation (rad) under the reference force and moment.
  double max_displacement = 0;
  int max_displacement_pose = -1;
  double max_rotation = 0;
  int max_rotation_pose = -1;
  bool complete = true;  // false when stopped
};
PerformanceStiffness check_performance_stiffness(const Workcell& workcell, const compute::ParameterVector& r,
                                                 model::CableModel cable_model,
                                                 compute::ProgressSink& progress, std::stop_token stop = {});

// The box B_r = [r_min, r_max] (paper eq. 8).
compute::BoundsResult find_bounds(const Workcell& workcell, const compute::BoundsOptions& options,
                                  compute::ProgressSink& progress, std::stop_token stop = {});

// The bounds, then the offline optimum r_opt in them over the boundary poses (paper eq. 11-12).
struct OfflineStudy {
  compute::BoundsResult bounds;
  compute::OfflineResult offline;  // message says why not when the bounds are not certified
};
OfflineStudy find_offline_optimum(const Workcell& workcell, const AnalysisOptions& options,
                                  compute::ProgressSink& progress, std::stop_token stop = {});

// The trajectory's own offline optimum in [lower, upper]: the fixed configuration that minimises
// `criterion` along `trajectory` with the options' cable model and energy mode, every sample
// feasible, the `seeds` tried beside the search's grid. A bad input (an empty box, a trajectory
// without samples) gives !ok with the message that names it, not an exception.
compute::TrajectoryOptimum trajectory_optimum_in_box(
    const Workcell& workcell, const compute::SampledTrajectory& trajectory,
    const compute::ParameterVector& lower, const compute::ParameterVector& upper,
    const AnalysisOptions& options, compute::TrajectoryCriterion criterion,
    std::vector<compute::ParameterVector> seeds, compute::ProgressSink& progress, std::stop_token stop = {});

// The bounds, the offline optimum r_opt over the boundary poses, then the trajectory's own
// offline optimum in B_r (r_opt a seed), with the criterion at r_min and r_opt beside it.
struct TrajectoryOptimumStudy {
  bool ok = false;
  bool bad_input = false;  // the trajectory is unknown, cannot be sampled or leaves the performance set
  std::string message;     // why not, naming the field and value, when !ok
  std::string trajectory_id;
  compute::BoundsResult bounds;
  compute::OfflineResult offline;
  compute::SampledTrajectory trajectory;
  compute::TrajectoryOptimum optimum;
  compute::TrajectoryCriterionValue at_r_min;  // the criterion along the trajectory at r_min
  compute::TrajectoryCriterionValue at_r_opt;  // and at r_opt
};
// An empty `trajectory_id` takes the cell's first trajectory; an unknown one, or one that cannot be
// sampled or leaves the performance set, gives !ok before the bound search.
TrajectoryOptimumStudy find_trajectory_optimum(const Workcell& workcell, const std::string& trajectory_id,
                                               const AnalysisOptions& options,
                                               compute::TrajectoryCriterion criterion,
                                               compute::ProgressSink& progress, std::stop_token stop = {});

}  // namespace cablecell::analysis
