// SPDX-License-Identifier: GPL-3.0-or-later
// Every discretised pose of a cell's performance set, positions x orientations (paper cell:
// 18 x 8 = 144), in x, y, z, θy, θz loop order; θx stays 0 as in the paper. Shared by the
// interference tests and benchmarks.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <vector>

namespace cablecell::testing {

inline std::vector<compute::Pose> performance_poses(const model::Cell& cell) {
  const auto& p = cell.performance;
  std::vector<compute::Pose> poses;
  for (int ix = 0; ix < p.x.samples; ++ix)
    for (int iy = 0; iy < p.y.samples; ++iy)
      for (int iz = 0; iz < p.z.samples; ++iz)
        for (int ty = 0; ty < p.theta_y.samples; ++ty)
          for (int tz = 0; tz < p.theta_z.samples; ++tz) {
            compute::Pose pose;
            pose.position = compute::Vec3(p.x.value(ix), p.y.value(iy), p.z.value(iz));
            pose.angles = compute::Vec3(0, p.theta_y.value(ty), p.theta_z.value(tz));
            poses.push_back(pose);
          }
  return poses;
}

}  // namespace cablecell::testing
