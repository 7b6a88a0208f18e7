// SPDX-License-Identifier: GPL-3.0-or-later
// Offline reconfiguration (paper IV.D.1, eq. 11-12, 17): the configuration in B_r that is best
// for the sum of cable tensions over the boundary poses, by the global criterion method. The
// same method takes the platform's compliance as the per-pose index instead (the paper's "other
// criteria such as the stiffness at the mobile platform").
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::compute {

struct OfflineOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  model::OfflineCriterion criterion = model::OfflineCriterion::Tensions;  // f of each pose
  int max_evaluations = 2000;                                             // per NLopt run
  bool cross_check = true;  // also solve step 2 with derivative-free BOBYQA
};

struct OfflineResult {
  bool ok = false;
  std::string message;      // why not, when !ok
  ParameterVector r_opt;    // minimiser of F over B_r
  double criterion = 0;     // F(r_opt), eq. 12
  std::vector<Pose> poses;  // the boundary (equilibrium) poses
  model::OfflineCriterion pose_criterion = model::OfflineCriterion::Tensions;  // what f is
  std::vector<double> f_opt;            // f(r_opt) at each pose (N, or m/N for compliance)
  std::vector<double> f_star;           // f(r_k*) at each pose
  std::vector<ParameterVector> r_star;  // per-pose optimum r_k*
  double f_sum_opt = 0;                 // Σ_k f(r_opt)
  bool on_upper_bounds = false;         // r_opt == r_max within `tolerance` (paper eq. 20)
  double distance_to_upper = 0;         // max_k |r_opt,k - r_max,k|
  ParameterVector cross_check_r;        // BOBYQA's answer
  double cross_check_criterion = 0;
  std::string optimiser_status;  // NLopt's result code for step 2
  int evaluations = 0;           // criterion evaluations, all steps
  double seconds = 0;
};

OfflineResult optimise_offline(const CellGeometry& geometry, const std::vector<Pose>& poses,
                               const ParameterVector& lower, const ParameterVector& upper,
                               const OfflineOptions& options, ProgressSink& progress,
                               std::stop_token stop = {}, double tolerance = 1e-3);

// f(r) at one static pose: the sum of the chord tensions of the tension distribution, or
// +infinity when the pose is not wrench-feasible at r.
double sum_of_tensions(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                       model::CableModel cable_model);

// f(r) for the compliance criterion: 1 / λ_min (m/N) of the platform's stiffness at the static
// tension distribution, rotations scaled by the characteristic length (stiffness_indices());
// +infinity when the pose is not wrench-feasible at r or the platform is not stable there.
double softest_compliance(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                          model::CableModel cable_model);

// The per-pose index `criterion` names.
double offline_index(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                     const OfflineOptions& options);

}  // namespace cablecell::compute
