// `cablecell bounds` and `cablecell offline`: the box B_r and the offline optimum in it.
#include "cablecell/analysis/jobs.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_progress.hpp"
#include "cli/terminal_text.hpp"

#include <iomanip>
#include <ostream>

namespace cablecell::cli {
namespace {

// The cell's settings with --model and --general.
analysis::AnalysisOptions options_of(const analysis::Workcell& workcell, model::CableModel cable_model,
                                     const Arguments& args) {
  analysis::AnalysisOptions o = workcell.options();
  o.set_cable_model(cable_model);
  o.bounds.use_coupling = !args.has("--general");
  return o;
}

nlohmann::json bounds_json(const model::Cell& cell, const compute::BoundsResult& b) {
  nlohmann::json j;
  j["status"] = compute::to_string(b.status);
  j["certified"] = b.certified();
  j["shrunk"] = b.shrunk;
  if (b.status != compute::BoundsStatus::NoFeasiblePoint) {
    j["r_min"] = parameters_to_json(cell, b.lower);
    j["r_max"] = parameters_to_json(cell, b.upper);
    j["start"] = parameters_to_json(cell, b.start);
    j["search_r_min"] = parameters_to_json(cell, b.search_lower);
    j["search_r_max"] = parameters_to_json(cell, b.search_upper);
  }
  j["evaluations"] = b.evaluations;
  j["certification_points"] = b.certification_points;
  j["seconds_upper"] = b.seconds_upper;
  j["seconds_total"] = b.seconds_total;
  j["notes"] = b.notes;
  return j;
}

void print_bounds(std::ostream& o, const model::Cell& cell, const compute::BoundsResult& b) {
  o << "bounds: " << compute::to_string(b.status) << (b.shrunk ? " (box shrunk during certification)" : "")
    << '\n';
  if (b.status == compute::BoundsStatus::NoFeasiblePoint) return;
  o << "  parameter      r_min      r_max     limits\n" << std::fixed;
  for (Eigen::Index k = 0; k < b.lower.size(); ++k) {
    const auto& p = cell.parameters[static_cast<std::size_t>(k)];
    o << "  " << std::left << std::setw(10) << p.id << std::right << std::setprecision(4) << std::setw(10)
      << b.lower[k] << std::setw(11) << b.upper[k] << "     [" << std::setprecision(2) << p.lower << ", "
      << p.upper << "] m\n";
  }
  if (b.shrunk) {
    o << "  the search reached r_min " << format_vector(b.search_lower, 4) << " and r_max "
      << format_vector(b.search_upper, 4) << "; not every configuration between them is feasible\n";
  }
  o << "  " << b.evaluations << " feasibility checks (" << b.certification_points
    << " for certification); r_max in " << std::setprecision(3) << b.seconds_upper << " s, all in "
    << b.seconds_total << " s\n";
}

struct Run {
  std::optional<LoadedCell> loaded;
  std::unique_ptr<analysis::Workcell> workcell;
  model::CableModel cable_model = model::CableModel::Hefty;
};

std::optional<Run> prepare(const Arguments& args, Context& ctx, const char* command) {
  Run run;
  run.loaded = cell_from_arguments(args, ctx);
  if (!run.loaded || !has_parameters(*run.loaded, ctx, command)) return std::nullopt;
  const auto cable_model = cable_model_from_arguments(args, run.loaded->cell, ctx);
  if (!cable_model) return std::nullopt;
  run.cable_model = *cable_model;
  run.workcell = make_workcell(*run.loaded, ctx);
  if (!run.workcell) return std::nullopt;
  return run;
}

int run_bounds(const Arguments& args, Context& ctx) {
  auto run = prepare(args, ctx, "bounds");
  if (!run) return kBadInput;
  const auto& cell = run->loaded->cell;
  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const auto result = analysis::find_bounds(
      *run->workcell, options_of(*run->workcell, run->cable_model, args).bounds, progress);
  progress.finish();
  if (args.has("--json")) {
    nlohmann::json j = bounds_json(cell, result);
    j["cell"] = run->loaded->source;
    j["model"] = to_string(run->cable_model);
    ctx.out << json_text(j) << '\n';
  } else {
    ctx.out << "cell " << run->loaded->source << ", model " << to_string(run->cable_model) << '\n';
    print_bounds(ctx.out, cell, result);
  }
  return result.certified() ? kOk : kInfeasible;
}

int run_offline(const Arguments& args, Context& ctx) {
  auto run = prepare(args, ctx, "offline");
  if (!run) return kBadInput;
  const auto& cell = run->loaded->cell;
  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const auto [bounds, offline] = analysis::find_offline_optimum(
      *run->workcell, options_of(*run->workcell, run->cable_model, args), progress);
  progress.finish();

  if (args.has("--json")) {
    nlohmann::json j;
    j["cell"] = run->loaded->source;
    j["model"] = to_string(run->cable_model);
    j["bounds"] = bounds_json(cell, bounds);
    j["ok"] = offline.ok;
    if (!offline.ok) j["message"] = offline.message;
    if (offline.ok) {
      j["r_opt"] = parameters_to_json(cell, offline.r_opt);
      j["criterion"] = offline.criterion;
      j["on_upper_bounds"] = offline.on_upper_bounds;
      j["distance_to_upper"] = offline.distance_to_upper;
      j["sum_of_tensions_total"] = offline.f_sum_opt;
      j["optimiser_status"] = offline.optimiser_status;
      j["cross_check"] = {{"method", "LN_BOBYQA"},
                          {"r", parameters_to_json(cell, offline.cross_check_r)},
                          {"criterion", offline.cross_check_criterion}};
      auto poses = nlohmann::json::array();
      for (std::size_t k = 0; k < offline.poses.size(); ++k) {
        poses.push_back({{"pose", pose_to_json(offline.poses[k])},
                         {"f_opt", offline.f_opt[k]},
                         {"f_star", offline.f_star[k]},
                         {"r_star", vector_json(offline.r_star[k])}});
      }
      j["poses"] = poses;
      j["evaluations"] = offline.evaluations;
      j["seconds"] = offline.seconds;
    }
    ctx.out << json_text(j) << '\n';
    return offline.ok ? kOk : kInfeasible;
  }
  auto& o = ctx.out;
  o << "cell " << run->loaded->source << ", model " << to_string(run->cable_model) << '\n';
  print_bounds(o, cell, bounds);
  if (!offline.ok) {
    o << "offline: " << offline.message << '\n';
    return kInfeasible;
  }
  o << std::fixed << "offline optimum (global criterion over " << offline.poses.size()
    << " boundary poses):\n";
  o << "  r_opt = " << format_vector(offline.r_opt, 4) << "  F(r_opt) = " << std::scientific
    << std::setprecision(4) << offline.criterion << std::fixed << "  (" << offline.optimiser_status << ")\n";
  o << "  BOBYQA cross-check: r = " << format_vector(offline.cross_check_r, 4) << "  F = " << std::scientific
    << offline.cross_check_criterion << std::fixed << '\n';
  o << "  r_opt " << (offline.on_upper_bounds ? "lies on" : "does not lie on")
    << " the upper bounds (max distance " << std::setprecision(4) << offline.distance_to_upper
    << " m; the paper: r_opt = r_max)\n";
  o << "  sum of tensions over the poses at r_opt: " << std::setprecision(0) << offline.f_sum_opt << " N; "
    << offline.evaluations << " tension distributions in " << std::setprecision(3) << offline.seconds
    << " s\n";
  return kOk;
}

std::vector<OptionSpec> common_options() {
  return {example_option(),
          {"--model", "straight|hefty|catenary", "cable model; default: the cell's"},
          {"--general", "", "search every parameter on its own (no coupling groups)"},
          {"--progress", "", "draw a progress bar on stderr"},
          {"--json", "", "print JSON (fields in docs/cli.md)"}};
}

}  // namespace

Command make_bounds_command() {
  return Command{
      "bounds",
      "CELL.json [options]",
      "Finds the bounds r_min, r_max on the reconfiguration parameters and certifies the box B_r: every "
      "corner and a seeded sample of interior points are feasible (paper, equation 8 and section VI).",
      common_options(),
      0,
      1,
      run_bounds};
}

Command make_offline_command() {
  return Command{
      "offline",
      "CELL.json [options]",
      "Finds the bounds, then the offline optimum r_opt that minimises the sum of cable tensions over the "
      "boundary poses by the global criterion (paper, equations 11 and 12).",
      common_options(),
      0,
      1,
      run_offline};
}

}  // namespace cablecell::cli
