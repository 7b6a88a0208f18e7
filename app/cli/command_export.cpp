// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell export`: runs the analysis (bounds, r_opt, the trajectory's three cases) and writes
// the controller package of one case (docs/export-format.md).
#include "cablecell/analysis/controller_export.hpp"
#include "cablecell/analysis/strategy.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_progress.hpp"
#include "cli/terminal_text.hpp"

#include <ostream>

namespace cablecell::cli {
namespace {

int run_export(const Arguments& args, Context& ctx) {
  const auto loaded = cell_from_arguments(args, ctx);
  if (!loaded || !has_parameters(*loaded, ctx, "export")) return kBadInput;
  const auto& cell = loaded->cell;
  const auto out = args.value("--out");
  if (!out || out->empty()) {
    ctx.err << "cablecell export: --out DIR is required (the folder to write the package into)\n";
    return kBadInput;
  }
  // Refused before the analysis, which can take minutes.
  if (std::string error; !analysis::check_controller_package_folder(*out, &error)) {
    ctx.err << "cablecell export: --out: " << error << '\n';
    return kBadInput;
  }
  const std::string mode_text = args.value("--mode").value_or("online");
  const auto mode = analysis::strategy_from_name(mode_text);
  if (!mode) {
    ctx.err << "cablecell export: --mode: '" << mode_text << "' is not online, offline or rmin\n";
    return kBadInput;
  }
  auto options = analysis_options_from_arguments(args, cell, ctx, "export", "--energy");
  if (!options) return kBadInput;
  options->trajectory_optimum = false;  // the package plays r_min, r_opt or online only
  const auto trajectory = trajectory_from_arguments(args, cell, ctx, "export");
  if (!trajectory) return kBadInput;

  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const analysis::TrajectoryStudy report =
      analysis::study_trajectory(cell, loaded->base_dir, *trajectory, *options, progress);
  progress.finish();

  analysis::ControllerPackageOptions package_options;
  package_options.strategy = *mode;
  package_options.ros2 = args.has("--ros2");
  package_options.source = loaded->source;
  package_options.generator = "cablecell " + std::string(version());
  compute::NullProgress quiet;  // the bar has finished; writing takes no time worth drawing
  const analysis::ExportResult written =
      analysis::export_controller_package(cell, report, package_options, *out, quiet);
  if (written.status == analysis::ExportResult::Status::Refused) {
    ctx.err << "cablecell export: refused: " << written.message << '\n';
    return report.status == analysis::StudyStatus::BadInput ? kBadInput : kInfeasible;
  }
  if (!written.ok()) {
    ctx.err << "cablecell export: --out: " << written.message << '\n';
    return kBadInput;
  }
  if (args.has("--json")) {
    nlohmann::json j = json_document("export", 1);
    j["status"] = "exported";
    j["directory"] = *out;
    j["files"] = written.files;
    j["mode"] = analysis::to_string(*mode);
    j["trajectory"] = report.trajectory_id;
    j["rows"] = written.rows;
    j["energy_J"] = written.energy;
    ctx.out << json_text(j) << '\n';
  } else {
    ctx.out << "exported " << written.rows << " setpoints of trajectory " << report.trajectory_id << " ("
            << analysis::to_string(*mode) << ") to " << *out << ":";
    for (const auto& f : written.files) ctx.out << ' ' << f;
    ctx.out << '\n';
  }
  return kOk;
}

}  // namespace

Command make_export_command() {
  return Command{
      "export",
      "CELL.json --out DIR [--mode online|offline|rmin] [--trajectory ID] [--ros2]",
      "Writes a controller package for one trajectory: config.json (exit points, anchors, cable "
      "limits, bounds and r_opt), setpoints.csv (one row per sample: pose, r, exit points, chord and "
      "unstrained lengths with sag and stretch, end tensions) and, with --ros2, a ROS 2 "
      "JointTrajectory YAML. It runs the whole analysis first and refuses an infeasible case. The "
      "folder is replaced as a whole, never left half written (docs/export-format.md).",
      [] {
        std::vector<OptionSpec> options{example_option()};
        options.push_back({"--out", "DIR", "the package folder (new, empty, or a previous package)"});
        options.push_back({"--mode", "online|offline|rmin",
                           "the case to play: online reconfiguration (default), fixed at r_opt, or "
                           "fixed at r_min"});
        for (auto& o : report_option_specs("--energy")) options.push_back(std::move(o));
        options.push_back({"--ros2", "", "also write trajectory.yaml (trajectory_msgs/JointTrajectory)"});
        options.push_back({"--progress", "", "draw a progress bar on stderr"});
        options.push_back({"--json", "", "print JSON (fields in docs/cli.md)"});
        return options;
      }(),
      0,
      1,
      run_export,
      {},
      {{kOk, "the package was written"},
       {kInfeasible, "the analysis is infeasible: nothing was written"},
       {kBadInput, "a bad cell, trajectory or option value, a folder that cannot be written, or bad usage"}}};
}

}  // namespace cablecell::cli
