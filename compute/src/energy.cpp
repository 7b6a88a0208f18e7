// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/energy.hpp"

#include "cablecell/compute/feasibility.hpp"

#include <cmath>
#include <string>

namespace cablecell::compute {

double sample_energy(const CableVector& tension, const CableVector& length_change, EnergyMode mode) {
  double e = 0;
  const Eigen::Index m = std::min(tension.size(), length_change.size());
  for (Eigen::Index i = 0; i < m; ++i) {
    const double t = tension[i];
    const double dl = length_change[i];
    switch (mode) {
      case EnergyMode::Absolute:
        e += t * std::abs(dl);
        break;
      // A shortening cable (dl < 0) is reeled in against its tension: the winch motors.
      case EnergyMode::Motoring:
        e += dl < 0 ? -t * dl : 0.0;
        break;
      case EnergyMode::Regenerative:
        e -= t * dl;
        break;
    }
  }
  return e;
}

Motion sample_motion(const TrajectorySample& sample) {
  Motion motion;
  motion.acceleration = sample.acceleration.head<3>();
  motion.angular_velocity = sample.angular_velocity;
  motion.angular_acceleration = sample.angular_acceleration;
  return motion;
}

std::string infeasible_sample_message(const TrajectorySample& sample, int index,
                                      const TensionDistribution& d) {
  std::string why;
  if (d.status == TensionStatus::RankDeficient) {
    why = "the wrench matrix is rank deficient";
  } else {
    why =
        "no cable tensions within the limits balance the platform (margin " + std::to_string(d.margin) + " N";
    if (d.conflict_mask != 0) {
      why += ", cables";
      for (int i = 0; i < kMaxCables; ++i) {
        if ((d.conflict_mask >> static_cast<unsigned>(i) & 1U) != 0) why += " " + std::to_string(i + 1);
      }
    }
    why += ")";
  }
  return "sample " + std::to_string(index) + " (t = " + std::to_string(sample.time) +
         " s) is infeasible: " + why;
}

TrajectoryEnergy energy_at_fixed_configuration(const CellGeometry& geometry,
                                               const SampledTrajectory& trajectory, const ParameterVector& r,
                                               model::CableModel cable_model, EnergyMode mode,
                                               std::string label) {
  TrajectoryEnergy out;
  out.label = std::move(label);
  out.mode = mode;
  out.samples.reserve(trajectory.samples.size());
  for (std::size_t s = 0; s < trajectory.samples.size(); ++s) {
    const auto& sample = trajectory.samples[s];
    const PoseTensions solved =
        solve_pose(geometry, r, sample.platform_pose(), sample_motion(sample), cable_model);
    SampleResult result;
    result.time = sample.time;
    result.r = r;
    result.tension = solved.distribution.tension;
    result.length = solved.chords.lengths;
    result.feasible = solved.distribution.feasible();
    if (s > 0 && result.feasible) {
      const CableVector change = result.length - out.samples.back().length;
      result.energy = sample_energy(result.tension, change, mode);
    }
    out.samples.push_back(result);
    if (!result.feasible) {
      out.feasible = false;
      out.first_infeasible = static_cast<int>(s);
      out.message = infeasible_sample_message(sample, static_cast<int>(s), solved.distribution);
      break;
    }
    out.total += result.energy;
  }
  return out;
}

}  // namespace cablecell::compute
