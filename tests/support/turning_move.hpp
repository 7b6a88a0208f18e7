// SPDX-License-Identifier: GPL-3.0-or-later
// A 3 m move with a turn inside the paper's performance set, on the profile of the cell's first
// trajectory (the paper cell: 1.8 s, 181 samples): short enough for tests that solve every sample.
#pragma once

#include "cablecell/compute/trajectory.hpp"
#include "cablecell/model/cell.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>

namespace cablecell::testing {

inline compute::SampledTrajectory turning_move(const model::Cell& cell) {
  model::Trajectory t = cell.trajectories.front();
  model::ViaPoint a, b;
  a << -2.0, 0.0, 0.5, 0.0, 0.0, 0.0;
  b << 1.0, -2.0, 1.5, 0.0, deg(-5), deg(30);
  t.via_points = {a, b};
  auto sampled = compute::sample_trajectory(t);
  EXPECT_TRUE(sampled.ok());
  return *sampled.value;
}

}  // namespace cablecell::testing
