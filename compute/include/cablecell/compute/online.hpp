// Online reconfiguration (paper IV.D.2, eq. 13-16): along a trajectory, at every sample choose r
// in [r(s-1) - Δr, r(s-1) + Δr] ∩ B_r that minimises E_on(s), with a few optimiser iterations.
#pragma once

#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/progress.hpp"

#include <stop_token>

namespace cablecell::compute {

struct OnlineOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  EnergyMode mode = EnergyMode::Absolute;
  double step = 0.005;  // Δr per sample (m)
  int iterations = 3;   // optimiser iterations per sample
  ParameterVector lower, upper;  // B_r
  const InterferenceChecker* interference = nullptr;  // when set, every chosen r is interference-free
};

struct OnlineResult {
  TrajectoryEnergy energy;        // label "online"
  double median_sample_seconds = 0;
  double max_sample_seconds = 0;
  bool cancelled = false;
};

OnlineResult reconfigure_online(const CellGeometry& geometry, const SampledTrajectory& trajectory,
                                const ParameterVector& start, const OnlineOptions& options,
                                ProgressSink& progress, std::stop_token stop = {});

}  // namespace cablecell::compute
