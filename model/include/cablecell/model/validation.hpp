// Semantic checks of a cell that is well-formed JSON-wise: physical values, references, ids,
// geometry. Used by the loader and by editors before they apply a change.
#pragma once

#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"

#include <filesystem>

namespace cablecell::model {

// Every problem of the cell, with JSON pointers as the file format would name them.
// `base_dir` resolves relative mesh paths; mesh files are checked for readability.
Problems validate(const Cell& cell, const std::filesystem::path& base_dir = {});

}  // namespace cablecell::model
