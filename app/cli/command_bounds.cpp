// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell bounds` and `cablecell offline`: the box B_r and the offline optimum in it, and with
// --trajectory the fixed configuration in it that is best along that trajectory.
#include "cablecell/analysis/jobs.hpp"
#include "cablecell/model/names.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_progress.hpp"
#include "cli/terminal_text.hpp"

#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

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
    j.update(json_document("bounds", 1));
    j["cell"] = run->loaded->source;
    j["model"] = to_string(run->cable_model);
    ctx.out << json_text(j) << '\n';
  } else {
    ctx.out << "cell " << run->loaded->source << ", model " << to_string(run->cable_model) << '\n';
    print_bounds(ctx.out, cell, result);
  }
  return result.certified() ? kOk : kInfeasible;
}

std::string criterion_unit(compute::TrajectoryCriterion c) {
  return c == compute::TrajectoryCriterion::Energy ? " J" : " N";
}

std::string scientific_text(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(4) << v;
  return s.str();
}

nlohmann::json trajectory_optimum_json(const model::Cell& cell, const analysis::TrajectoryOptimumStudy& s) {
  const compute::TrajectoryOptimum& o = s.optimum;
  nlohmann::json j;
  j["trajectory"] = s.trajectory_id;
  // The criterion's values are energies (J) or sums of tensions (N).
  j["unit"] = o.criterion == compute::TrajectoryCriterion::Energy ? "J" : "N";
  j["samples"] = s.trajectory.samples.size();
  j["criterion"] = compute::to_string(o.criterion);
  j["energy_mode"] = compute::to_string(o.mode);
  j["ok"] = s.ok;
  if (!s.ok) j["message"] = s.message;
  if (!s.ok) return j;
  j["r"] = parameters_to_json(cell, o.r);
  j["value"] = o.value;
  j["energy_J"] = o.energy.total;
  j["sum_of_tensions_N"] = o.sum_of_tensions;
  j["tension_margin_N"] = o.tension_margin;
  j["interference_checked"] = o.interference_checked;
  if (o.interference_checked) j["interference_margin_m"] = o.interference_margin;
  j["interference_rejected"] = o.interference_rejected;
  j["at_r_min"] = {{"value", s.at_r_min.value}, {"feasible", s.at_r_min.feasible()}};
  if (s.offline.ok) j["at_r_opt"] = {{"value", s.at_r_opt.value}, {"feasible", s.at_r_opt.feasible()}};
  j["grid"] = {{"points_per_parameter", o.grid_points},
               {"size", o.grid_size},
               {"feasible", o.grid_feasible},
               {"best_r", parameters_to_json(cell, o.grid_best_r)},
               {"best_value", o.grid_best_value}};
  j["local"] = {{"method", "LD_SLSQP"},
                {"r", parameters_to_json(cell, o.local_r)},
                {"value", o.local_value},
                {"status", o.optimiser_status}};
  j["cross_check"] = {{"method", "LN_COBYLA"},
                      {"r", parameters_to_json(cell, o.cross_check_r)},
                      {"value", o.cross_check_value},
                      {"status", o.cross_check_status}};
  j["evaluations"] = o.evaluations;
  j["seconds"] = o.seconds;
  return j;
}

void print_trajectory_optimum(std::ostream& o, const analysis::TrajectoryOptimumStudy& s) {
  const compute::TrajectoryOptimum& t = s.optimum;
  const std::string unit = criterion_unit(t.criterion);
  const bool energy = t.criterion == compute::TrajectoryCriterion::Energy;
  o << "trajectory optimum along " << s.trajectory_id << " (" << s.trajectory.samples.size() << " samples), "
    << (energy ? std::string("energy counted ") + compute::to_string(t.mode) : std::string("sum of tensions"))
    << ", r fixed in B_r:\n";
  if (!s.ok) {
    o << "  " << s.message << '\n';
    return;
  }
  o << "  r = " << format_vector(t.r, 4) << "  " << (energy ? "E" : "Σ τ") << " = "
    << scientific_text(t.value) << unit << "  (LD_SLSQP: " << t.optimiser_status << ")\n";
  o << "  COBYLA cross-check: r = " << format_vector(t.cross_check_r, 4) << "  "
    << scientific_text(t.cross_check_value) << unit << '\n';
  o << "  grid: " << t.grid_points << " points per parameter, " << t.grid_feasible << " of " << t.grid_size
    << " feasible, best " << scientific_text(t.grid_best_value) << unit << '\n';
  o << "  at r_min: "
    << (s.at_r_min.feasible() ? scientific_text(s.at_r_min.value) + unit : std::string("infeasible"));
  if (s.offline.ok) {
    o << ", at r_opt: "
      << (s.at_r_opt.feasible() ? scientific_text(s.at_r_opt.value) + unit : std::string("infeasible"));
    if (s.at_r_opt.feasible() && s.at_r_opt.value != 0) {
      o << " (" << std::fixed << std::setprecision(2)
        << 100.0 * (s.at_r_opt.value - t.value) / s.at_r_opt.value << " % less at the trajectory optimum)";
    }
  }
  o << '\n';
  if (!energy)
    o << "  energy at the optimum (" << compute::to_string(t.mode) << "): " << scientific_text(t.energy.total)
      << " J\n";
  o << "  every sample feasible, least tension margin " << std::fixed << std::setprecision(1)
    << t.tension_margin << " N; " << t.evaluations << " trajectory evaluations in " << std::setprecision(2)
    << t.seconds << " s\n";
  if (t.interference_checked) {
    o << "  every sample interference-free, least clearance " << std::setprecision(3) << t.interference_margin
      << " m";
    if (t.interference_rejected > 0)
      o << " (" << t.interference_rejected << " better configurations interfere)";
    o << '\n';
  }
}

