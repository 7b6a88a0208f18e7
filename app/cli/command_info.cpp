// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell info CELL.json [--json]`: what a cell holds, in a page.
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/units.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_text.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <ostream>
#include <sstream>

namespace cablecell::cli {
namespace {

using model::Cell;
using model::Vec3;

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string vec(const Vec3& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

// Which parameter drives each base or crane ("base:id" -> parameter id).
std::map<std::string, std::string> drivers(const Cell& cell) {
  std::map<std::string, std::string> by_target;
  for (const auto& p : cell.parameters) {
    for (const auto& d : p.drives) {
      by_target[(d.target == model::Drive::Target::Base ? "base:" : "crane:") + d.id] = p.id;
    }
  }
  return by_target;
}

std::string driver_of(const std::map<std::string, std::string>& by_target, const std::string& key) {
  const auto it = by_target.find(key);
  return it == by_target.end() ? std::string() : it->second;
}

struct NamedRange {
  const char* name;
  const model::Range* range;
  bool angle;
  const char* unit;
};

std::vector<NamedRange> ranges(const model::PerformanceSet& p) {
  return {{"x", &p.x, false, "m"},
          {"y", &p.y, false, "m"},
          {"z", &p.z, false, "m"},
          {"theta_x", &p.theta_x, true, "deg"},
          {"theta_y", &p.theta_y, true, "deg"},
          {"theta_z", &p.theta_z, true, "deg"},
          {"acc_x", &p.acc_x, false, "m/s^2"},
          {"acc_y", &p.acc_y, false, "m/s^2"},
          {"acc_z", &p.acc_z, false, "m/s^2"},
          {"alpha_x", &p.alpha_x, false, "rad/s^2"},
          {"alpha_y", &p.alpha_y, false, "rad/s^2"},
          {"alpha_z", &p.alpha_z, false, "rad/s^2"}};
}

double shown(double v, bool angle) { return angle ? model::degrees_from_radians(v) : v; }

std::string shape_text(const std::variant<model::BoxShape, model::MeshShape>& shape) {
  if (const auto* box = std::get_if<model::BoxShape>(&shape)) {
    return "box " + num(box->size.x()) + " x " + num(box->size.y()) + " x " + num(box->size.z()) + " m at " +
           vec(box->center);
  }
  return "mesh " + std::get<model::MeshShape>(shape).path;
}

nlohmann::json info_json(const Cell& c, const std::string& source) {
  const auto by_target = drivers(c);
  nlohmann::json j = json_document("info", 1);
  j["cell"] = source;
  j["id"] = c.id;
  j["name"] = c.name;
  j["building"] = {
      {"min_corner", {c.building.min_corner.x(), c.building.min_corner.y(), c.building.min_corner.z()}},
      {"size", {c.building.size.x(), c.building.size.y(), c.building.size.z()}},
      {"obstacles", c.building.obstacles.size()}};
  auto cranes = nlohmann::json::array();
  for (const auto& k : c.cranes) {
    const auto driver = driver_of(by_target, "crane:" + k.id);
    cranes.push_back({{"id", k.id},
                      {"name", k.name},
                      {"bridge_length", k.bridge_length},
                      {"rail_position", k.rail_position},
                      {"rail_min", k.rail_min},
                      {"rail_max", k.rail_max},
                      {"driven_by", driver.empty() ? nlohmann::json(nullptr) : nlohmann::json(driver)}});
  }
  j["cranes"] = cranes;
  auto bases = nlohmann::json::array();
  for (const auto& b : c.bases) {
    auto exits = nlohmann::json::array();
    for (const auto& e : b.exit_points) exits.push_back(e.id);
    const auto driver = driver_of(by_target, "base:" + b.id);
    bases.push_back({{"id", b.id},
                     {"name", b.name},
                     {"crane", b.crane},
                     {"position", b.position},
                     {"travel_min", b.travel_min},
                     {"travel_max", b.travel_max},
                     {"exit_points", exits},
                     {"driven_by", driver.empty() ? nlohmann::json(nullptr) : nlohmann::json(driver)}});
  }
  j["bases"] = bases;
  // Parameters, cable types and cables read exactly as in the cell file.
  const nlohmann::json file = model::cell_to_json(c);
  j["parameters"] = file["parameters"];
  j["cable_types"] = file["cable_types"];
  j["cables"] = file["cables"];
  const auto& pl = c.platform;
  j["platform"] = {{"id", pl.id},
                   {"name", pl.name},
                   {"mass", pl.mass},
                   {"center_of_mass", {pl.center_of_mass.x(), pl.center_of_mass.y(), pl.center_of_mass.z()}},
                   {"inertia_diagonal_kg_m2", {pl.inertia(0, 0), pl.inertia(1, 1), pl.inertia(2, 2)}},
                   {"anchors", pl.anchors.size()},
                   {"shape", shape_text(pl.shape)}};
  nlohmann::json performance;
  performance["cases"] = c.performance_case_count();
  for (const auto& r : ranges(c.performance)) {
    performance["ranges"][r.name] = {{"min", shown(r.range->min, r.angle)},
                                     {"max", shown(r.range->max, r.angle)},
                                     {"samples", r.range->samples},
                                     {"unit", r.unit}};
  }
  j["performance"] = performance;
  auto trajectories = nlohmann::json::array();
  for (const auto& t : c.trajectories) {
    trajectories.push_back({{"id", t.id},
                            {"name", t.name},
                            {"via_points", t.via_points.size()},
                            {"sample_time", t.sample_time}});
  }
  j["trajectories"] = trajectories;
  j["analysis"] = {{"cable_model", to_string(c.analysis.cable_model)},
                   {"bound_step", c.analysis.bound_step},
                   {"online_step", c.analysis.online_step}};
  return j;
}

void print_info(std::ostream& out, const Cell& c, const std::string& source) {
  const auto by_target = drivers(c);
  out << "Cell " << c.id << (c.name.empty() ? "" : ": " + c.name) << "  [" << source << "]\n";
  const auto& b = c.building;
  out << "Building: " << num(b.size.x()) << " x " << num(b.size.y()) << " x " << num(b.size.z()) << " m from "
      << vec(b.min_corner) << ", " << b.obstacles.size() << " obstacle"
      << (b.obstacles.size() == 1 ? "" : "s") << '\n';
  out << "\nCranes (" << c.cranes.size() << "):\n";
  for (const auto& k : c.cranes) {
    out << "  " << k.id << ": bridge " << num(k.bridge_length) << " m from " << vec(k.bridge_origin)
        << " along " << vec(k.bridge_direction) << ", rail " << vec(k.rail_direction);
    const auto driver = driver_of(by_target, "crane:" + k.id);
    if (driver.empty()) {
      out << ", fixed at p = " << num(k.rail_position) << " m\n";
    } else {
      out << ", moved by " << driver << " within p in [" << num(k.rail_min) << ", " << num(k.rail_max)
          << "] m\n";
    }
  }
  out << "\nMobile bases (" << c.bases.size() << "):\n";
  for (const auto& m : c.bases) {
    out << "  " << m.id << " on " << m.crane << ": travel [" << num(m.travel_min) << ", " << num(m.travel_max)
        << "] m, exit points";
    for (const auto& e : m.exit_points) out << ' ' << e.id;
    const auto driver = driver_of(by_target, "base:" + m.id);
    out << (driver.empty() ? ", fixed at s = " + num(m.position) + " m" : ", moved by " + driver) << '\n';
  }
  out << "\nReconfiguration parameters (" << c.parameters.size() << "):\n";
  for (const auto& p : c.parameters) {
    out << "  " << p.id << " in [" << num(p.lower) << ", " << num(p.upper) << "] m, initial "
        << num(p.initial);
    if (!p.coupling_group.empty()) out << ", group " << p.coupling_group;
    out << ": moves";
    for (const auto& d : p.drives) {
      out << ' ' << (d.target == model::Drive::Target::Base ? "base " : "crane ") << d.id << " ("
          << (d.target == model::Drive::Target::Base ? "s" : "p") << " = " << num(d.origin)
          << (d.direction < 0 ? " - r" : " + r") << ")";
    }
    out << '\n';
  }
  out << "\nCable types (" << c.cable_types.size() << "):\n";
  for (const auto& t : c.cable_types) {
    out << "  " << t.id << ": E " << num(t.young_modulus) << " Pa, A0 " << num(t.area) << " m^2, w "
        << num(t.weight_per_length) << " N/m, diameter " << num(t.diameter) << " m, tension ["
        << num(t.tension_min) << ", " << num(t.tension_max) << "] N\n";
  }
  out << "\nCables (" << c.cables.size() << "):\n";
  for (const auto& k : c.cables) {
    out << "  " << k.id << ": " << k.exit_point << " -> " << k.anchor << " (" << k.type << ")\n";
  }
  const auto& pl = c.platform;
  out << "\nPlatform " << pl.id << (pl.name.empty() ? "" : " (" + pl.name + ")") << ": " << num(pl.mass)
      << " kg, centre of mass " << vec(pl.center_of_mass) << ", inertia diagonal "
      << vec(Vec3(pl.inertia(0, 0), pl.inertia(1, 1), pl.inertia(2, 2))) << " kg m^2, " << pl.anchors.size()
      << " anchors, " << shape_text(pl.shape) << '\n';
  out << "\nPerformance set: " << c.performance_case_count() << " cases\n";
  for (const auto& r : ranges(c.performance)) {
    out << "  " << r.name << " [" << num(shown(r.range->min, r.angle)) << ", "
        << num(shown(r.range->max, r.angle)) << "] " << r.unit << ", " << r.range->samples << " sample"
        << (r.range->samples == 1 ? "" : "s") << '\n';
  }
  out << "\nTrajectories (" << c.trajectories.size() << "):\n";
  for (const auto& t : c.trajectories) {
    out << "  " << t.id << (t.name.empty() ? "" : " (" + t.name + ")") << ": " << t.via_points.size()
        << " via points, sample time " << num(t.sample_time) << " s\n";
  }
  out << "\nAnalysis: " << to_string(c.analysis.cable_model) << " cables, bound step dr "
      << num(c.analysis.bound_step) << " m, online step " << num(c.analysis.online_step) << " m\n";
}

int run_info(const Arguments& args, Context& ctx) {
  const auto loaded = cell_from_arguments(args, ctx);
  if (!loaded) return kBadInput;
  if (args.has("--json")) {
    ctx.out << json_text(info_json(loaded->cell, loaded->source)) << '\n';
  } else {
    print_info(ctx.out, loaded->cell, loaded->source);
  }
  return kOk;
}

}  // namespace

Command make_info_command() {
  Command c;
  c.name = "info";
  c.synopsis = "CELL.json [--json]";
  c.description =
      "Summarises a cell: cranes, mobile bases, reconfiguration parameters and their ranges, cables, the "
      "platform, the performance set and its size (the paper cell: 9216 cases), trajectories. Angles are "
      "shown in degrees.";
  c.options = {example_option(), {"--json", "", "print the summary as JSON"}};
  c.positional_min = 0;
  c.positional_max = 1;
  c.run = run_info;
  c.exit_statuses = {{kOk, "summarised"},
                     {kBadInput, "the cell has problems or cannot be read, or bad usage"}};
  return c;
}

}  // namespace cablecell::cli
