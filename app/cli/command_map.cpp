// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell map`: the feasible region in two reconfiguration parameters (the others fixed), or
// along a line through r-space with --profile: the worst-case tension margin and clearance over
// the performance set at every point, and what binds there.
#include "cablecell/analysis/feasibility_map.hpp"
#include "cablecell/model/json_document.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_progress.hpp"
#include "cli/terminal_text.hpp"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

namespace cablecell::cli {
namespace {

constexpr const char* kCommand = "cablecell map";

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = std::min(text.find(separator, start), text.size());
    items.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return items;
}

std::optional<double> number(std::string_view text) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<int> integer(std::string_view text) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string known_parameters(const model::Cell& cell) {
  std::string s;
  for (const auto& p : cell.parameters) s += (s.empty() ? "" : ", ") + p.id;
  return s;
}

std::string limits_text(const model::Parameter& p) {
  std::ostringstream s;
  s << '[' << p.lower << ", " << p.upper << "] m";
  return s.str();
}

// The index of parameter `id`, or an error naming the option, the value and the known ids.
std::optional<int> parameter_index(const model::Cell& cell, std::string_view option, std::string_view id,
                                   Context& ctx) {
  for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
    if (cell.parameters[k].id == id) return static_cast<int>(k);
  }
  ctx.err << kCommand << ": " << option << ": '" << std::string(id) << "' is not a parameter of the cell ("
          << known_parameters(cell) << ")\n";
  return std::nullopt;
}

// "ID=TEXT,ID=TEXT": each parameter at most once.
std::optional<std::vector<std::pair<int, std::string_view>>> assignments(const model::Cell& cell,
                                                                         std::string_view option,
                                                                         std::string_view text,
                                                                         Context& ctx) {
  std::vector<std::pair<int, std::string_view>> out;
  for (const std::string_view item : split(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == item.size()) {
      ctx.err << kCommand << ": " << option << ": '" << std::string(item) << "' in '" << std::string(text)
              << "' is not ID=VALUE\n";
      return std::nullopt;
    }
    const auto k = parameter_index(cell, option, item.substr(0, eq), ctx);
    if (!k) return std::nullopt;
    for (const auto& [seen, value] : out) {
      if (seen == *k) {
        ctx.err << kCommand << ": " << option << ": " << std::string(item.substr(0, eq))
                << " is given twice in '" << std::string(text) << "'\n";
        return std::nullopt;
      }
    }
    out.emplace_back(*k, item.substr(eq + 1));
  }
  return out;
}

// A value of parameter k from `option`: finite and inside the parameter's limits.
std::optional<double> parameter_value(const model::Cell& cell, std::string_view option, int k,
                                      std::string_view text, Context& ctx) {
  const auto& p = cell.parameters[static_cast<std::size_t>(k)];
  const auto v = number(text);
  if (!v) {
    ctx.err << kCommand << ": " << option << ": " << p.id << "='" << std::string(text)
            << "' is not a finite number\n";
    return std::nullopt;
  }
  if (*v < p.lower || *v > p.upper) {
    ctx.err << kCommand << ": " << option << ": " << p.id << '=' << std::string(text) << " is outside "
            << p.id << "'s limits " << limits_text(p) << '\n';
    return std::nullopt;
  }
  return v;
}

// ID=VALUE,... of `option` into the values of the parameters it names.
bool read_values(const model::Cell& cell, const Arguments& args, std::string_view option,
                 std::vector<std::optional<double>>& fixed, Context& ctx) {
  const auto text = args.value(option);
  if (!text) return true;
  const auto list = assignments(cell, option, *text, ctx);
  if (!list) return false;
  for (const auto& [k, value] : *list) {
    const auto v = parameter_value(cell, option, k, value, ctx);
    if (!v) return false;
    fixed[static_cast<std::size_t>(k)] = *v;
  }
  return true;
}

