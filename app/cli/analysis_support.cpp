// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli/analysis_support.hpp"

#include "cablecell/model/validation.hpp"

#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/examples.hpp"
#include "cli/commands.hpp"

#include <charconv>
#include <numbers>
#include <ostream>
#include <sstream>

namespace cablecell::cli {

bool has_parameters(const LoadedCell& loaded, Context& ctx, std::string_view command) {
  if (!loaded.cell.parameters.empty()) return true;
  ctx.err << "cablecell " << command << ": " << loaded.source
          << ": /parameters is empty: a cell without reconfiguration parameters has no bounds, optimum or "
             "reconfiguration to compute (tensions and feasibility work at its fixed geometry)\n";
  return false;
}

OptionSpec example_option() {
  return {"--example", "NAME", "use a bundled example cell instead of CELL.json"};
}

OptionSpec configuration_option() {
  return {"--r", "r1,...,rp", "the configuration (m); default: the cell's initial values"};
}

std::optional<LoadedCell> cell_from_arguments(const Arguments& args, Context& ctx) {
  if (const auto name = args.value("--example")) {
    if (!args.positional.empty()) {
      ctx.err << "cablecell: give either CELL.json or --example NAME, not both\n";
      return std::nullopt;
    }
    if (model::example_json(*name).empty()) {
      ctx.err << "cablecell: --example: unknown example '" << *name << "'; known:";
      for (const auto& n : model::example_names()) ctx.err << ' ' << n;
      ctx.err << '\n';
      return std::nullopt;
    }
    return LoadedCell{model::example_cell(*name), {}, "example " + *name};
  }
  if (args.positional.empty()) {
    ctx.err << "cablecell: a cell is needed: CELL.json or --example NAME\n";
    return std::nullopt;
  }
  LoadedCell loaded;
  auto cell = load_cell_argument(args.positional.front(), ctx, &loaded.base_dir);
  if (!cell) return std::nullopt;
  loaded.cell = std::move(*cell);
  loaded.source = args.positional.front();
  return loaded;
}

std::unique_ptr<analysis::Workcell> make_workcell(const LoadedCell& loaded, Context& ctx) {
  try {
    return std::make_unique<analysis::Workcell>(loaded.cell, loaded.base_dir);
  } catch (const std::exception& e) {
    ctx.err << "cablecell: " << loaded.source << ": " << e.what() << '\n';
    return nullptr;
  }
}

std::optional<compute::ParameterVector> configuration_from_arguments(const Arguments& args,
                                                                     const model::Cell& cell, Context& ctx) {
  const auto p = static_cast<int>(cell.parameters.size());
  compute::ParameterVector r(p);
  if (const auto text = args.value("--r")) {
    const auto values = parse_numbers("--r", *text, p, ctx);
    if (!values) return std::nullopt;
    for (int k = 0; k < p; ++k) {
      const auto& param = cell.parameters[static_cast<std::size_t>(k)];
      const double v = (*values)[static_cast<std::size_t>(k)];
      if (v < param.lower || v > param.upper) {
        ctx.err << "cablecell: --r: " << param.id << " = " << v << " is outside its limits [" << param.lower
                << ", " << param.upper << "] m\n";
        return std::nullopt;
      }
      r[k] = v;
    }
    return r;
  }
  for (int k = 0; k < p; ++k) r[k] = cell.parameters[static_cast<std::size_t>(k)].initial;
  return r;
}

std::optional<analysis::AnalysisOptions> analysis_options_from_arguments(const Arguments& args,
                                                                         const model::Cell& cell,
                                                                         Context& ctx, const char* command,
                                                                         const char* energy_option) {
  const auto cable_model = cable_model_from_arguments(args, cell, ctx);
  if (!cable_model) return std::nullopt;
  analysis::AnalysisOptions options = analysis::analysis_options(cell);
  options.set_cable_model(*cable_model);
  if (const auto text = args.value(energy_option)) {
    if (*text == "absolute") {
      options.mode = compute::EnergyMode::Absolute;
    } else if (*text == "motoring") {
      options.mode = compute::EnergyMode::Motoring;
    } else if (*text == "regenerative") {
      options.mode = compute::EnergyMode::Regenerative;
    } else {
      ctx.err << "cablecell " << command << ": " << energy_option << ": '" << *text
              << "' is not absolute, motoring or regenerative\n";
      return std::nullopt;
    }
  }
  if (const auto text = args.value("--iterations")) {
    int n = 0;
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), n);
    if (ec != std::errc() || ptr != text->data() + text->size() || n < 1 || n > 1000) {
      ctx.err << "cablecell " << command << ": --iterations: '" << *text
              << "' is not a whole number in 1..1000\n";
      return std::nullopt;
    }
    options.online_iterations = n;
  }
  if (const auto text = args.value("--step")) {
    const auto v = parse_numbers("--step", *text, 1, ctx);
    if (!v) return std::nullopt;
    // The cell file's limits (/analysis/online_step): finer than a drive positions, or a step
    // larger than any cell, is no step.
    if (!((*v)[0] >= model::kMinOnlineStep && (*v)[0] <= model::kMaxLength)) {
      ctx.err << "cablecell " << command << ": --step: '" << *text << "' must be from "
              << model::kMinOnlineStep << " to " << model::kMaxLength << " m\n";
      return std::nullopt;
    }
    options.online_step = (*v)[0];
  }
  return options;
}

