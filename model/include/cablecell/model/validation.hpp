// Semantic checks of a cell that is well-formed JSON-wise: physical values, references, ids,
// geometry. Used by the loader and by editors before they apply a change.
#pragma once

#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace cablecell::model {

// Limits every cell must respect. The cable limit is the compute library's fixed capacity
// (compute::kMaxCables); the others catch typos (a length in mm, a mass in g) before they
// reach an optimiser.
inline constexpr int kMaxCellCables = 16;
inline constexpr double kMaxPerformanceCases = 5e7;
inline constexpr double kMaxLength = 1e4;  // m, any length or coordinate
inline constexpr double kMaxMass = 1e7;    // kg

// Every problem of the cell, with JSON pointers as the file format would name them.
// `base_dir` resolves relative mesh paths; mesh files are checked for readability.
// Ids must be non-empty and unique across all elements of the cell (obstacles, cranes, bases,
// exit points, parameters, the platform, anchors, cable types, cables, trajectories), so one id
// names one thing in results and exports.
Problems validate(const Cell& cell, const std::filesystem::path& base_dir = {});

// Whether a mesh file can be read as a triangle mesh (STL or OBJ); the reason when it cannot.
// `path` is resolved against base_dir when relative.
std::optional<std::string> mesh_problem(const std::string& path, const std::filesystem::path& base_dir);

}  // namespace cablecell::model
