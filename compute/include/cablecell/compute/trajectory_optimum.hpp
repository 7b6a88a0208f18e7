// SPDX-License-Identifier: GPL-3.0-or-later
// The offline optimum for a given trajectory (the application the paper's conclusion names for
// its offline method): the one configuration r in a box [lower, upper], fixed for the whole
// trajectory, that minimises a criterion over the trajectory's samples, every sample
// wrench-feasible at its own motion.
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/model/cell.hpp"

#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace cablecell::compute {

enum class TrajectoryCriterion {
  Energy,         // E_Σ(r) = Σ_s E_on(s) with r fixed (eq. 18-19), in the chosen energy mode
  SumOfTensions,  // Σ_s Σ_i τ_i(r, X(s)): the paper's f (eq. 11) summed over the samples (N)
};
// "energy", "tensions": the names the command line reads and report.json writes.
const char* to_string(TrajectoryCriterion criterion);
// The criterion of that name; false when `name` is neither.
bool trajectory_criterion_from_string(std::string_view name, TrajectoryCriterion& criterion);

// How the optimum is searched. The criterion is not convex in r, so a coarse grid over the box
// comes first (its corners r_min and r_max included), then local solves from its best points and
// the seeds, then a derivative-free cross-check. Every sample's tension distribution must be
// feasible, its tensions at least `tension_margin` from their limits: the optimisers see this as
// the inequality constraint g(r) = tension_margin - min_s margin_s(r) <= 0 (margin as
// TensionDistribution::margin: the smallest distance of the tensions to their limits, negative by
// how far the least-violating tensions miss them), and the answer is the best point evaluated
// that meets it.
struct TrajectoryOptimumOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  TrajectoryCriterion criterion = TrajectoryCriterion::Energy;
  EnergyMode mode = EnergyMode::Absolute;  // for the energy criterion, and the energy reported
  int grid_points = 4;                     // per parameter, lower and upper included (>= 2)
  int max_grid_size = 1024;                // fewer points per parameter when p is large (>= 1)
  int starts = 3;                          // local solves (LD_SLSQP) from the best distinct points
  int max_evaluations = 300;               // criterion evaluations per NLopt run
  bool cross_check = true;                 // also solve with derivative-free LN_COBYLA
  // Every sample's tensions at least this far inside their limits (N); with 0 none may lie beyond
  // a limit, not even by the kTensionTolerance that a feasible distribution allows.
  double tension_margin = 0;
  // Configurations tried beside the grid and as starts (the offline optimum r_opt): the answer is
  // never worse than any feasible seed. Seeds outside the box are clamped into it.
  std::vector<ParameterVector> seeds;
  // When set, the answer is also interference-free at every sample (the certified box promises
  // that only at the performance set's grid poses). Checking every candidate would cost a full
  // interference pass per criterion evaluation, so only the best is checked; when it interferes,
  // the next best evaluated configurations are, in order of value, at most
  // kMaxInterferenceCandidates of them.
  const InterferenceChecker* interference = nullptr;
};
inline constexpr int kMaxInterferenceCandidates = 64;

struct TrajectoryOptimum {
  bool ok = false;
  bool cancelled = false;
  std::string message;  // why not, when !ok
  TrajectoryCriterion criterion = TrajectoryCriterion::Energy;
  EnergyMode mode = EnergyMode::Absolute;
  ParameterVector lower, upper;       // the box searched
  ParameterVector r;                  // the optimum (when ok)
  double value = 0;                   // the criterion at r: J for energy, N for tensions
  TrajectoryEnergy energy;            // energy_at_fixed_configuration at r (label "trajectory optimum")
  double sum_of_tensions = 0;         // Σ_s Σ_i τ_i at r (N)
  double tension_margin = 0;          // min_s margin_s at r (N), >= options.tension_margin
  bool interference_checked = false;  // every sample interference-free at r (options.interference)
  int interference_rejected = 0;      // better configurations rejected for interfering on the way
  double interference_margin = 0;     // min_s clearance at r (m), when checked
  int grid_points = 0;                // per parameter, as used
  int grid_size = 0;                  // grid points evaluated
  int grid_feasible = 0;              // of which every sample is feasible
  ParameterVector grid_best_r;        // the grid's best feasible point (empty when none)
  double grid_best_value = 0;
  ParameterVector local_r;  // the best local solve's answer (LD_SLSQP)
  double local_value = 0;
  std::string optimiser_status;   // NLopt's result code for that solve
  ParameterVector cross_check_r;  // LN_COBYLA's answer (empty without the cross-check)
  double cross_check_value = 0;
  std::string cross_check_status;
  int evaluations = 0;  // whole-trajectory criterion evaluations, all steps
  double seconds = 0;
};

// The criterion at r over every sample (used by the search; exposed for tests and callers that
// compare). `margin` gets min_s margin_s, `first_infeasible` the first sample whose tensions
// cannot be met (-1 when none).
struct TrajectoryCriterionValue {
  double value = 0;
  double margin = 0;
  int first_infeasible = -1;
  [[nodiscard]] bool feasible() const { return first_infeasible < 0; }
};
TrajectoryCriterionValue trajectory_criterion(const CellGeometry& geometry,
                                              const SampledTrajectory& trajectory, const ParameterVector& r,
                                              model::CableModel cable_model, TrajectoryCriterion criterion,
                                              EnergyMode mode);

// Throws std::invalid_argument naming the field and value for a box of the wrong size, with a
// non-finite bound or with lower > upper (an empty box), for a trajectory without samples, and for
// grid_points < 2, max_grid_size < 1, starts < 0, max_evaluations < 1, a tension_margin below 0
// and a seed of the wrong size. A box in which no
// evaluated configuration keeps every sample feasible gives !ok and a message naming the best
// one's first infeasible sample.
TrajectoryOptimum optimise_for_trajectory(const CellGeometry& geometry, const SampledTrajectory& trajectory,
                                          const ParameterVector& lower, const ParameterVector& upper,
                                          const TrajectoryOptimumOptions& options, ProgressSink& progress,
                                          std::stop_token stop = {});

}  // namespace cablecell::compute
