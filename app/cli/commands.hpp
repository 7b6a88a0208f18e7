// SPDX-License-Identifier: GPL-3.0-or-later
// One factory per subcommand; each lives in command_<name>.cpp.
#pragma once

#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"
#include "cli/cli.hpp"

#include <filesystem>
#include <optional>

namespace cablecell::cli {

Command make_validate_command();
Command make_example_command();
Command make_info_command();
Command make_tensions_command();
Command make_feasibility_command();
Command make_bounds_command();
Command make_offline_command();
Command make_report_command();
Command make_export_command();
Command make_map_command();

// The cell argument that means standard input.
inline constexpr char kStandardInput[] = "-";

// Loads and validates a cell file, or standard input for `-`.
model::Loaded<model::Cell> load_cell_source(const std::string& path, Context& ctx);
// As load_cell_source; on problems prints each (one a line) to ctx.err and returns nullopt.
// `base_dir` receives the file's folder, or the current folder for `-` (for relative mesh paths).
std::optional<model::Cell> load_cell_argument(const std::string& path, Context& ctx,
                                              std::filesystem::path* base_dir = nullptr);

}  // namespace cablecell::cli
