// SPDX-License-Identifier: GPL-3.0-or-later
// Semantic checks of a cell that is well-formed JSON-wise: physical values, references, ids,
// geometry. Used by the loader and by editors before they apply a change.
#pragma once

#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"
#include "cablecell/model/limits.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace cablecell::model {

// Every problem of the cell, with JSON pointers as the file format would name them.
// `base_dir` resolves relative mesh paths; mesh files are checked for readability.
// Ids must be 1 to kMaxIdLength ASCII letters, digits, '.', '_' or '-' (starting with a letter or
// digit) and unique across all elements of the cell (obstacles, cranes, bases,
// exit points, parameters, the platform, anchors, cable types, cables, trajectories), so one id
// names one thing in results and exports.
Problems validate(const Cell& cell, const std::filesystem::path& base_dir = {});

// The problems of one trajectory's via points, limits and times (its id aside), with pointers
// below `pointer` ("" for pointers relative to the trajectory). The magnitude limits
// (limits.hpp) keep every planned velocity and acceleration, and ω², finite.
Problems trajectory_problems(const Trajectory& trajectory, const std::string& pointer);

// Whether a mesh file can be read as a triangle mesh (STL or OBJ); the reason when it cannot.
// `path` is resolved against base_dir when relative.
std::optional<std::string> mesh_problem(const std::string& path, const std::filesystem::path& base_dir);

}  // namespace cablecell::model
