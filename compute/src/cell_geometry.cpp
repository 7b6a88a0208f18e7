// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/cell_geometry.hpp"

#include "cablecell/compute/rotation.hpp"
#include "cablecell/model/drive_rule.hpp"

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

    // A = bridge_origin + p·rail + s·along + offset (bridge frame), with p and s affine in r.
    const model::ExitPointMotion motion = model::exit_point_motion(cell, *base, *exit);
    exit_origin_.col(i) = motion.at_zero;
    for (std::size_t k = 0; k < motion.rate.size(); ++k) derivative_[k].col(i) = motion.rate[k];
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
  model::require_parameter_count(static_cast<std::size_t>(r.size()), static_cast<std::size_t>(p));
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
