// SPDX-License-Identifier: GPL-3.0-or-later
// Online reconfiguration (paper IV.D.2, eq. 13-16): along a trajectory, at every sample choose r
// in [r(s-1) - Δr, r(s-1) + Δr] ∩ B_r that minimises E_on(s), with a few optimiser iterations.
#pragma once

#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/progress.hpp"

#include <stop_token>

namespace cablecell::compute {

// At sample s ≥ 1 the objective is E_on(s)(r) = Σ_i τ_i(r, X(s)) φ(l_i(r, X(s)) - l_i(s-1)),
// τ and l from solve_pose (feasibility.hpp) with the sample's pose and motion, φ the mode's
// length cost (|Δl| for Absolute). NLopt's LD_LBFGS minimises it over the step box
// [r(s-1) - Δr, r(s-1) + Δr] ∩ B_r from r(s-1). |Δl| is smoothed to sqrt(Δl² + ε²) for the
// optimiser only; the exact E_on(s) is what is compared and reported. The gradient is analytic in
// the lengths (dl_i/dr = u_i·dA_i/dr, exit points affine in r) and takes dτ/dr from central
// differences kept inside the step box, by default once per sample at r(s-1) (τ hardly changes
// across a ±Δr box, and this term is ~1e-4 of the gradient).
//
// Guarantees at every sample: |r(s) - r(s-1)| ≤ Δr componentwise, r(s) ∈ B_r, the tension
// distribution is feasible at the sample's motion (and the pose interference-free when
// `interference` is set), and E_on(s)(r(s)) ≤ E_on(s)(r(s-1)) whenever staying put is feasible.
// When r(s-1) is infeasible at X(s), feasibility is restored first from the step box's face
// centres and corners; when nothing feasible is found, the result says so and stops there.
struct OnlineOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  EnergyMode mode = EnergyMode::Absolute;
  double step = 0.005;           // Δr per sample (m)
  int iterations = 3;            // optimiser iterations per sample (NLopt maxeval = online_max_evaluations)
  ParameterVector lower, upper;  // B_r; empty: the parameters' own limits
  const InterferenceChecker* interference = nullptr;  // when set, every chosen r is interference-free
  double smoothing = 1e-5;                            // ε of sqrt(Δl² + ε²) (m), for the gradient only
  double difference_step = 1e-5;                      // central-difference step for dτ/dr (m)
  bool tension_jacobian_each_evaluation = false;      // recompute dτ/dr at every evaluation (slower)
};

// NLopt counts evaluations, not iterations: one at the start point, then up to two per iteration
// (a first trial step and one backtrack of the line search), so 1 + 2·iterations.
int online_max_evaluations(int iterations);

struct OnlineResult {
  TrajectoryEnergy energy;           // label "online"
  double median_sample_seconds = 0;  // steady_clock time choosing r per sample (s ≥ 1)
  double max_sample_seconds = 0;
  bool cancelled = false;
};

// Throws std::invalid_argument naming the value for a start outside B_r, wrong sizes, a step
// <= 0 or iterations < 1.
OnlineResult reconfigure_online(const CellGeometry& geometry, const SampledTrajectory& trajectory,
                                const ParameterVector& start, const OnlineOptions& options,
                                ProgressSink& progress, std::stop_token stop = {});

}  // namespace cablecell::compute
