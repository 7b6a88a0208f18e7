// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/performance_set.hpp"

namespace cablecell::compute {
namespace {

std::vector<double> values(const model::Range& r) {
  std::vector<double> v;
  for (int k = 0; k < std::max(r.samples, 1); ++k) v.push_back(r.value(k));
  return v;
}

bool on_boundary(const model::Range& r, double v) { return r.samples <= 1 || v == r.min || v == r.max; }

std::vector<Pose> poses_of(const model::PerformanceSet& s, bool boundary_only) {
  std::vector<Pose> poses;
  for (const double x : values(s.x)) {
    for (const double y : values(s.y)) {
      for (const double z : values(s.z)) {
        // A position is on the box's boundary when at least one coordinate is at its limit
        // (a one-sample axis is degenerate: every value is on its boundary).
        if (boundary_only && !(on_boundary(s.x, x) || on_boundary(s.y, y) || on_boundary(s.z, z))) continue;
        for (const double tx : values(s.theta_x)) {
          for (const double ty : values(s.theta_y)) {
            for (const double tz : values(s.theta_z)) poses.push_back(Pose{Vec3(x, y, z), Vec3(tx, ty, tz)});
          }
        }
      }
    }
  }
  return poses;
}

}  // namespace

PerformanceCases discretise(const model::PerformanceSet& s) {
  PerformanceCases cases;
  cases.poses = poses_of(s, false);
  for (const double ax : values(s.acc_x)) {
    for (const double ay : values(s.acc_y)) {
      for (const double az : values(s.acc_z)) {
        for (const double bx : values(s.alpha_x)) {
          for (const double by : values(s.alpha_y)) {
            for (const double bz : values(s.alpha_z)) {
              cases.motions.push_back(
                  Motion{Vec3(ax, ay, az), s.angular_velocity, Vec3(bx, by, bz), s.external_wrench});
            }
          }
        }
      }
    }
  }
  return cases;
}

std::vector<Pose> boundary_poses(const model::PerformanceSet& s) { return poses_of(s, true); }

}  // namespace cablecell::compute