// "A:B" with A < B, both finite.
std::optional<std::pair<double, double>> interval(std::string_view option, std::string_view label,
                                                  std::string_view text, Context& ctx) {
  const auto colon = text.find(':');
  const auto a = colon == std::string_view::npos ? std::nullopt : number(text.substr(0, colon));
  const auto b = colon == std::string_view::npos ? std::nullopt : number(text.substr(colon + 1));
  if (!a || !b) {
    ctx.err << kCommand << ": " << option << ": " << std::string(label) << "'" << std::string(text)
            << "' is not LOWER:UPPER (two finite numbers)\n";
    return std::nullopt;
  }
  if (!(*a < *b)) {
    ctx.err << kCommand << ": " << option << ": " << std::string(label) << "'" << std::string(text)
            << "': the lower end must be below the upper\n";
    return std::nullopt;
  }
  return std::pair{*a, *b};
}

bool refuse(const Arguments& args, std::initializer_list<const char*> options, const char* why,
            Context& ctx) {
  for (const char* option : options) {
    if (args.has(option)) {
      ctx.err << kCommand << ": " << option << ": " << why << '\n';
      return true;
    }
  }
  return false;
}

analysis::MapSettings settings_of(const analysis::Workcell& workcell, model::CableModel cable_model,
                                  const Arguments& args) {
  analysis::MapSettings s;
  s.cable_model = cable_model;
  s.check_interference = !args.has("--no-interference");
  s.with_bounds = !args.has("--no-bounds");
  s.bounds = workcell.options().bounds;
  s.bounds.use_coupling = !args.has("--general");
  s.offline = workcell.options().offline;
  return s;
}

void print_context(std::ostream& o, const analysis::MapContext& c) {
  if (!c.searched) return;
  o << "bounds: " << compute::to_string(c.bounds.status);
  if (c.bounds.status != compute::BoundsStatus::NoFeasiblePoint) {
    o << ", r_min " << format_vector(c.bounds.lower, 4) << ", r_max " << format_vector(c.bounds.upper, 4)
      << "; the search reached " << format_vector(c.bounds.search_lower, 4) << " to "
      << format_vector(c.bounds.search_upper, 4);
  }
  o << '\n';
  if (c.offline.ok) o << "r_opt " << format_vector(c.offline.r_opt, 4) << '\n';
}

std::string margin_text(double v) {
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << v << " N";
  return s.str();
}

char map_symbol(const compute::WorstCase& w) {
  if (!w.evaluated) return ' ';
  if (w.interference_failures > 0) return 'x';
  if (w.binding == compute::BindingKind::RankDeficient) return '!';
  return w.feasible() ? '#' : '.';
}

void print_points_summary(std::ostream& o, const model::Cell& cell,
                          const std::vector<compute::WorstCase>& points,
                          const std::vector<compute::ParameterVector>& r, double seconds) {
  std::size_t feasible = 0;
  int best = -1;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (points[k].feasible()) ++feasible;
    if (points[k].evaluated &&
        (best < 0 || points[k].tension_margin > points[static_cast<std::size_t>(best)].tension_margin))
      best = static_cast<int>(k);
  }
  o << feasible << " of " << points.size() << " points feasible, in " << std::fixed << std::setprecision(2)
    << seconds << " s\n";
  if (best >= 0) {
    const auto& w = points[static_cast<std::size_t>(best)];
    o << "largest worst-case tension margin " << margin_text(w.tension_margin)
      << " at r = " << format_vector(r[static_cast<std::size_t>(best)], 4)
      << " (binding: " << analysis::binding_text(cell, w) << ")\n";
  }
}

std::optional<std::map<std::string, std::string>> write_out(const Arguments& args, Context& ctx,
                                                            std::map<std::string, std::string> files) {
  const auto out = args.value("--out");
  if (!out) return std::map<std::string, std::string>{};
  std::string error;
  if (!analysis::write_map_folder(files, *out, &error)) {
    ctx.err << kCommand << ": --out: " << error << '\n';
    return std::nullopt;
  }
  return files;
}

// --out checked before anything runs: a folder the map writer did not write is refused.
bool output_folder_usable(const Arguments& args, Context& ctx) {
  const auto out = args.value("--out");
  std::string error;
  if (out && !model::replaceable_folder(*out, analysis::map_folder_kind(), &error)) {
    ctx.err << kCommand << ": --out: " << error << '\n';
    return false;
  }
  return true;
}

