// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's example cell (docs/paper-cell.md) built in C++, so compute tests do
// not depend on the file loader. resources/cells/paper-2014.cablecell.json must describe the
// same cell (tests/model checks that they are equal).
#pragma once

#include "cablecell/model/cell.hpp"

#include <numbers>
#include <string>

namespace cablecell::testing {

inline double deg(double d) { return d * std::numbers::pi / 180.0; }

inline model::Cell paper_cell(bool movable_cranes = false) {
  using namespace model;
  Cell c;
  c.id = movable_cranes ? "paper-2014-movable-cranes" : "paper-2014";
  c.name =
      movable_cranes ? "Paper cell, movable cranes (Nguyen et al. 2014)" : "Paper cell (Nguyen et al. 2014)";
  c.building.min_corner = Vec3(-11, -8, -0.1);
  c.building.size = Vec3(22, 14, 6.4);

  // Bridges run along x from x = -11; crane A at y = -8 (bases 1, 2), crane B at y = +6 (bases 3, 4).
  Crane a;
  a.id = "crane-a";
  a.name = "Bridge crane A (y = -8)";
  a.bridge_origin = Vec3(-11, -8, 6.3);
  a.bridge_direction = Vec3::UnitX();
  a.rail_direction = Vec3::UnitY();
  a.bridge_length = 22;
  a.rail_position = 0;
  a.rail_min = 0;
  a.rail_max = movable_cranes ? 2.0 : 0.0;
  Crane b = a;
  b.id = "crane-b";
  b.name = "Bridge crane B (y = +6)";
  b.bridge_origin = Vec3(-11, 6, 6.3);
  b.rail_min = movable_cranes ? -2.0 : 0.0;
  b.rail_max = 0;
  c.cranes = {a, b};

  // Base reference = outer exit point; inner exit point 2 m inwards along the bridge.
  auto base = [](std::string id, std::string crane, bool at_minus_x) {
    MobileBase m;
    m.id = id;
    m.name = "Mobile base " + id.substr(5);
    m.crane = std::move(crane);
    m.position = at_minus_x ? 0.0 : 22.0;
    m.travel_min = at_minus_x ? 0.0 : 14.0;
    m.travel_max = at_minus_x ? 8.0 : 22.0;
    const double inward = at_minus_x ? 1.0 : -1.0;
    m.exit_points = {ExitPoint{id + "-outer", Vec3::Zero()},
                     ExitPoint{id + "-inner", Vec3(2.0 * inward, 0, 0)}};
    return m;
  };
  c.bases = {base("base-1", "crane-a", true), base("base-2", "crane-a", false),
             base("base-3", "crane-b", false), base("base-4", "crane-b", true)};

  auto parameter = [](std::string id, std::string target, bool at_minus_x, std::string group) {
    Parameter p;
    p.id = std::move(id);
    p.name = "Inward travel of " + target;
    p.lower = 0;
    p.upper = 8;
    p.initial = 3;  // a feasible configuration: the designer opens on it
    p.coupling_group = std::move(group);
    p.drives = {
        Drive{Drive::Target::Base, std::move(target), at_minus_x ? 0.0 : 22.0, at_minus_x ? 1.0 : -1.0}};
    return p;
  };
  c.parameters = {parameter("r1", "base-1", true, "minus-x"), parameter("r2", "base-2", false, "plus-x"),
                  parameter("r3", "base-3", false, "plus-x"), parameter("r4", "base-4", true, "minus-x")};
  if (movable_cranes) {
    Parameter r5;
    r5.id = "r5";
    r5.name = "Inward travel of crane A";
    r5.lower = 0;
    r5.upper = 2;
    r5.initial = 0;
    r5.drives = {Drive{Drive::Target::Crane, "crane-a", 0.0, 1.0}};
    Parameter r6 = r5;
    r6.id = "r6";
    r6.name = "Inward travel of crane B";
    r6.drives = {Drive{Drive::Target::Crane, "crane-b", 0.0, -1.0}};
    c.parameters.push_back(r5);
    c.parameters.push_back(r6);
  }

  c.platform.id = "platform";
  c.platform.name = "2 m cube, 2000 kg";
  c.platform.mass = 2000;
  c.platform.center_of_mass = Vec3::Zero();
  c.platform.inertia = Mat3::Identity() * (2000.0 * 4.0 / 6.0);
  c.platform.shape = BoxShape{Vec3(0, 0, 1), Vec3(2, 2, 2), Vec3::Zero()};
  const Vec3 b1(-0.96, 1.29, -0.01), b2(0.28, -1.29, 2.07), b3(1.28, 0.43, 2.01), b4(-1.22, -0.99, -0.03);
  auto half_turn = [](const Vec3& v) { return Vec3(-v.x(), -v.y(), v.z()); };
  c.platform.anchors = {{"B1", b1},
                        {"B2", b2},
                        {"B3", b3},
                        {"B4", b4},
                        {"B5", half_turn(b1)},
                        {"B6", half_turn(b2)},
                        {"B7", half_turn(b3)},
                        {"B8", half_turn(b4)}};

  c.cable_types = {
      CableType{"steel-7.5", "Steel cable 7.5 mm", 150e9, 4.3937e-5, 3.3955, 0.0075, 100.0, 31000.0}};
  const char* exits[8] = {"base-1-outer", "base-1-inner", "base-2-outer", "base-2-inner",
                          "base-3-outer", "base-3-inner", "base-4-outer", "base-4-inner"};
  for (int i = 0; i < 8; ++i) {
    c.cables.push_back(
        Cable{"cable-" + std::to_string(i + 1), exits[i], "B" + std::to_string(i + 1), "steel-7.5"});
  }

  auto& p = c.performance;
  p.x = {-4, 4, 3};
  p.y = {-5, 3, 3};
  p.z = {0, 2.5, 2};
  p.theta_x = {0, 0, 1};
  p.theta_y = {deg(-5), 0, 2};
  p.theta_z = {0, deg(70), 4};
  p.acc_x = p.acc_y = p.acc_z = {-0.7, 0.7, 2};
  p.alpha_x = p.alpha_y = p.alpha_z = {-0.7, 0.7, 2};

  Trajectory t;
  t.id = "paper-trajectory";
  t.name = "Section V.B trajectory X1..X4";
  auto via = [](double x, double y, double z, double ax, double ay, double az) {
    ViaPoint v;
    v << x, y, z, deg(ax), deg(ay), deg(az);
    return v;
  };
  t.via_points = {via(-4, 1, 0, 0, 0, 0), via(1, -5, 2, 0, -5, 30), via(0, -2, 2.5, 0, -5, 70),
                  via(4, 3, 0.5, 0, 0, 0)};
  t.max_acceleration = Vec6::Constant(0.7);
  t.time_to_max_velocity = 0.5;
  t.smoothing_time = 0.1;
  t.sample_time = 0.01;
  c.trajectories = {t};

  c.analysis.cable_model = CableModel::Hefty;
  c.analysis.bound_step = 0.1;
  c.analysis.online_step = 0.005;
  return c;
}

}  // namespace cablecell::testing
