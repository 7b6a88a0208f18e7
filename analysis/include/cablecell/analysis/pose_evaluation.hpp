// SPDX-License-Identifier: GPL-3.0-or-later
// The tensions of one configuration at one pose, the same for `cablecell tensions` and the
// designer's view: the motion defaults to static equilibrium with the performance set's angular
// velocity and external wrench (the cell's values), and the cable model to the cell's; each can
// be set instead.
#pragma once

#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/stiffness.hpp"
#include "cablecell/compute/tension_distribution.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <optional>
#include <vector>

namespace cablecell::analysis {

struct PoseOptions {
  std::optional<model::CableModel> cable_model;       // default: the cell's /analysis setting
  std::optional<compute::Vec3> acceleration;          // default: none (m/s²)
  std::optional<compute::Vec3> angular_acceleration;  // default: none (rad/s²)
  std::optional<compute::Vec3> angular_velocity;      // default: /performance/angular_velocity
  std::optional<compute::Vec6> external_wrench;       // default: /performance/external_wrench
};

// Per cable, from its cable type (0 where the type is unknown).
struct TensionLimits {
  std::vector<double> min;  // N
  std::vector<double> max;
};
TensionLimits tension_limits(const model::Cell& cell);

struct PoseEvaluation {
  model::CableModel cable_model = model::CableModel::Hefty;
  compute::Motion motion;  // what the options made of the cell's values
  compute::CableChords chords;
  compute::TensionDistribution distribution;
  compute::WrenchMatrix wrench_matrix;
  compute::Vec6 required_wrench = compute::Vec6::Zero();
  compute::CableLoading loading;
  compute::CableState state;  // at both ends, lengths and sag; only when feasible
  TensionLimits limits;
  // The platform stiffness at these tensions with the same cable model, and its indices
  // (docs/method.md, "Stiffness"); only when feasible. The indices scale rotations by
  // characteristic_length and measure the platform against reference (the motion's external
  // wrench where it has a force or a moment, 1 kN and 1 kN m otherwise).
  std::optional<compute::PlatformStiffness> stiffness;
  std::optional<compute::StiffnessIndices> stiffness_indices;
  double characteristic_length = 1.0;  // L_c (m)
  compute::ReferenceWrench reference;
  [[nodiscard]] bool feasible() const { return distribution.feasible(); }
};

// Throws std::invalid_argument when r does not have one value per parameter.
PoseEvaluation evaluate_pose(const Workcell& workcell, const compute::ParameterVector& r,
                             const compute::Pose& pose, const PoseOptions& options = {});
// Without a workcell: only the geometry is built (no obstacle mesh is read), so that a pose can be
// evaluated on every edit. Throws std::invalid_argument as CellGeometry does.
PoseEvaluation evaluate_pose(const model::Cell& cell, const compute::ParameterVector& r,
                             const compute::Pose& pose, const PoseOptions& options = {});

}  // namespace cablecell::analysis