void list_written(std::ostream& o, const Arguments& args, const std::map<std::string, std::string>& files) {
  if (files.empty()) return;
  o << "written:";
  for (const auto& entry : files)
    o << ' ' << (std::filesystem::path(*args.value("--out")) / entry.first).string();
  o << '\n';
}

nlohmann::json written_json(const Arguments& args, const std::map<std::string, std::string>& files) {
  auto j = nlohmann::json::array();
  for (const auto& entry : files)
    j.push_back((std::filesystem::path(*args.value("--out")) / entry.first).string());
  return j;
}

int run_grid(const Arguments& args, Context& ctx, const LoadedCell& loaded,
             const analysis::Workcell& workcell, model::CableModel cable_model) {
  const model::Cell& cell = loaded.cell;
  if (refuse(args, {"--from", "--direction", "--samples", "--span"},
             "applies to a profile; give --profile too", ctx))
    return kBadInput;
  const auto params_text = args.value("--params");
  if (!params_text) {
    ctx.err << kCommand << ": --params P1,P2 is required (the two parameters to map), or --profile\n";
    return kBadInput;
  }
  const auto ids = split(*params_text, ',');
  if (ids.size() != 2) {
    ctx.err << kCommand << ": --params: '" << *params_text << "' must name two parameters, P1,P2\n";
    return kBadInput;
  }
  const auto px = parameter_index(cell, "--params", ids[0], ctx);
  if (!px) return kBadInput;
  const auto py = parameter_index(cell, "--params", ids[1], ctx);
  if (!py) return kBadInput;
  if (*px == *py) {
    ctx.err << kCommand << ": --params: '" << *params_text << "' names " << std::string(ids[0])
            << " twice; map two different parameters\n";
    return kBadInput;
  }

  int nx = 64, ny = 64;
  if (const auto grid = args.value("--grid")) {
    const auto x = grid->find('x');
    const auto a = integer(std::string_view(*grid).substr(0, x));
    const auto b = x == std::string::npos ? a : integer(std::string_view(*grid).substr(x + 1));
    if (!a || !b || *a < 2 || *b < 2 || *a > analysis::kMaxMapSamples || *b > analysis::kMaxMapSamples) {
      ctx.err << kCommand << ": --grid: '" << *grid << "' must be NXxNY (or N) with 2 to "
              << analysis::kMaxMapSamples << " points per axis\n";
      return kBadInput;
    }
    nx = *a;
    ny = *b;
  }

  analysis::MapSettings settings = settings_of(workcell, cable_model, args);
  settings.fixed.assign(cell.parameters.size(), std::nullopt);
  if (!read_values(cell, args, "--fix", settings.fixed, ctx)) return kBadInput;
  for (const int k : {*px, *py}) {
    if (settings.fixed[static_cast<std::size_t>(k)]) {
      ctx.err << kCommand << ": --fix: " << cell.parameters[static_cast<std::size_t>(k)].id
              << " is mapped (--params); fix only the other parameters\n";
      return kBadInput;
    }
  }

  compute::MapAxis ax{*px, 1, 0, nx};  // lower > upper: the parameter's range
  compute::MapAxis ay{*py, 1, 0, ny};
  if (const auto text = args.value("--range")) {
    const auto list = assignments(cell, "--range", *text, ctx);
    if (!list) return kBadInput;
    for (const auto& [k, value] : *list) {
      const auto& p = cell.parameters[static_cast<std::size_t>(k)];
      if (k != *px && k != *py) {
        ctx.err << kCommand << ": --range: " << p.id << " is not mapped (--params " << *params_text
                << "); give its value with --fix\n";
        return kBadInput;
      }
      const auto span = interval("--range", p.id + "=", value, ctx);
      if (!span) return kBadInput;
      if (span->first < p.lower || span->second > p.upper) {
        ctx.err << kCommand << ": --range: " << p.id << '=' << std::string(value) << " is outside " << p.id
                << "'s limits " << limits_text(p) << '\n';
        return kBadInput;
      }
      compute::MapAxis& a = k == *px ? ax : ay;
      a.lower = span->first;
      a.upper = span->second;
    }
  }
  if (!output_folder_usable(args, ctx)) return kBadInput;

  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  const analysis::MapStudy study = analysis::map_feasible_region(workcell, settings, ax, ay, progress);
  progress.finish();
  const compute::FeasibilityMap& m = study.map;

  std::map<std::string, std::string> files;
  if (args.has("--out")) {
    files = {{"map.json", model::json_document_text(analysis::map_json(cell, study), 1) + "\n"},
             {"map.csv", analysis::map_csv(cell, study)},
             {"map.svg", analysis::map_svg(cell, study)}};
  }
  const auto written = write_out(args, ctx, std::move(files));
  if (!written) return kBadInput;
  std::size_t feasible = 0;
  for (const auto& w : m.points) feasible += w.feasible() ? 1U : 0U;

  if (args.has("--json")) {
    nlohmann::json j = analysis::map_json(cell, study);
    j["cell"] = loaded.source;
    j["files"] = written_json(args, *written);
    ctx.out << json_text(j) << '\n';
    return feasible > 0 ? kOk : kInfeasible;
  }
  auto& o = ctx.out;
  const auto& xp = cell.parameters[static_cast<std::size_t>(*px)];
  const auto& yp = cell.parameters[static_cast<std::size_t>(*py)];
  o << "cell " << loaded.source << ", model " << to_string(cable_model)
    << (settings.check_interference ? "" : ", interference not checked") << '\n';
  print_context(o, study.context);
  o << "map " << xp.id << " x " << yp.id << ": " << nx << " x " << ny << " points, " << xp.id << " in ["
    << std::setprecision(4) << m.x.lower << ", " << m.x.upper << "] m, " << yp.id << " in [" << m.y.lower
    << ", " << m.y.upper << "] m\n";
  for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
    if (static_cast<int>(k) == *px || static_cast<int>(k) == *py) continue;
    o << "  " << cell.parameters[k].id << " = " << std::fixed << std::setprecision(4)
      << m.fixed[static_cast<Eigen::Index>(k)] << " m (" << analysis::to_string(study.context.fixed_source[k])
      << ")\n";
  }
  std::vector<compute::ParameterVector> r;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) r.push_back(m.configuration(i, j));
  print_points_summary(o, cell, m.points, r, study.seconds);
  if (nx <= 100) {
    o << yp.id << " from " << std::setprecision(3) << m.y.upper << " (top) to " << m.y.lower << " m, "
      << xp.id << " from " << m.x.lower << " (left) to " << m.x.upper
      << " m; # feasible, . tension limits, x interference, ! rank deficient\n";
    for (int j = ny - 1; j >= 0; --j) {
      std::string line = "  ";
      for (int i = 0; i < nx; ++i) line += map_symbol(m.at(i, j));
      o << line << '\n';
    }
  }
  list_written(o, args, *written);
  return feasible > 0 ? kOk : kInfeasible;
}