int run_trajectory_optimum(const Arguments& args, Context& ctx, Run& run) {
  const auto& cell = run.loaded->cell;
  const auto trajectory = trajectory_from_arguments(args, cell, ctx, "offline");
  if (!trajectory) return kBadInput;
  compute::TrajectoryCriterion criterion = compute::TrajectoryCriterion::Energy;
  if (const auto text = args.value("--criterion");
      text && !compute::trajectory_criterion_from_string(*text, criterion)) {
    ctx.err << "cablecell offline: --criterion: '" << *text << "' is not energy or tensions\n";
    return kBadInput;
  }
  // The energy count as `report` reads it (--energy, default the cell's).
  const auto read = analysis_options_from_arguments(args, cell, ctx, "offline", "--energy");
  if (!read) return kBadInput;
  analysis::AnalysisOptions options = options_of(*run.workcell, run.cable_model, args);
  options.mode = read->mode;

  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const analysis::TrajectoryOptimumStudy s =
      analysis::find_trajectory_optimum(*run.workcell, *trajectory, options, criterion, progress);
  progress.finish();
  if (s.bad_input) {
    ctx.err << "cablecell offline: --trajectory: " << s.message << '\n';
    return kBadInput;
  }
  if (args.has("--json")) {
    nlohmann::json j = json_document("offline", 1);
    j["cell"] = run.loaded->source;
    j["model"] = to_string(run.cable_model);
    j["bounds"] = bounds_json(cell, s.bounds);
    j["ok"] = s.offline.ok;
    if (!s.offline.ok) j["message"] = s.offline.message;
    if (s.offline.ok) {
      j["r_opt"] = parameters_to_json(cell, s.offline.r_opt);
      j["criterion"] = s.offline.criterion;
      j["on_upper_bounds"] = s.offline.on_upper_bounds;
    }
    j["trajectory_optimum"] = trajectory_optimum_json(cell, s);
    ctx.out << json_text(j) << '\n';
    return s.ok ? kOk : kInfeasible;
  }
  auto& o = ctx.out;
  o << "cell " << run.loaded->source << ", model " << to_string(run.cable_model) << '\n';
  print_bounds(o, cell, s.bounds);
  if (s.offline.ok) {
    o << "offline optimum over the boundary poses: r_opt = " << format_vector(s.offline.r_opt, 4) << '\n';
  } else {
    o << "offline: " << s.offline.message << '\n';
  }
  print_trajectory_optimum(o, s);
  return s.ok ? kOk : kInfeasible;
}

