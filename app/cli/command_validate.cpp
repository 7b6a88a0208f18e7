// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell validate CELL.json [--json]`: every problem of a cell file, one a line.
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/model/cell_io.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_text.hpp"

#include <nlohmann/json.hpp>

#include <ostream>

namespace cablecell::cli {
namespace {

// The loader checks each field; planning a trajectory finds what only the whole trajectory
// shows (a duration past the sample limit, limits that make a move take forever). `report`
// would refuse the same.
model::Loaded<model::Cell> load_and_plan(const std::string& path, Context& ctx) {
  auto loaded = load_cell_source(path, ctx);
  if (!loaded.ok()) return loaded;
  for (std::size_t k = 0; k < loaded.value->trajectories.size(); ++k) {
    const auto planned = compute::plan_trajectory(loaded.value->trajectories[k]);
    for (const auto& p : planned.problems) {
      loaded.problems.push_back({"/trajectories/" + std::to_string(k) + p.pointer, p.value, p.message});
    }
  }
  if (!loaded.problems.empty()) loaded.value.reset();
  return loaded;
}

int run_validate(const Arguments& args, Context& ctx) {
  const std::string& path = args.positional.front();
  const auto loaded = load_and_plan(path, ctx);
  if (args.has("--json")) {
    nlohmann::json j = json_document("validation", 1);
    j["file"] = path;
    j["valid"] = loaded.ok();
    auto problems = nlohmann::json::array();
    for (const auto& p : loaded.problems) {
      problems.push_back({{"pointer", p.pointer}, {"value", p.value}, {"message", p.message}});
    }
    j["problems"] = problems;
    if (loaded.ok()) {
      const auto& c = *loaded.value;
      j["summary"] = {{"cranes", c.cranes.size()},
                      {"bases", c.bases.size()},
                      {"parameters", c.parameters.size()},
                      {"cables", c.cables.size()},
                      {"performance_cases", c.performance_case_count()}};
    }
    ctx.out << json_text(j) << '\n';
    return loaded.ok() ? kOk : kBadInput;
  }
  if (loaded.ok()) {
    const auto& c = *loaded.value;
    ctx.out << path << ": valid (" << c.cranes.size() << " cranes, " << c.bases.size() << " bases, "
            << c.parameters.size() << " parameters, " << c.cables.size() << " cables, "
            << c.performance_case_count() << " performance cases)\n";
    return kOk;
  }
  ctx.out << path << ": " << loaded.problems.size()
          << (loaded.problems.size() == 1 ? " problem" : " problems") << '\n';
  for (const auto& p : loaded.problems) ctx.out << p.to_string() << '\n';
  return kBadInput;
}

}  // namespace

Command make_validate_command() {
  Command c;
  c.name = "validate";
  c.synopsis = "CELL.json [--json]";
  c.description =
      "Checks a cell file and lists every problem, one a line, each with the JSON pointer of the field, "
      "the value found and what was expected. Exit status 0 when the cell is valid, 2 when it is not.";
  c.options = {
      {"--json", "", "print {format, version, file, valid, problems: [{pointer, value, message}]} as JSON"}};
  c.positional_min = 1;
  c.positional_max = 1;
  c.run = run_validate;
  c.exit_statuses = {{kOk, "the cell is valid"},
                     {kBadInput, "the cell has problems (each listed), cannot be read, or bad usage"}};
  return c;
}

}  // namespace cablecell::cli
