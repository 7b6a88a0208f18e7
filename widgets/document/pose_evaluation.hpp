// SPDX-License-Identifier: GPL-3.0-or-later
// Cable tensions at the pose shown and the current r, for the 3D view and the tension chart:
// analysis::evaluate_pose with its defaults (static equilibrium with the performance set's
// angular velocity and external wrench, the cell's cable model), in the words the view shows.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <vector>

namespace cablecell::widgets {

struct PoseEvaluation {
  enum class Status { NotComputed, Feasible, Infeasible };
  Status status = Status::NotComputed;
  QString message;                  // why not computed, or which cables conflict
  std::vector<double> tension;      // chord tension τ per cable (N); empty unless Feasible
  std::vector<double> tension_min;  // per cable (N), from its cable type
  std::vector<double> tension_max;
  std::uint32_t conflict_mask = 0;  // bit i: cable i cannot meet its limits (Infeasible)
  double margin = 0;                // N, distance of τ to the nearest limit
  // The platform stiffness indices (docs/method.md, "Stiffness"); only when Feasible and
  // computed here (a trajectory sample shown in playback has none): the smallest eigenvalue of
  // the scaled metric (N/m), the largest displacement (m) under the reference force and rotation
  // (rad) under the reference moment, and the same in words.
  bool has_stiffness = false;
  double stiffness_min_eigenvalue = 0;
  double stiffness_displacement = 0;
  double stiffness_rotation = 0;
  QString stiffness;
};

PoseEvaluation evaluate_pose(const model::Cell& cell, const compute::ParameterVector& r,
                             const compute::Pose& pose);

}  // namespace cablecell::widgets
