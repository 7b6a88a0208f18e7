// SPDX-License-Identifier: GPL-3.0-or-later
// Reading, validating and writing cell files (JSON, "format": "cablecell", "version": 1).
// Angles are degrees in the file and radians in memory; everything else is SI in both.
#pragma once

#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"
#include "cablecell/model/file_access.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

namespace cablecell::model {

// The deepest nesting of arrays and objects read in any JSON input (docs/errors.md).
inline constexpr std::size_t kMaxJsonNesting = 64;

// The deepest nesting of arrays and objects in `text`, read as JSON without building it (strings
// and escapes skipped), so that deep input is refused before anything recurses over it.
std::size_t json_nesting_depth(std::string_view text);

// Parses and validates; reports every problem found, not only the first.
// `base_dir` resolves relative mesh paths (the folder of the cell file).
Loaded<Cell> cell_from_json_text(std::string_view text, const std::filesystem::path& base_dir = {});
Loaded<Cell> cell_from_json(const nlohmann::json& j, const std::filesystem::path& base_dir = {});
// Reads regular files only, of at most kMaxCellFileBytes.
Loaded<Cell> load_cell(const std::filesystem::path& file);
// Reads a cell from a stream (standard input: `cablecell validate -`), at most kMaxCellFileBytes;
// `base_dir` resolves relative mesh paths. Problems name the source as `source_name`.
Loaded<Cell> load_cell(std::istream& in, const std::filesystem::path& base_dir,
                       const std::string& source_name = "-");

nlohmann::json cell_to_json(const Cell& cell);
std::string cell_to_json_text(const Cell& cell);  // pretty, two-space indent, trailing newline

// Atomic, through write_file_atomically(): on failure the old file is intact and the message
// says why.
bool save_cell(const Cell& cell, const std::filesystem::path& file, std::string* error = nullptr);

// The extension of cell files (docs/file-format.md). Two parts, so that editors still see JSON
// and the desktop's MIME glob (longer than *.json, so it wins) names the file a Cablecell cell.
inline constexpr std::string_view kCellFileExtension = ".cablecell.json";

// The name to offer when a cell is saved under a new name: `path` with kCellFileExtension in
// place of a ".json" or ".cablecell" it ends with, or added. "" stays "".
std::filesystem::path with_cell_file_extension(const std::filesystem::path& path);

}  // namespace cablecell::model
