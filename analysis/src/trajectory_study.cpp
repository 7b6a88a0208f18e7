// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/trajectory_study.hpp"

#include "cablecell/analysis/jobs.hpp"

#include "cablecell/compute/performance_set.hpp"
#include "cablecell/compute/trajectory_check.hpp"
#include "trajectory_lookup.hpp"

#include <chrono>
#include <cmath>
#include <utility>

namespace cablecell::analysis {

using namespace compute;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Relative saving (a - b) / a; 0 when a is not a positive finite energy.
double saving(double a, double b) {
  return a > 0 && std::isfinite(a) && std::isfinite(b) ? (a - b) / a : 0.0;
}

}  // namespace

const char* to_string(StudyStatus status) {
  switch (status) {
    case StudyStatus::Complete:
      return "complete";
    case StudyStatus::Infeasible:
      return "infeasible";
    case StudyStatus::BadInput:
      return "bad input";
    case StudyStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

const TrajectoryEnergy& energy_of(const TrajectoryStudy& study, Strategy strategy) {
  switch (strategy) {
    case Strategy::FixedAtRMin:
      return study.at_r_min;
    case Strategy::FixedAtROpt:
      return study.at_r_opt;
    case Strategy::Online:
      break;
  }
  return study.online.energy;
}

TrajectoryStudy study_trajectory(const Workcell& workcell, const std::string& trajectory_id,
                                 const AnalysisOptions& options, ProgressSink& progress,
                                 std::stop_token stop) {
  const model::Cell& cell = workcell.cell();
  const auto wall = Clock::now();
  TrajectoryStudy study;
  study.cell_id = cell.id;
  study.options = options;
  auto finish = [&](StudyStatus status, std::string message) {
    study.status = status;
    study.message = std::move(message);
    study.seconds.total = since(wall);
    return study;
  };

  std::string missing;
  const model::Trajectory* trajectory = find_study_trajectory(cell, trajectory_id, missing);
  if (trajectory == nullptr) return finish(StudyStatus::BadInput, std::move(missing));
  study.trajectory_id = trajectory->id;

  // The trajectory first: a bad one is bad input, found before minutes of bound search.
  auto start = Clock::now();
  auto sampled = sample_trajectory(*trajectory);
  study.seconds.trajectory = since(start);
  if (!sampled.ok()) {
    const auto index = static_cast<std::size_t>(trajectory - cell.trajectories.data());
    std::string why = "trajectory '" + trajectory->id + "' cannot be sampled:";
    for (const auto& p : sampled.problems) {
      why += " /trajectories/" + std::to_string(index) + p.pointer + ": " + p.value + " — " + p.message + ";";
    }
    return finish(StudyStatus::BadInput, why);
  }
  study.trajectory = std::move(*sampled.value);

  const CellGeometry& geometry = workcell.geometry();
  if (geometry.parameter_count() == 0) {
    return finish(StudyStatus::BadInput,
                  "the cell has no reconfiguration parameters (/parameters is empty): no bounds, optimum or "
                  "reconfiguration to compute");
  }
  study.parameter_ids = geometry.parameter_ids();
  study.cable_ids = geometry.cable_ids();
  const InterferenceChecker& interference = workcell.interference();
  // A trajectory outside the performance set would run where the bounds promise nothing.
  const TrajectoryCheck check = check_trajectory(cell, study.trajectory, &interference);
  if (!check.ok()) {
    return finish(StudyStatus::BadInput,
                  "trajectory '" + trajectory->id + "' " + to_string(check.fault) + ": " + check.message);
  }
  const FeasibilityEvaluator& evaluator = workcell.evaluator();

  // Bounds B_r (paper eq. 8).
  start = Clock::now();
  study.bounds = find_bounds(evaluator, options.bounds, progress, stop);
  study.seconds.bounds = since(start);
  study.seconds.upper_bounds = study.bounds.seconds_upper;
  if (study.bounds.status == BoundsStatus::Cancelled)
    return finish(StudyStatus::Cancelled, "cancelled during the bound search");
  if (!study.bounds.certified()) {
    return finish(StudyStatus::Infeasible,
                  std::string("no bounds: ") + to_string(study.bounds.status) +
                      " (no configuration is feasible over the whole performance set)");
  }

  // Offline optimum r_opt over the boundary poses (paper eq. 11-12, 17).
  start = Clock::now();
  study.offline =
      optimise_offline(geometry, boundary_poses(cell.performance), study.bounds.lower, study.bounds.upper,
                       options.offline, progress, stop, options.bounds.tolerance);
  study.seconds.offline = since(start);
  if (stop.stop_requested()) return finish(StudyStatus::Cancelled, "cancelled during offline optimisation");
  if (!study.offline.ok)
    return finish(StudyStatus::Infeasible, "offline optimisation failed: " + study.offline.message);

  // Energies with the configuration fixed at r_min and at r_opt.
  progress.stage("energy at r_min and r_opt");
  start = Clock::now();
  study.at_r_min = energy_at_fixed_configuration(geometry, study.trajectory, study.bounds.lower,
                                                 options.cable_model, options.mode, "r_min");
  progress.progress(0.5);
  study.at_r_opt = energy_at_fixed_configuration(geometry, study.trajectory, study.offline.r_opt,
                                                 options.cable_model, options.mode, "r_opt");
  if (study.bounds.search_lower.size() == study.bounds.lower.size() &&
      (study.bounds.search_lower - study.bounds.lower).cwiseAbs().maxCoeff() > 0) {
    study.at_search_r_min =
        energy_at_fixed_configuration(geometry, study.trajectory, study.bounds.search_lower,
                                      options.cable_model, options.mode, "search r_min");
  }
  progress.progress(1.0);
  study.seconds.fixed_energies = since(start);

  // The trajectory's own offline optimum in B_r, never worse than r_opt (a seed) when r_opt is
  // feasible along it.
  if (options.trajectory_optimum) {
    start = Clock::now();
    study.trajectory_optimum =
        trajectory_optimum_in_box(workcell, study.trajectory, study.bounds.lower, study.bounds.upper, options,
                                  TrajectoryCriterion::Energy, {study.offline.r_opt}, progress, stop);
    study.seconds.trajectory_optimum = since(start);
    if (study.trajectory_optimum.cancelled)
      return finish(StudyStatus::Cancelled, "cancelled during the trajectory's offline optimum");
  }

  // Online reconfiguration from r_opt (paper V.B).
  const OnlineOptions online = options.online(study.bounds.lower, study.bounds.upper, &interference);
  start = Clock::now();
  study.online = reconfigure_online(geometry, study.trajectory, study.offline.r_opt, online, progress, stop);
  study.seconds.online = since(start);
  study.seconds.online_sample_median = study.online.median_sample_seconds;
  study.seconds.online_sample_max = study.online.max_sample_seconds;
  if (study.online.cancelled)
    return finish(StudyStatus::Cancelled, "cancelled during online reconfiguration");

  const double e_min = study.at_r_min.total, e_opt = study.at_r_opt.total, e_on = study.online.energy.total;
  study.saving_offline = saving(e_min, e_opt);
  study.saving_online = saving(e_opt, e_on);
  study.ordering_holds = e_min > e_opt && e_opt > e_on;
  if (study.trajectory_optimum.ok)
    study.saving_trajectory_optimum = saving(e_opt, study.trajectory_optimum.energy.total);

  std::string infeasible;
  for (const auto* e : {&study.at_r_min, &study.at_r_opt, &study.online.energy}) {
    if (!e->feasible) infeasible += (infeasible.empty() ? "" : "; ") + e->label + ": " + e->message;
  }
  if (options.trajectory_optimum && !study.trajectory_optimum.ok) {
    infeasible += (infeasible.empty() ? "" : "; ") + std::string("trajectory optimum: ") +
                  study.trajectory_optimum.message;
  }
  if (!infeasible.empty()) return finish(StudyStatus::Infeasible, infeasible);
  return finish(StudyStatus::Complete, "");
}

TrajectoryStudy study_trajectory(const model::Cell& cell, const std::filesystem::path& folder,
                                 const std::string& trajectory_id, const AnalysisOptions& options,
                                 ProgressSink& progress, std::stop_token stop) {
  const auto wall = Clock::now();
  try {
    const Workcell workcell(cell, folder);
    return study_trajectory(workcell, trajectory_id, options, progress, stop);
  } catch (const WorkcellError& e) {
    TrajectoryStudy study;
    study.cell_id = cell.id;
    study.options = options;
    study.status = StudyStatus::BadInput;
    study.message = e.what();
    study.seconds.total = since(wall);
    return study;
  }
}

}  // namespace cablecell::analysis
