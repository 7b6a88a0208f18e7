// SPDX-License-Identifier: GPL-3.0-or-later
// Energy along a trajectory (paper eq. 18-19): E_on(s) = Σ_i τ_i(s) · Δl_i(s), counted in the
// chosen mode, for a fixed configuration or for configurations that change per sample.
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/tension_distribution.hpp"
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/model/cell.hpp"
#include "cablecell/model/names.hpp"

#include <string>
#include <vector>

namespace cablecell::compute {

using model::EnergyMode;
using model::to_string;  // the mode's name, shared with the file format

// Energy of one sample period for tensions τ and length changes Δl (m):
// Absolute Σ τ|Δl| (reeling in and paying out both cost), Motoring Σ τ·max(0, -Δl) (only
// reeling in against the tension), Regenerative Σ -τ·Δl (signed: paying out gives energy back).
double sample_energy(const CableVector& tension, const CableVector& length_change, EnergyMode mode);

struct SampleResult {
  double time = 0;
  ParameterVector r;
  CableVector tension;  // chord tension τ (N)
  CableVector length;   // chord length l (m)
  double energy = 0;    // E_on(s) for the period ending at this sample (0 for the first)
  bool feasible = true;
  double seconds = 0;  // time spent choosing r for this sample (online only)
};

struct TrajectoryEnergy {
  std::string label;  // "r_min", "r_opt", "online", ...
  EnergyMode mode = EnergyMode::Absolute;
  std::vector<SampleResult> samples;
  double total = 0;           // eq. 19
  bool feasible = true;       // every sample feasible
  int first_infeasible = -1;  // sample index, -1 when all feasible
  std::string message;        // why it stopped, when it did
};

// The motion that sets the required wrench at a trajectory sample: its linear acceleration,
// angular velocity and angular acceleration (no external wrench along a trajectory).
Motion sample_motion(const TrajectorySample& sample);

// "sample 12 (t = 0.12 s) is infeasible: ..." naming the conflicting cables (1-based).
std::string infeasible_sample_message(const TrajectorySample& sample, int index,
                                      const TensionDistribution& d);

// The energy with the configuration fixed at r for the whole trajectory. Every sample's chord
// tension comes from solve_pose (feasibility.hpp) with the sample's pose and motion; Δl_i(s) is
// the change of chord length l_i(s) - l_i(s-1), and sample s's energy uses the tension of
// sample s (the paper's τ_i(s), held over the period). Counting stops at the first infeasible
// sample: it is the last one in `samples` (feasible = false) and `total` sums those before it.
TrajectoryEnergy energy_at_fixed_configuration(const CellGeometry& geometry,
                                               const SampledTrajectory& trajectory, const ParameterVector& r,
                                               model::CableModel cable_model, EnergyMode mode,
                                               std::string label = {});

}  // namespace cablecell::compute
