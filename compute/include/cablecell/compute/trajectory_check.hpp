// SPDX-License-Identifier: GPL-3.0-or-later
// Whether a sampled trajectory stays where the analysis holds: inside the performance set (the
// poses the bounds were certified for) and, for the platform's shape, inside the building and
// clear of the obstacles. A trajectory that does not is reported with its first bad sample.
#pragma once

#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/model/cell.hpp"

#include <string>

namespace cablecell::compute {

enum class TrajectoryFault { None, OutsidePerformanceSet, OutsideBuilding, HitsObstacle };
const char* to_string(TrajectoryFault fault);

struct TrajectoryCheck {
  TrajectoryFault fault = TrajectoryFault::None;
  int first_bad_sample = -1;  // index into the trajectory's samples, -1 when none
  double time = 0;            // of that sample (s)
  std::string message;        // "sample 412 (t = 4.12 s) leaves the performance set: x = ..."
  [[nodiscard]] bool ok() const { return fault == TrajectoryFault::None; }
};

// Positions and angles are compared with the performance set's ranges with a tolerance of
// 1e-9 m (rad), so a via point on the boundary is inside. `platform` (may be null) adds the
// building and obstacle checks of the platform's shape (InterferenceChecker::check_platform).
TrajectoryCheck check_trajectory(const model::Cell& cell, const SampledTrajectory& trajectory,
                                 const InterferenceChecker* platform);

}  // namespace cablecell::compute
