// SPDX-License-Identifier: GPL-3.0-or-later
// The trajectory a study follows: the one named, or the cell's first when no id is given.
#pragma once

#include "cablecell/model/cell.hpp"

#include <string>

namespace cablecell::analysis {

// Null, with `why` naming what is missing, when the cell has no such trajectory.
inline const model::Trajectory* find_study_trajectory(const model::Cell& cell, const std::string& id,
                                                      std::string& why) {
  if (id.empty()) {
    if (cell.trajectories.empty()) why = "the cell has no trajectory (/trajectories is empty)";
    return cell.trajectories.empty() ? nullptr : &cell.trajectories.front();
  }
  const model::Trajectory* found = cell.find_trajectory(id);
  if (found == nullptr) {
    std::string known;
    for (const auto& t : cell.trajectories) known += (known.empty() ? "" : ", ") + t.id;
    why = "no trajectory '" + id + "' in the cell (it has: " + (known.empty() ? "none" : known) + ")";
  }
  return found;
}

}  // namespace cablecell::analysis
