// SPDX-License-Identifier: GPL-3.0-or-later
// What the analysis subcommands share: reading a cell (file or --example), configurations,
// poses and cable models from options, and JSON forms of compute results.
#pragma once

#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"
#include "cablecell/model/names.hpp"
#include "cli/cli.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace cablecell::cli {

struct LoadedCell {
  model::Cell cell;
  std::filesystem::path base_dir;
  std::string source;  // file path or "example NAME"
};

// CELL.json from the first positional argument, or the embedded example named by --example.
std::optional<LoadedCell> cell_from_arguments(const Arguments& args, Context& ctx);
OptionSpec example_option();
// Bounds, optima and reconfiguration need at least one parameter; false with a message if not.
bool has_parameters(const LoadedCell& loaded, Context& ctx, std::string_view command);
// --r, for the commands that take one configuration.
OptionSpec configuration_option();

// The workcell of the loaded cell; nullptr with "cablecell: SOURCE: why" when it cannot be made
// ready (e.g. an obstacle mesh vanished).
std::unique_ptr<analysis::Workcell> make_workcell(const LoadedCell& loaded, Context& ctx);

// --r r1,...,rp (p = the cell's parameter count); without --r, the cell's initial values.
std::optional<compute::ParameterVector> configuration_from_arguments(const Arguments& args,
                                                                     const model::Cell& cell, Context& ctx);
// --model straight|hefty|catenary; without it the cell's analysis setting.
std::optional<model::CableModel> cable_model_from_arguments(const Arguments& args, const model::Cell& cell,
                                                            Context& ctx);
using model::to_string;  // cable model and energy mode names, as in the file format

// The options of the whole analysis (report, export): the cell's settings, overridden by
// --model, `energy_option` (absolute|motoring|regenerative), --iterations and --step.
// `command` names the subcommand in messages.
std::optional<analysis::AnalysisOptions> analysis_options_from_arguments(const Arguments& args,
                                                                         const model::Cell& cell,
                                                                         Context& ctx, const char* command,
                                                                         const char* energy_option);
// --trajectory ID, checked against the cell; "" (the cell's first) without it.
std::optional<std::string> trajectory_from_arguments(const Arguments& args, const model::Cell& cell,
                                                     Context& ctx, const char* command);
// The option specs those two read, for a command's help.
std::vector<OptionSpec> report_option_specs(const char* energy_option);

nlohmann::json vector_json(const Eigen::Ref<const Eigen::VectorXd>& v);
nlohmann::json matrix_json(const Eigen::Ref<const Eigen::MatrixXd>& m);  // rows of columns
nlohmann::json pose_to_json(const compute::Pose& pose);                  // angles in degrees
nlohmann::json parameters_to_json(const model::Cell& cell, const compute::ParameterVector& r);
std::string format_vector(const compute::ParameterVector& r, int precision = 4);

}  // namespace cablecell::cli
