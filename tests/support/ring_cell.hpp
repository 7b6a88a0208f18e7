// SPDX-License-Identifier: GPL-3.0-or-later
// A cell whose bounds follow in closed form: 8 cables from exit points on a horizontal ring of
// radius ρ (one base per radial bridge, all driven by one parameter r = ρ) at height H down to
// anchors on a small ring of radius a, twisted by ±δ so that W has full rank. Every cable has
// the same elevation, so with the straight model and a static vertical load the platform is
// wrench-feasible iff m g / (8 sin φ) <= τ_max.
#pragma once

#include "cablecell/model/cell.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace cablecell::testing {

struct RingCellSpec {
  double height = 5.0;         // H: exit points above the anchors (m)
  double anchor_radius = 0.5;  // a
  double twist = 0.3;          // δ (rad)
  double mass = 1000.0;
  double tension_min = 10.0;
  double tension_max = 2000.0;
  double radius_min = 1.0;  // parameter limits for ρ
  double radius_max = 20.0;
};

inline model::Cell ring_cell(const RingCellSpec& s = {}) {
  using namespace model;
  Cell c;
  c.id = "ring";
  c.building.min_corner = Vec3(-30, -30, -1);
  c.building.size = Vec3(60, 60, 10);
  Parameter radius;
  radius.id = "rho";
  radius.lower = s.radius_min;
  radius.upper = s.radius_max;
  radius.initial = s.radius_min;
  for (int i = 0; i < 8; ++i) {
    const double psi = std::numbers::pi / 4.0 * i;
    const std::string n = std::to_string(i + 1);
    Crane crane;
    crane.id = "crane-" + n;
    crane.bridge_origin = Vec3(0, 0, s.height);
    crane.bridge_direction = Vec3(std::cos(psi), std::sin(psi), 0);
    crane.rail_direction = Vec3(-std::sin(psi), std::cos(psi), 0);
    crane.bridge_length = 30;
    c.cranes.push_back(crane);
    MobileBase base;
    base.id = "base-" + n;
    base.crane = crane.id;
    base.travel_min = 0;
    base.travel_max = 30;
    base.exit_points = {ExitPoint{"exit-" + n, Vec3::Zero()}};
    c.bases.push_back(base);
    radius.drives.push_back(Drive{Drive::Target::Base, base.id, 0.0, 1.0});
    const double phi = psi + (i % 2 == 0 ? s.twist : -s.twist);
    c.platform.anchors.push_back(
        Anchor{"B" + n, Vec3(s.anchor_radius * std::cos(phi), s.anchor_radius * std::sin(phi), 0)});
    c.cables.push_back(Cable{"cable-" + n, "exit-" + n, "B" + n, "rope"});
  }
  c.parameters = {radius};
  c.platform.mass = s.mass;
  c.platform.inertia = Mat3::Identity() * 100.0;
  c.platform.shape = BoxShape{Vec3(0, 0, -0.3), Vec3(0.4, 0.4, 0.4), Vec3::Zero()};
  c.cable_types = {CableType{"rope", "", 150e9, 4e-5, 3.0, 0.006, s.tension_min, s.tension_max}};
  // One static pose at the origin.
  c.performance.x = c.performance.y = c.performance.z = {0, 0, 1};
  c.performance.theta_x = c.performance.theta_y = c.performance.theta_z = {0, 0, 1};
  c.performance.acc_x = c.performance.acc_y = c.performance.acc_z = {0, 0, 1};
  c.performance.alpha_x = c.performance.alpha_y = c.performance.alpha_z = {0, 0, 1};
  c.analysis.cable_model = CableModel::Straight;
  return c;
}

// The largest radius at which m g / (8 sin φ) <= τ_max, from the exit-point-to-anchor geometry.
inline double ring_cell_radius_limit(const RingCellSpec& s) {
  const double g = model::kGravity;
  const double chord = 8.0 * s.tension_max * s.height / (s.mass * g);  // L at sin φ = m g / (8 τ_max)
  const double d2 = chord * chord - s.height * s.height;               // horizontal distance squared
  // d² = ρ² + a² - 2 ρ a cos δ  →  ρ = a cos δ + sqrt(d² - a² sin² δ)
  const double a = s.anchor_radius;
  return a * std::cos(s.twist) + std::sqrt(d2 - a * a * std::sin(s.twist) * std::sin(s.twist));
}

}  // namespace cablecell::testing
