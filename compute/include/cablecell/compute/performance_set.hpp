// SPDX-License-Identifier: GPL-3.0-or-later
// The discretised performance set (paper IV.B, V): every combination of the sampled positions,
// orientations, linear and angular accelerations. Interference depends on the poses only.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <vector>

namespace cablecell::compute {

struct PerformanceCases {
  std::vector<Pose> poses;      // positions x orientations (paper: 18 x 8 = 144)
  std::vector<Motion> motions;  // accelerations x angular accelerations (paper: 8 x 8 = 64)
  [[nodiscard]] std::size_t case_count() const { return poses.size() * motions.size(); }
};

PerformanceCases discretise(const model::PerformanceSet& set);

// Poses whose position lies on the boundary of the position box (every orientation of each),
// used as the equilibrium poses of offline reconfiguration (paper IV.D.1).
std::vector<Pose> boundary_poses(const model::PerformanceSet& set);

}  // namespace cablecell::compute
