// SPDX-License-Identifier: GPL-3.0-or-later
// The designer's trajectory analysis of the paper cell, for widget and render tests. The whole
// report takes seconds in unoptimised builds, so each test program computes it once.
#pragma once

#include "paper_cell.hpp"
#include "widgets/analysis/trajectory_analysis.hpp"

#include <memory>

namespace cablecell::testing {

inline const std::shared_ptr<const analysis::TrajectoryAnalysis>& paper_analysis() {
  static const std::shared_ptr<const analysis::TrajectoryAnalysis> analysis = [] {
    compute::NullProgress progress;
    return analysis::analyse_trajectory(paper_cell(), {}, {}, progress, {});
  }();
  return analysis;
}

}  // namespace cablecell::testing
