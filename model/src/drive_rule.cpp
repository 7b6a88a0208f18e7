// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/drive_rule.hpp"

#include <stdexcept>
#include <string>

namespace cablecell::model {

std::optional<DriveLink> find_drive(const Cell& cell, Drive::Target target, std::string_view id) {
  std::optional<DriveLink> found;
  for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
    for (const auto& drive : cell.parameters[k].drives) {
      if (drive.target == target && drive.id == id) found = DriveLink{k, &drive};
    }
  }
  return found;
}

void require_parameter_count(std::size_t values, std::size_t parameters) {
  if (values != parameters) {
    throw std::invalid_argument("exit points: r has " + std::to_string(values) + " values, the cell has " +
                                std::to_string(parameters) + " parameters");
  }
}

namespace {
double driven_or(const Cell& cell, Drive::Target target, const std::string& id, double fixed,
                 std::span<const double> r) {
  require_parameter_count(r.size(), cell.parameters.size());
  const auto link = find_drive(cell, target, id);
  return link ? drive_coordinate(*link->drive, r[link->parameter]) : fixed;
}
}  // namespace

double crane_rail_position(const Cell& cell, const Crane& crane, std::span<const double> r) {
  return driven_or(cell, Drive::Target::Crane, crane.id, crane.rail_position, r);
}

double base_bridge_position(const Cell& cell, const MobileBase& base, std::span<const double> r) {
  return driven_or(cell, Drive::Target::Base, base.id, base.position, r);
}

// Validation holds the directions to unit length within 1e-9; normalising makes them exact.
Vec3 bridge_axis(const Crane& crane) { return crane.bridge_direction.normalized(); }
Vec3 rail_axis(const Crane& crane) { return crane.rail_direction.normalized(); }

Vec3 bridge_start(const Crane& crane, double p) { return crane.bridge_origin + p * rail_axis(crane); }

Vec3 bridge_point(const Crane& crane, double s, double p, const Vec3& offset) {
  const Vec3 along = bridge_axis(crane);
  const Vec3 rail = rail_axis(crane);
  // The offset first, then s and p: the order the computation has always summed in, so exit
  // points keep their last bits.
  const Vec3 origin =
      crane.bridge_origin + offset.x() * along + offset.y() * rail + offset.z() * Vec3::UnitZ();
  return origin + s * along + p * rail;
}

Vec3 ExitPointMotion::at(std::span<const double> r) const {
  require_parameter_count(r.size(), rate.size());
  Vec3 a = at_zero;
  for (std::size_t k = 0; k < rate.size(); ++k) a += r[k] * rate[k];
  return a;
}

ExitPointMotion exit_point_motion(const Cell& cell, const MobileBase& base, const ExitPoint& exit_point) {
  const Crane* crane = cell.find_crane(base.crane);
  if (crane == nullptr) throw std::invalid_argument("base " + base.id + ": unknown crane " + base.crane);
  ExitPointMotion motion;
  motion.rate.assign(cell.parameters.size(), Vec3::Zero());
  double s = base.position;
  double p = crane->rail_position;
  if (const auto link = find_drive(cell, Drive::Target::Base, base.id)) {
    s = link->drive->origin;
    motion.rate[link->parameter] += link->drive->direction * bridge_axis(*crane);
  }
  if (const auto link = find_drive(cell, Drive::Target::Crane, crane->id)) {
    p = link->drive->origin;
    motion.rate[link->parameter] += link->drive->direction * rail_axis(*crane);
  }
  motion.at_zero = bridge_point(*crane, s, p, exit_point.offset);
  return motion;
}

Vec3 base_reference_point(const Cell& cell, const MobileBase& base, std::span<const double> r) {
  return exit_point_motion(cell, base, ExitPoint{}).at(r);
}

Vec3 exit_point_position(const Cell& cell, const MobileBase& base, const ExitPoint& exit_point,
                         std::span<const double> r) {
  return exit_point_motion(cell, base, exit_point).at(r);
}

}  // namespace cablecell::model