int run_profile(const Arguments& args, Context& ctx, const LoadedCell& loaded,
                const analysis::Workcell& workcell, model::CableModel cable_model) {
  const model::Cell& cell = loaded.cell;
  if (refuse(args, {"--params", "--grid", "--fix", "--range"}, "applies to a map; a profile takes --from",
             ctx))
    return kBadInput;
  const auto direction_text = args.value("--direction");
  if (!direction_text) {
    ctx.err << kCommand << ": --direction is required with --profile (ID=VALUE,... or group:ID)\n";
    return kBadInput;
  }
  const int p = static_cast<int>(cell.parameters.size());
  compute::ParameterVector direction = compute::ParameterVector::Zero(p);
  if (direction_text->rfind("group:", 0) == 0) {
    const auto k = parameter_index(cell, "--direction", std::string_view(*direction_text).substr(6), ctx);
    if (!k) return kBadInput;
    for (const auto& group : workcell.geometry().coupling_groups()) {
      if (std::find(group.begin(), group.end(), *k) == group.end()) continue;
      for (const int member : group) direction[member] = 1;
    }
  } else {
    const auto list = assignments(cell, "--direction", *direction_text, ctx);
    if (!list) return kBadInput;
    for (const auto& [k, value] : *list) {
      const auto v = number(value);
      if (!v) {
        ctx.err << kCommand << ": --direction: " << cell.parameters[static_cast<std::size_t>(k)].id << "='"
                << std::string(value) << "' is not a finite number\n";
        return kBadInput;
      }
      direction[k] = *v;
    }
  }
  if (!(direction.norm() > 0) || !std::isfinite(direction.norm())) {
    ctx.err << kCommand << ": --direction: '" << *direction_text
            << "' is zero; give a direction in r-space\n";
    return kBadInput;
  }
  std::vector<std::optional<double>> from(cell.parameters.size());
  if (!read_values(cell, args, "--from", from, ctx)) return kBadInput;
  int samples = 101;
  if (const auto text = args.value("--samples")) {
    const auto n = integer(*text);
    if (!n || *n < 2 || *n > analysis::kMaxProfileSamples) {
      ctx.err << kCommand << ": --samples: '" << *text << "' must be a whole number from 2 to "
              << analysis::kMaxProfileSamples << '\n';
      return kBadInput;
    }
    samples = *n;
  }
  std::optional<std::pair<double, double>> span;
  if (const auto text = args.value("--span")) {
    span = interval("--span", "", *text, ctx);
    if (!span) return kBadInput;
  }
  if (!output_folder_usable(args, ctx)) return kBadInput;

  analysis::MapSettings settings = settings_of(workcell, cable_model, args);
  TerminalProgress progress(ctx.progress_stream(),
                            args.has("--progress") || (ctx.terminal && !args.has("--json")));
  // The start point first (it may come from the bound search), then the span checked against it.
  const analysis::MapContext context = [&] {
    analysis::MapSettings s = settings;
    s.fixed = from;
    return analysis::map_context(workcell, s, progress);
  }();
  const compute::CellGeometry& g = workcell.geometry();
  const auto inside = compute::line_span_in_box(context.fixed, direction, g.lower(), g.upper());
  if (inside.first > inside.second) {
    ctx.err << kCommand << ": --from: " << format_vector(context.fixed, 4)
            << " is outside the parameters' limits\n";
    return kBadInput;
  }
  if (span) {
    const double slack = 1e-9 * std::max(1.0, std::abs(inside.second - inside.first));
    if (span->first < inside.first - slack || span->second > inside.second + slack) {
      ctx.err << kCommand << ": --span: " << *args.value("--span")
              << " leaves the parameters' limits; along this line t may go from " << std::setprecision(6)
              << inside.first << " to " << inside.second << " m\n";
      return kBadInput;
    }
  }
  const auto [t_lower, t_upper] = span ? *span : inside;
  settings.with_bounds = false;  // already searched, if asked: the context is reused below
  analysis::ProfileStudy study;
  {
    std::vector<std::optional<double>> start(cell.parameters.size());
    for (std::size_t k = 0; k < start.size(); ++k) start[k] = context.fixed[static_cast<Eigen::Index>(k)];
    study = analysis::profile_feasible_region(workcell, settings, start, direction, t_lower, t_upper, samples,
                                              progress);
    study.context = context;
  }
  progress.finish();
  const compute::FeasibilityProfile& pr = study.profile;

  std::map<std::string, std::string> files;
  if (args.has("--out")) {
    files = {{"map.json", model::json_document_text(analysis::profile_json(cell, study), 1) + "\n"},
             {"map.csv", analysis::profile_csv(cell, study)},
             {"map.svg", analysis::profile_svg(cell, study)}};
  }
  const auto written = write_out(args, ctx, std::move(files));
  if (!written) return kBadInput;
  std::size_t feasible = 0;
  for (const auto& w : pr.points) feasible += w.feasible() ? 1U : 0U;
  if (args.has("--json")) {
    nlohmann::json j = analysis::profile_json(cell, study);
    j["cell"] = loaded.source;
    j["files"] = written_json(args, *written);
    ctx.out << json_text(j) << '\n';
    return feasible > 0 ? kOk : kInfeasible;
  }
  auto& o = ctx.out;
  o << "cell " << loaded.source << ", model " << to_string(cable_model)
    << (settings.check_interference ? "" : ", interference not checked") << '\n';
  print_context(o, study.context);
  o << "profile from r0 = " << format_vector(pr.from, 4) << " along " << format_vector(pr.direction, 4)
    << ", t in [" << std::setprecision(4) << t_lower << ", " << t_upper << "] m, " << samples << " samples\n";
  std::vector<compute::ParameterVector> r;
  for (std::size_t k = 0; k < pr.points.size(); ++k) r.push_back(pr.configuration(k));
  print_points_summary(o, cell, pr.points, r, study.seconds);
  // Where feasibility changes along the line.
  for (std::size_t k = 1; k < pr.points.size(); ++k) {
    if (pr.points[k].feasible() == pr.points[k - 1].feasible()) continue;
    const auto& w = pr.points[k].feasible() ? pr.points[k - 1] : pr.points[k];
    o << "  " << (pr.points[k].feasible() ? "enters" : "leaves")
      << " the feasible region between t = " << std::setprecision(4) << pr.t[k - 1] << " and " << pr.t[k]
      << " m (" << analysis::binding_text(cell, w) << ")\n";
  }
  list_written(o, args, *written);
  return feasible > 0 ? kOk : kInfeasible;
}

