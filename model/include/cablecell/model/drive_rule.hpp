// SPDX-License-Identifier: GPL-3.0-or-later
// Where the moving parts of a cell are for a reconfiguration vector r: a parameter's drive sets
// a base's s along its bridge or a crane's p along its rails (coordinate = origin + direction·r);
// a part no parameter drives stays at its fixed value. The computation, the 3D view and the
// validation all place bases, cranes and exit points with these functions.
#pragma once

#include "cablecell/model/cell.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace cablecell::model {

// A base's s or a crane's p when the drive's parameter has the value r.
inline double drive_coordinate(const Drive& drive, double r) { return drive.origin + drive.direction * r; }

// The parameter that drives a base or crane, and its drive. Validation refuses a part driven
// twice; should a cell still hold one, the last parameter wins.
struct DriveLink {
  std::size_t parameter = 0;
  const Drive* drive = nullptr;
};
std::optional<DriveLink> find_drive(const Cell& cell, Drive::Target target, std::string_view id);

// Refuses an r whose length differs from the cell's parameter count (std::invalid_argument): a
// shorter r would silently leave parameters at zero, a longer one ignore some.
void require_parameter_count(std::size_t values, std::size_t parameters);

// p of a crane and s of a base for configuration r (r.size() must equal the parameter count).
double crane_rail_position(const Cell& cell, const Crane& crane, std::span<const double> r);
double base_bridge_position(const Cell& cell, const MobileBase& base, std::span<const double> r);

// The crane's unit axes: along the bridge and along the rails (up is +z).
Vec3 bridge_axis(const Crane& crane);
Vec3 rail_axis(const Crane& crane);

// The start of the crane's bridge with the crane at p.
Vec3 bridge_start(const Crane& crane, double p);
// A point at `offset` (bridge frame: along the bridge, along the rail, up) from a base's
// reference point, with the base at s on the bridge of the crane at p.
Vec3 bridge_point(const Crane& crane, double s, double p, const Vec3& offset);

// An exit point as the affine function of r it is: A(r) = at_zero + Σ_k r_k · rate[k].
struct ExitPointMotion {
  Vec3 at_zero = Vec3::Zero();
  std::vector<Vec3> rate;  // dA/dr_k, one per parameter (zero for those that do not move it)
  // Refuses an r of the wrong length (require_parameter_count).
  [[nodiscard]] Vec3 at(std::span<const double> r) const;
};
// Requires the base's crane to exist (std::invalid_argument otherwise).
ExitPointMotion exit_point_motion(const Cell& cell, const MobileBase& base, const ExitPoint& exit_point);

// Where the base's reference point (offset zero) and an exit point are for configuration r.
Vec3 base_reference_point(const Cell& cell, const MobileBase& base, std::span<const double> r);
Vec3 exit_point_position(const Cell& cell, const MobileBase& base, const ExitPoint& exit_point,
                         std::span<const double> r);

}  // namespace cablecell::model
