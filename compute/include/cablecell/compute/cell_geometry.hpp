// SPDX-License-Identifier: GPL-3.0-or-later
// A cell flattened for computation: per-cable data in arrays, exit points as affine functions
// of the reconfiguration parameters. Built once from a validated model::Cell.
#pragma once

#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <string>
#include <vector>

namespace cablecell::compute {

struct CableProperties {
  double young_modulus = 0;      // E, Pa
  double area = 0;               // A0, m²
  double weight_per_length = 0;  // w, N/m
  double diameter = 0;           // m
  double tension_min = 0;        // N (platform end)
  double tension_max = 0;        // N (exit point end)
};

// The platform's mass properties.
struct PlatformInertia {
  double mass = 0;
  Vec3 center_of_mass = Vec3::Zero();  // O_pC in the platform frame
  Mat3 inertia = Mat3::Identity();     // about the centre of mass, platform frame
};

class CellGeometry {
 public:
  CellGeometry() = default;
  // Requires a cell without validation problems (std::invalid_argument otherwise).
  explicit CellGeometry(const model::Cell& cell);

  [[nodiscard]] int cable_count() const { return static_cast<int>(cables_.size()); }
  [[nodiscard]] int parameter_count() const { return static_cast<int>(lower_.size()); }

  // Exit point A_i in the world for configuration r (one column per cable).
  [[nodiscard]] CablePoints exit_points(const ParameterVector& r) const;
  // dA_i/dr_k: exit points are affine in r, so this is constant.
  [[nodiscard]] Vec3 exit_point_derivative(int cable, int parameter) const;
  // Anchor B_i in the platform frame (one column per cable).
  [[nodiscard]] const CablePoints& anchors() const { return anchors_; }
  // Anchor B_i in the world for a pose: p + R·b_i.
  [[nodiscard]] CablePoints anchors_world(const Pose& pose) const;

  [[nodiscard]] const CableProperties& cable(int i) const { return cables_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] CableVector tension_min() const;
  [[nodiscard]] CableVector tension_max() const;
  [[nodiscard]] const PlatformInertia& platform() const { return platform_; }

  [[nodiscard]] const ParameterVector& lower() const { return lower_; }
  [[nodiscard]] const ParameterVector& upper() const { return upper_; }
  [[nodiscard]] const std::vector<std::string>& parameter_ids() const { return parameter_ids_; }
  [[nodiscard]] const std::vector<std::string>& cable_ids() const { return cable_ids_; }
  // Coupling groups: indices of parameters that move together; singletons for ungrouped ones.
  [[nodiscard]] const std::vector<std::vector<int>>& coupling_groups() const { return groups_; }
  // Index of the base (in model::Cell::bases) that carries cable i's exit point.
  [[nodiscard]] int cable_base(int i) const { return cable_base_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<CableProperties> cables_;
  std::vector<std::string> cable_ids_;
  std::vector<int> cable_base_;
  CablePoints exit_origin_;  // A_i at r = 0
  // derivative_[k] holds dA_i/dr_k for all cables, one column per cable.
  std::vector<CablePoints> derivative_;
  CablePoints anchors_;
  PlatformInertia platform_;
  ParameterVector lower_, upper_;
  std::vector<std::string> parameter_ids_;
  std::vector<std::vector<int>> groups_;
};

// Chords shorter than this (m) count as zero length: their direction is left zero.
inline constexpr double kShortestChord = 1e-9;

// Unit vectors u_i from anchor to exit point and chord lengths l_i (u_i = 0 for a chord of zero
// length, shorter than kShortestChord).
struct CableChords {
  CablePoints exit_points;       // A_i, world
  CablePoints anchors;           // B_i, world
  CablePoints relative_anchors;  // R·b_i (anchor relative to O_p, world axes)
  CablePoints directions;        // u_i = (A_i - B_i) / l_i
  CableVector lengths;           // l_i
};
CableChords cable_chords(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose);
CableChords cable_chords(const CablePoints& exit_points, const CablePoints& anchors_platform,
                         const Pose& pose);

}  // namespace cablecell::compute
