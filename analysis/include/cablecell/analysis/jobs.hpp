// The jobs a user runs on a workcell, the same for the command line and the designer. Each
// reports progress to a sink, stops when its stop token asks and returns its result by value.
#pragma once

#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/offline.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/stiffness.hpp"

#include <cstddef>
#include <limits>

#include <stop_token>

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

}  // namespace cablecell::analysis