int run_offline(const Arguments& args, Context& ctx) {
  auto run = prepare(args, ctx, "offline");
  if (!run) return kBadInput;
  if (args.has("--trajectory")) return run_trajectory_optimum(args, ctx, *run);
  if (args.has("--energy")) {
    ctx.err << "cablecell offline: --energy: applies to the optimum along a trajectory; give --trajectory ID "
               "too\n";
    return kBadInput;
  }
  analysis::AnalysisOptions options = options_of(*run->workcell, run->cable_model, args);
  if (const auto text = args.value("--criterion")) {
    const auto criterion = model::value_of<model::OfflineCriterion>(*text);
    if (!criterion) {
      ctx.err << "cablecell offline: --criterion: '" << *text
              << "' is not tensions or compliance (energy needs --trajectory ID)\n";
      return kBadInput;
    }
    options.offline.criterion = *criterion;
  }
  const bool compliance = options.offline.criterion == model::OfflineCriterion::Compliance;
  const auto& cell = run->loaded->cell;
  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const auto [bounds, offline] = analysis::find_offline_optimum(*run->workcell, options, progress);
  progress.finish();

  if (args.has("--json")) {
    nlohmann::json j = json_document("offline", 1);
    j["cell"] = run->loaded->source;
    j["model"] = to_string(run->cable_model);
    j["bounds"] = bounds_json(cell, bounds);
    j["ok"] = offline.ok;
    if (!offline.ok) j["message"] = offline.message;
    if (offline.ok) {
      j["r_opt"] = parameters_to_json(cell, offline.r_opt);
      j["criterion"] = offline.criterion;
      j["pose_criterion"] = model::to_string(offline.pose_criterion);
      j["on_upper_bounds"] = offline.on_upper_bounds;
      j["distance_to_upper_m"] = offline.distance_to_upper;
      j[compliance ? "compliance_m_per_N" : "sum_of_tensions_N"] = offline.f_sum_opt;
      j["optimiser_status"] = offline.optimiser_status;
      j["cross_check"] = {{"method", "LN_BOBYQA"},
                          {"r", parameters_to_json(cell, offline.cross_check_r)},
                          {"criterion", offline.cross_check_criterion}};
      auto poses = nlohmann::json::array();
      for (std::size_t k = 0; k < offline.poses.size(); ++k) {
        poses.push_back({{"pose", pose_to_json(offline.poses[k])},
                         {compliance ? "f_opt_m_per_N" : "f_opt_N", offline.f_opt[k]},
                         {compliance ? "f_star_m_per_N" : "f_star_N", offline.f_star[k]},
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
  o << std::fixed << "offline optimum (global criterion over " << offline.poses.size() << " boundary poses, "
    << (compliance ? "compliance in the softest direction" : "sum of tensions") << " per pose):\n";
  o << "  r_opt = " << format_vector(offline.r_opt, 4) << "  F(r_opt) = " << std::scientific
    << std::setprecision(4) << offline.criterion << std::fixed << "  (" << offline.optimiser_status << ")\n";
  o << "  BOBYQA cross-check: r = " << format_vector(offline.cross_check_r, 4) << "  F = " << std::scientific
    << offline.cross_check_criterion << std::fixed << '\n';
  o << "  r_opt " << (offline.on_upper_bounds ? "lies on" : "does not lie on")
    << " the upper bounds (max distance " << std::setprecision(4) << offline.distance_to_upper
    << " m; the paper: r_opt = r_max)\n";
  if (compliance) {
    o << "  compliance summed over the poses at r_opt: " << std::scientific << std::setprecision(4)
      << offline.f_sum_opt << std::fixed << " m/N; ";
  } else {
    o << "  sum of tensions over the poses at r_opt: " << std::setprecision(0) << offline.f_sum_opt << " N; ";
  }
  o << offline.evaluations << " tension distributions in " << std::setprecision(3) << offline.seconds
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
      run_bounds,
      {},
      {{kOk, "the box B_r is certified"},
       {kInfeasible, "no feasible configuration, or the search was cancelled"},
       {kBadInput, "a bad cell (or one without parameters), option value or usage"}}};
}

Command make_offline_command() {
  return Command{
      "offline",
      "CELL.json [options]",
      "Finds the bounds, then the offline optimum r_opt that minimises the sum of cable tensions (or, with "
      "--criterion compliance, the platform's compliance in its softest direction) over the "
      "boundary poses by the global criterion (paper, equations 11 and 12). With --trajectory, then the "
      "configuration in B_r, fixed along that trajectory, of least energy (or sum of tensions) over its "
      "samples, every sample feasible.",
      [] {
        std::vector<OptionSpec> options = common_options();
        options.push_back(
            {"--trajectory", "ID", "also the optimum fixed configuration along this trajectory"});
        options.push_back(
            {"--criterion", "tensions|compliance|energy",
             "per boundary pose: the sum of tensions or the compliance 1/λ_min; default: the cell's "
             "offline_criterion. With --trajectory: the energy (default) or the sum of tensions over "
             "the samples"});
        options.push_back({"--energy", "absolute|motoring|regenerative",
                           "with --trajectory: how energy is counted; default: the cell's"});
        return options;
      }(),
      0,
      1,
      run_offline,
      {{"--mode", "--energy"}},
      {{kOk, "the optimum was found"},
       {kInfeasible,
        "no certified box, or no configuration in it keeps every sample of the trajectory feasible"},
       {kBadInput, "a bad cell, trajectory id, option value or usage"}}};
}

}  // namespace cablecell::cli