int run_map(const Arguments& args, Context& ctx) {
  const auto loaded = cell_from_arguments(args, ctx);
  if (!loaded || !has_parameters(*loaded, ctx, "map")) return kBadInput;
  const auto cable_model = cable_model_from_arguments(args, loaded->cell, ctx);
  if (!cable_model) return kBadInput;
  if (!args.has("--profile") && loaded->cell.parameters.size() < 2) {
    ctx.err << kCommand << ": the cell has one parameter; a map needs two (use --profile for a line)\n";
    return kBadInput;
  }
  const auto workcell = make_workcell(*loaded, ctx);
  if (!workcell) return kBadInput;
  return args.has("--profile") ? run_profile(args, ctx, *loaded, *workcell, *cable_model)
                               : run_grid(args, ctx, *loaded, *workcell, *cable_model);
}

}  // namespace

Command make_map_command() {
  return Command{
      "map",
      "CELL.json --params P1,P2 [--grid NXxNY] [--fix ID=V,...] [--range ID=A:B,...] | CELL.json --profile "
      "--direction ID=V,...|group:ID [--from ID=V,...] [--samples N] [--span A:B]",
      "Maps the feasible region in two reconfiguration parameters, the others fixed: at every point of a "
      "grid, the worst-case tension margin and the smallest clearance over the whole performance set, and "
      "the cable limit or interference pair that binds there. With --profile, the same along a line "
      "r0 + t d through r-space. The bound search's boxes and r_opt are drawn on the map.",
      {example_option(),
       {"--params", "P1,P2", "the two parameters to map (x, then y)"},
       {"--grid", "NXxNY", "points per axis, 2 to 512 each (N for NxN); default 64x64"},
       {"--fix", "ID=V,...", "values of the other parameters (m); default the certified box's centre"},
       {"--range", "ID=A:B,...", "range of a mapped parameter (m); default its limits in the cell"},
       {"--profile", "", "a profile along a line instead of a map"},
       {"--from", "ID=V,...", "profile: the start r0 (m); parameters not given: as the map's fixed values"},
       {"--direction", "ID=V,...|group:ID",
        "profile: the direction d (components not given are 0; group:ID moves ID's coupling group together)"},
       {"--samples", "N", "profile: points along the line, 2 to 10001; default 101"},
       {"--span", "A:B",
        "profile: t from A to B (m along the unit direction); default the line inside the limits"},
       {"--model", "straight|hefty|catenary", "cable model; default: the cell's"},
       {"--no-interference", "", "tension limits only"},
       {"--no-bounds", "", "skip the bound search (no boxes, no r_opt; defaults from the limits' centres)"},
       {"--general", "", "bound search without coupling groups"},
       {"--out", "DIR", "write map.json, map.csv and map.svg (a new, empty or earlier map folder)"},
       {"--progress", "", "draw a progress bar on stderr"},
       {"--json", "", "print JSON (format cablecell-map, docs/cli.md)"}},
      0,
      1,
      run_map,
      {},
      {{kOk, "at least one point of the map or profile is feasible (the files are written)"},
       {kInfeasible, "no point is feasible: the region mapped holds no feasible configuration"},
       {kBadInput, "a bad cell, option value or usage, or an output folder that is not ours"}}};
}

}  // namespace cablecell::cli
