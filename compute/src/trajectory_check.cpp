// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/trajectory_check.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cablecell::compute {

namespace {

constexpr double kTolerance = 1e-9;

std::string number(double v) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.6g", v);
  return text.data();
}

std::string point_text(const Vec3& p) {
  return "(" + number(p.x()) + ", " + number(p.y()) + ", " + number(p.z()) + ") m";
}

struct Coordinate {
  const char* name;
  const char* field;  // in the cell file's /performance
  const model::Range model::PerformanceSet::*range;
  bool angle;
};
constexpr std::array<Coordinate, 6> kCoordinates{{{"x", "x", &model::PerformanceSet::x, false},
                                                  {"y", "y", &model::PerformanceSet::y, false},
                                                  {"z", "z", &model::PerformanceSet::z, false},
                                                  {"θx", "theta_x", &model::PerformanceSet::theta_x, true},
                                                  {"θy", "theta_y", &model::PerformanceSet::theta_y, true},
                                                  {"θz", "theta_z", &model::PerformanceSet::theta_z, true}}};

// Angles are read in degrees by people (DEVELOPERS.md), so messages give them in degrees.
std::string coordinate_text(const Coordinate& c, double value) {
  return c.angle ? number(value * 180.0 / std::numbers::pi) + "°" : number(value) + " m";
}

}  // namespace

const char* to_string(TrajectoryFault fault) {
  switch (fault) {
    case TrajectoryFault::None:
      return "none";
    case TrajectoryFault::OutsidePerformanceSet:
      return "outside the performance set";
    case TrajectoryFault::OutsideBuilding:
      return "outside the building";
    case TrajectoryFault::HitsObstacle:
      return "hits an obstacle";
  }
  return "unknown";
}

TrajectoryCheck check_trajectory(const model::Cell& cell, const SampledTrajectory& trajectory,
                                 const InterferenceChecker* platform) {
  TrajectoryCheck out;
  const auto& set = cell.performance;
  for (std::size_t s = 0; s < trajectory.samples.size(); ++s) {
    const TrajectorySample& sample = trajectory.samples[s];
    const std::string where = "sample " + std::to_string(s) + " (t = " + number(sample.time) + " s) ";
    auto fail = [&](TrajectoryFault fault, const std::string& why) {
      out.fault = fault;
      out.first_bad_sample = static_cast<int>(s);
      out.time = sample.time;
      out.message = where + why;
      return out;
    };
    for (std::size_t j = 0; j < kCoordinates.size(); ++j) {
      const Coordinate& c = kCoordinates[j];
      const model::Range& range = set.*(c.range);
      const double v = sample.pose[static_cast<Eigen::Index>(j)];
      if (!std::isfinite(v))
        return fail(TrajectoryFault::OutsidePerformanceSet, std::string("has ") + c.name + " = " + number(v));
      if (v < range.min - kTolerance || v > range.max + kTolerance) {
        return fail(TrajectoryFault::OutsidePerformanceSet,
                    std::string("leaves the performance set: ") + c.name + " = " + coordinate_text(c, v) +
                        " is outside [" + coordinate_text(c, range.min) + ", " +
                        coordinate_text(c, range.max) + "] (/performance/" + c.field + ")");
      }
    }
    if (platform == nullptr) continue;
    const InterferenceResult hit = platform->check_platform(sample.platform_pose(), true);
    if (hit.free()) continue;
    const Contact& contact = hit.contacts.front();
    if (contact.kind == ContactKind::PlatformOutside) {
      return fail(TrajectoryFault::OutsideBuilding,
                  "takes the platform outside the building: its point " + point_text(contact.point) + " is " +
                      number(-contact.clearance) + " m past the walls or clearance");
    }
    const auto k = static_cast<std::size_t>(contact.second);
    const std::string obstacle = k < cell.building.obstacles.size() ? cell.building.obstacles[k].id : "?";
    return fail(TrajectoryFault::HitsObstacle, "takes the platform into obstacle '" + obstacle + "' at " +
                                                   point_text(contact.point) + " (clearance " +
                                                   number(contact.clearance) + " m)");
  }
  return out;
}

}  // namespace cablecell::compute