std::optional<std::string> trajectory_from_arguments(const Arguments& args, const model::Cell& cell,
                                                     Context& ctx, const char* command) {
  const auto given = args.value("--trajectory");
  // An empty id ("" from an unset shell variable) is a mistake, not a request for the default.
  if (given && given->empty()) {
    ctx.err << "cablecell " << command << ": --trajectory: an empty id; give one of:";
    for (const auto& t : cell.trajectories) ctx.err << ' ' << t.id;
    if (cell.trajectories.empty()) ctx.err << " none";
    ctx.err << ", or leave the option out for the cell's first\n";
    return std::nullopt;
  }
  std::string id = given.value_or("");
  if (!id.empty() && cell.find_trajectory(id) == nullptr) {
    ctx.err << "cablecell " << command << ": --trajectory: no trajectory '" << id << "' in the cell; it has:";
    for (const auto& t : cell.trajectories) ctx.err << ' ' << t.id;
    if (cell.trajectories.empty()) ctx.err << " none";
    ctx.err << '\n';
    return std::nullopt;
  }
  return id;
}

std::vector<OptionSpec> report_option_specs(const char* energy_option) {
  return {{"--trajectory", "ID", "the trajectory to follow; default: the cell's first"},
          {"--model", "straight|hefty|catenary", "cable model; default: the cell's"},
          {energy_option, "absolute|motoring|regenerative", "how energy is counted; default: the cell's"},
          {"--iterations", "N", "LBFGS iterations per online sample; default: the cell's"},
          {"--step", "DR", "online step Δr per sample (m); default: the cell's"}};
}

std::optional<model::CableModel> cable_model_from_arguments(const Arguments& args, const model::Cell& cell,
                                                            Context& ctx) {
  const auto text = args.value("--model");
  if (!text) return cell.analysis.cable_model;
  if (*text == "straight") return model::CableModel::Straight;
  if (*text == "hefty") return model::CableModel::Hefty;
  if (*text == "catenary") return model::CableModel::Catenary;
  ctx.err << "cablecell: --model: '" << *text << "' is not a cable model (straight, hefty or catenary)\n";
  return std::nullopt;
}

nlohmann::json vector_json(const Eigen::Ref<const Eigen::VectorXd>& r) {
  auto j = nlohmann::json::array();
  for (Eigen::Index k = 0; k < r.size(); ++k) j.push_back(r[k]);
  return j;
}

nlohmann::json matrix_json(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  auto rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    auto row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json pose_to_json(const compute::Pose& pose) {
  const double deg = 180.0 / std::numbers::pi;
  return {{"position_m", {pose.position.x(), pose.position.y(), pose.position.z()}},
          {"angles_deg", {pose.angles.x() * deg, pose.angles.y() * deg, pose.angles.z() * deg}}};
}

nlohmann::json parameters_to_json(const model::Cell& cell, const compute::ParameterVector& r) {
  auto j = nlohmann::json::object();
  for (Eigen::Index k = 0; k < r.size(); ++k) j[cell.parameters[static_cast<std::size_t>(k)].id] = r[k];
  return j;
}

std::string format_vector(const compute::ParameterVector& r, int precision) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << '(';
  for (Eigen::Index k = 0; k < r.size(); ++k) s << (k ? ", " : "") << r[k];
  s << ')';
  return s.str();
}

}  // namespace cablecell::cli
