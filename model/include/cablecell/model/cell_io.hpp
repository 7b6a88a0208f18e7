// Reading, validating and writing cell files (JSON, "format": "cablecell", "version": 1).
// Angles are degrees in the file and radians in memory; everything else is SI in both.
#pragma once

#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace cablecell::model {

// Parses and validates; reports every problem found, not only the first.
// `base_dir` resolves relative mesh paths (the folder of the cell file).
Loaded<Cell> cell_from_json_text(std::string_view text, const std::filesystem::path& base_dir = {});
Loaded<Cell> cell_from_json(const nlohmann::json& j, const std::filesystem::path& base_dir = {});
Loaded<Cell> load_cell(const std::filesystem::path& file);

nlohmann::json cell_to_json(const Cell& cell);
std::string cell_to_json_text(const Cell& cell);  // pretty, two-space indent, trailing newline

// Atomic: writes a temporary file beside `file`, flushes, then renames over it. On failure the
// old file is intact and the message says why.
bool save_cell(const Cell& cell, const std::filesystem::path& file, std::string* error = nullptr);
bool write_file_atomically(const std::filesystem::path& file, std::string_view contents,
                           std::string* error = nullptr);

}  // namespace cablecell::model
