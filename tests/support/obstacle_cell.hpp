// SPDX-License-Identifier: GPL-3.0-or-later
// The paper cell with one obstacle of each shape (a box, a cylinder and a mesh), so that every
// kind of element the designer edits is present.
#pragma once

#include "paper_cell.hpp"

#include <string>

namespace cablecell::testing {

inline model::Cell paper_cell_with_obstacles() {
  using namespace model;
  Cell c = paper_cell();
  c.building.obstacles.push_back(
      {"column", "Column", BoxShape{Vec3(8, 5, 1), Vec3(0.5, 0.5, 2), Vec3::Zero()}});
  c.building.obstacles.push_back({"tank", "Tank", CylinderShape{Vec3(-8, 5, 1), 0.8, 2.0, Vec3::Zero()}});
  MeshShape mesh;
  mesh.path = std::string(CABLECELL_TEST_DATA_DIR) + "/meshes/unit_cube.obj";
  mesh.translation = Vec3(8, -5, 0.5);
  c.building.obstacles.push_back({"crate", "Crate", mesh});
  return c;
}

}  // namespace cablecell::testing
