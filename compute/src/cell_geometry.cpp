#include "cablecell/compute/cell_geometry.hpp"

#include "cablecell/compute/rotation.hpp"

#include <map>
#include <stdexcept>

namespace cablecell::compute {
namespace {
[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("cell geometry: " + what); }
}  // namespace

CellGeometry::CellGeometry(const model::Cell& cell) {
  const auto m = static_cast<Eigen::Index>(cell.cables.size());
  const auto p = static_cast<Eigen::Index>(cell.parameters.size());
  if (m < 1 || m > kMaxCables)
    fail("the cell has " + std::to_string(m) + " cables (1.." + std::to_string(kMaxCables) + " supported)");
  if (p > kMaxParameters)
    fail("the cell has " + std::to_string(p) + " parameters (at most " + std::to_string(kMaxParameters) +
         ")");

  // Which parameter (and how) moves each base and crane.
  struct Driver {
    int parameter = -1;
    double origin = 0, direction = 0;
  };
  std::map<std::string, Driver, std::less<>> base_driver, crane_driver;
  lower_.resize(p);
  upper_.resize(p);
  std::map<std::string, std::vector<int>, std::less<>> groups;
  for (Eigen::Index k = 0; k < p; ++k) {
    const auto& param = cell.parameters[static_cast<std::size_t>(k)];
    lower_[k] = param.lower;
    upper_[k] = param.upper;
    parameter_ids_.push_back(param.id);
    if (param.coupling_group.empty()) {
      groups_.push_back({static_cast<int>(k)});
    } else {
      groups[param.coupling_group].push_back(static_cast<int>(k));
    }
    for (const auto& drive : param.drives) {
      auto& table = drive.target == model::Drive::Target::Base ? base_driver : crane_driver;
      table[drive.id] = Driver{static_cast<int>(k), drive.origin, drive.direction};
    }
  }
  for (auto& [name, members] : groups) groups_.push_back(members);

  exit_origin_.resize(3, m);
  anchors_.resize(3, m);
  derivative_.assign(static_cast<std::size_t>(p), CablePoints::Zero(3, m));
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto& cable = cell.cables[static_cast<std::size_t>(i)];
    const auto [base, exit] = cell.find_exit_point(cable.exit_point);
    const auto* anchor = cell.find_anchor(cable.anchor);
    const auto* type = cell.find_cable_type(cable.type);
    if (base == nullptr || exit == nullptr)
      fail("cable " + cable.id + ": unknown exit point " + cable.exit_point);
    if (anchor == nullptr) fail("cable " + cable.id + ": unknown anchor " + cable.anchor);
    if (type == nullptr) fail("cable " + cable.id + ": unknown cable type " + cable.type);
    const auto* crane = cell.find_crane(base->crane);
    if (crane == nullptr) fail("base " + base->id + ": unknown crane " + base->crane);

    const Vec3 along = crane->bridge_direction.normalized();
    const Vec3 rail = crane->rail_direction.normalized();
    const Vec3 up = Vec3::UnitZ();
    // A = bridge_origin + p·rail + s·along + offset (bridge frame), with p and s affine in r.
    double s0 = base->position;
    double p0 = crane->rail_position;
    Vec3 origin =
        crane->bridge_origin + exit->offset.x() * along + exit->offset.y() * rail + exit->offset.z() * up;
    if (const auto it = base_driver.find(base->id); it != base_driver.end()) {
      s0 = it->second.origin;
      derivative_[static_cast<std::size_t>(it->second.parameter)].col(i) += it->second.direction * along;
    }
    if (const auto it = crane_driver.find(crane->id); it != crane_driver.end()) {
      p0 = it->second.origin;
      derivative_[static_cast<std::size_t>(it->second.parameter)].col(i) += it->second.direction * rail;
    }
    exit_origin_.col(i) = origin + s0 * along + p0 * rail;
    anchors_.col(i) = anchor->position;
    cables_.push_back(CableProperties{type->young_modulus, type->area, type->weight_per_length,
                                      type->diameter, type->tension_min, type->tension_max});
    cable_ids_.push_back(cable.id);
    cable_base_.push_back(static_cast<int>(base - cell.bases.data()));
  }
  platform_ = PlatformInertia{cell.platform.mass, cell.platform.center_of_mass, cell.platform.inertia};
}

CablePoints CellGeometry::exit_points(const ParameterVector& r) const {
  const auto p = static_cast<Eigen::Index>(derivative_.size());
  // A shorter r would silently leave parameters at zero, a longer one ignore some.
  if (r.size() != p) {
    throw std::invalid_argument("exit points: r has " + std::to_string(r.size()) + " values, the cell has " +
                                std::to_string(p) + " parameters");
  }
  CablePoints a = exit_origin_;
  for (Eigen::Index k = 0; k < p; ++k) a.noalias() += r[k] * derivative_[static_cast<std::size_t>(k)];
  return a;
}

Vec3 CellGeometry::exit_point_derivative(int cable, int parameter) const {
  return derivative_[static_cast<std::size_t>(parameter)].col(cable);
}

CablePoints CellGeometry::anchors_world(const Pose& pose) const {
  const Mat3 rot = rotation_matrix(pose.angles);
  CablePoints b = rot * anchors_;
  b.colwise() += pose.position;
  return b;
}

CableVector CellGeometry::tension_min() const {
  CableVector t(cable_count());
  for (int i = 0; i < cable_count(); ++i) t[i] = cables_[static_cast<std::size_t>(i)].tension_min;
  return t;
}

CableVector CellGeometry::tension_max() const {
  CableVector t(cable_count());
  for (int i = 0; i < cable_count(); ++i) t[i] = cables_[static_cast<std::size_t>(i)].tension_max;
  return t;
}

CableChords cable_chords(const CablePoints& exit_points, const CablePoints& anchors_platform,
                         const Pose& pose) {
  CableChords c;
  const Mat3 rot = rotation_matrix(pose.angles);
  c.exit_points = exit_points;
  c.relative_anchors.noalias() = rot * anchors_platform;
  c.anchors = c.relative_anchors;
  c.anchors.colwise() += pose.position;
  c.directions = c.exit_points - c.anchors;
  c.lengths = c.directions.colwise().norm().transpose();
  for (Eigen::Index i = 0; i < c.directions.cols(); ++i) {
    // A zero-length chord has no direction; leave it zero so W shows the rank loss. "Zero" is
    // below a nanometre: an anchor placed on its exit point lands a few ulps away (1e-15 m), and
    // dividing by that would give a unit vector of rounding noise and a full-rank W.
    if (c.lengths[i] > kShortestChord) {
      c.directions.col(i) /= c.lengths[i];
    } else {
      c.directions.col(i).setZero();
    }
  }
  return c;
}

CableChords cable_chords(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose) {
  return cable_chords(geometry.exit_points(r), geometry.anchors(), pose);
}

}  // namespace cablecell::compute
