// SPDX-License-Identifier: GPL-3.0-or-later
// A trajectory studied end to end (the method of Nguyen et al. 2014, V.A-V.B): bounds B_r, the
// offline optimum r_opt, the trajectory sampled, the energy with the configuration fixed at r_min
// and at r_opt, the trajectory's own offline optimum (the fixed r in B_r of least energy along
// it, the application the paper's conclusion names), online reconfiguration from r_opt, the
// saving rates and the time of each step.
#pragma once

#include "cablecell/analysis/strategy.hpp"
#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/offline.hpp"
#include "cablecell/compute/online.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/compute/trajectory_optimum.hpp"
#include "cablecell/model/cell.hpp"

#include <filesystem>
#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::analysis {

enum class StudyStatus {
  Complete,    // every step ran and every trajectory sample is feasible in all three cases
  Infeasible,  // no certified bounds, no offline optimum, or a trajectory sample infeasible
  BadInput,    // unknown trajectory, or a trajectory that cannot be sampled
  Cancelled
};
const char* to_string(StudyStatus status);

struct StudyTimes {
  double upper_bounds = 0;  // finding r_max (s)
  double bounds = 0;        // the whole bound search with certification (s)
  double offline = 0;
  double trajectory = 0;
  double fixed_energies = 0;        // both fixed-configuration energies
  double trajectory_optimum = 0;    // the trajectory's own offline optimum
  double online = 0;                // the whole online run
  double online_sample_median = 0;  // per sample
  double online_sample_max = 0;
  double total = 0;  // wall time of study_trajectory
};

struct TrajectoryStudy {
  StudyStatus status = StudyStatus::BadInput;
  std::string message;  // what went wrong, in words (empty when Complete)
  std::string cell_id;
  std::string trajectory_id;
  AnalysisOptions options;
  std::vector<std::string> parameter_ids;
  std::vector<std::string> cable_ids;
  compute::BoundsResult bounds;
  compute::OfflineResult offline;
  compute::SampledTrajectory trajectory;
  compute::TrajectoryEnergy at_r_min;  // E_OffM
  compute::TrajectoryEnergy at_r_opt;  // E_Offline
  // At the search's extreme lower configuration (paper eq. 8's r_min, before certification),
  // which the paper's E_OffM may mean when its box is not certified; empty when not computed.
  compute::TrajectoryEnergy at_search_r_min;
  // The fixed configuration in B_r of least energy along this trajectory (the study's energy
  // mode), every sample feasible; r_opt is one of its seeds.
  compute::TrajectoryOptimum trajectory_optimum;
  compute::OnlineResult online;          // E_Online
  double saving_offline = 0;             // (E_OffM - E_Offline) / E_OffM
  double saving_online = 0;              // (E_Offline - E_Online) / E_Offline
  double saving_trajectory_optimum = 0;  // (E_Offline - E_TrajectoryOptimum) / E_Offline
  bool ordering_holds = false;           // E_OffM > E_Offline > E_Online
  StudyTimes seconds;
  [[nodiscard]] bool complete() const { return status == StudyStatus::Complete; }
};

// The case that plays `strategy`: at_r_min, at_r_opt or online.energy.
const compute::TrajectoryEnergy& energy_of(const TrajectoryStudy& study, Strategy strategy);

// Runs every step; each later step needs the earlier ones, so the study stops at the first
// step that cannot go on and says why. An empty `trajectory_id` takes the cell's first trajectory.
TrajectoryStudy study_trajectory(const Workcell& workcell, const std::string& trajectory_id,
                                 const AnalysisOptions& options, compute::ProgressSink& progress,
                                 std::stop_token stop = {});
// The same from a cell and its folder: a cell that cannot be made ready (WorkcellError) gives a
// BadInput study that says why.
TrajectoryStudy study_trajectory(const model::Cell& cell, const std::filesystem::path& folder,
                                 const std::string& trajectory_id, const AnalysisOptions& options,
                                 compute::ProgressSink& progress, std::stop_token stop = {});

}  // namespace cablecell::analysis
