// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/pose_evaluation.hpp"

#include "cablecell/compute/dynamics.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/wrench_matrix.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace cablecell::analysis {
namespace {

PoseEvaluation evaluate(const compute::CellGeometry& geometry, const model::Cell& cell,
                        const compute::ParameterVector& r, const compute::Pose& pose,
                        const PoseOptions& options) {
  if (r.size() != geometry.parameter_count()) {
    throw std::invalid_argument(std::to_string(r.size()) + " parameter values for " +
                                std::to_string(geometry.parameter_count()) + " parameters");
  }
  PoseEvaluation out;
  out.limits = tension_limits(cell);
  out.cable_model = options.cable_model.value_or(cell.analysis.cable_model);
  out.motion.acceleration = options.acceleration.value_or(compute::Vec3::Zero());
  out.motion.angular_acceleration = options.angular_acceleration.value_or(compute::Vec3::Zero());
  out.motion.angular_velocity = options.angular_velocity.value_or(cell.performance.angular_velocity);
  out.motion.external_wrench = options.external_wrench.value_or(cell.performance.external_wrench);
  compute::PoseTensions solved = compute::solve_pose(geometry, r, pose, out.motion, out.cable_model);
  out.chords = std::move(solved.chords);
  out.distribution = std::move(solved.distribution);
  out.wrench_matrix = compute::wrench_matrix(out.chords);
  out.required_wrench =
      compute::required_wrench(geometry.platform(), compute::rotation_matrix(pose.angles), out.motion);
  out.loading = compute::cable_loading(geometry, out.chords, out.cable_model);
  out.characteristic_length = compute::characteristic_length(geometry.anchors());
  out.reference = compute::reference_wrench(out.motion.external_wrench);
  if (out.distribution.feasible()) {
    // The catenary's solutions serve the stiffness too (empty ones start nothing warm).
    std::array<compute::CatenarySolution, compute::kMaxCables> catenary{};
    out.state =
        compute::cable_state(geometry, out.chords, out.distribution.tension, out.cable_model, &catenary);
    out.stiffness = compute::platform_stiffness(geometry, out.chords, pose, out.distribution.tension,
                                                out.cable_model, &catenary);
    out.stiffness_indices =
        compute::stiffness_indices(out.stiffness->matrix, out.characteristic_length, out.reference);
  }
  return out;
}

}  // namespace

TensionLimits tension_limits(const model::Cell& cell) {
  TensionLimits limits;
  for (const auto& cable : cell.cables) {
    const model::CableType* type = cell.find_cable_type(cable.type);
    limits.min.push_back(type ? type->tension_min : 0.0);
    limits.max.push_back(type ? type->tension_max : 0.0);
  }
  return limits;
}

PoseEvaluation evaluate_pose(const Workcell& workcell, const compute::ParameterVector& r,
                             const compute::Pose& pose, const PoseOptions& options) {
  return evaluate(workcell.geometry(), workcell.cell(), r, pose, options);
}

PoseEvaluation evaluate_pose(const model::Cell& cell, const compute::ParameterVector& r,
                             const compute::Pose& pose, const PoseOptions& options) {
  const compute::CellGeometry geometry(cell);
  return evaluate(geometry, cell, r, pose, options);
}

}  // namespace cablecell::analysis
