// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/controller_export.hpp"

#include "cablecell/analysis/csv.hpp"
#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/json_document.hpp"
#include "cablecell/model/names.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace cablecell::analysis {

using namespace compute;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 10 significant digits: 0.1 µm on a 100 m cable, 1 mN on a 30 kN tension.
std::string number(double v) {
  std::array<char, 40> text{};
  std::snprintf(text.data(), text.size(), "%.10g", v);
  return text.data();
}

json vec3_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json values_json(const ParameterVector& v) {
  json j = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

constexpr const char* kFrames[][2] = {
    {"world", "the building frame of the cell file: x, y horizontal, z up; origin as in the cell file"},
    {"platform",
     "fixed to the platform at its reference point O_p; the pose (x, y, z) is O_p in the world "
     "frame"},
    {"orientation", "R = Rz(theta_z) Ry(theta_y) Rx(theta_x), platform to world; angles in radians"},
    {"bridge",
     "exit point offsets are (along the bridge, along the rail, up) from the base's reference point"}};

json config_json(const model::Cell& cell, const CellGeometry& geometry, const TrajectoryStudy& study,
                 const ControllerPackageOptions& options, const TrajectoryEnergy& played, std::size_t rows) {
  json j;
  j["format"] = kControllerConfigFormat;
  j["version"] = kControllerConfigVersion;
  j["generator"] = options.generator;
  j["cell"] = {{"id", cell.id}, {"name", cell.name}, {"source", options.source}};
  j["mode"] = to_string(options.strategy);
  j["units"] = {{"length", "m"},   {"angle", "rad"}, {"time", "s"},
                {"force", "N"},    {"mass", "kg"},   {"energy", "J"},
                {"modulus", "Pa"}, {"area", "m^2"},  {"weight_per_length", "N/m"}};
  json frames = json::object();
  for (const auto& f : kFrames) frames[f[0]] = f[1];
  j["frames"] = frames;
  j["cable_model"] = {{"tension_distribution", to_string(study.options.cable_model)},
                      {"lengths_and_end_tensions", "catenary"}};
  j["trajectory"] = {{"id", study.trajectory_id},
                     {"samples", rows},
                     {"sample_time", study.trajectory.samples.size() > 1
                                         ? study.trajectory.samples[1].time - study.trajectory.samples[0].time
                                         : 0.0},
                     {"duration", study.trajectory.duration()},
                     {"setpoints", "setpoints.csv"}};
  if (options.ros2) j["trajectory"]["ros2"] = "trajectory.yaml";
  j["energy"] = {{"mode", to_string(played.mode)}, {"total", played.total}};

  const auto& ids = geometry.parameter_ids();
  json parameters = json::array();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const model::Parameter* p = nullptr;
    for (const auto& q : cell.parameters) {
      if (q.id == ids[k]) p = &q;
    }
    parameters.push_back({{"id", ids[k]},
                          {"name", p != nullptr ? p->name : std::string()},
                          {"limit_lower", geometry.lower()[i]},
                          {"limit_upper", geometry.upper()[i]},
                          {"r_min", study.bounds.lower[i]},
                          {"r_max", study.bounds.upper[i]},
                          {"r_opt", study.offline.r_opt[i]}});
  }
  j["parameters"] = parameters;
  j["bounds"] = {{"certified", study.bounds.certified()},
                 {"r_min", values_json(study.bounds.lower)},
                 {"r_max", values_json(study.bounds.upper)}};
  j["r_opt"] = values_json(study.offline.r_opt);

  const ParameterVector& r0 = played.samples.front().r;
  const ParameterVector zero = ParameterVector::Zero(r0.size());
  const CablePoints at_r = geometry.exit_points(r0);
  const CablePoints at_zero = geometry.exit_points(zero);
  json exit_points = json::array();
  json cables = json::array();
  for (int i = 0; i < geometry.cable_count(); ++i) {
    const model::Cable& c = cell.cables[static_cast<std::size_t>(i)];
    json derivative = json::array();
    for (int k = 0; k < geometry.parameter_count(); ++k)
      derivative.push_back(vec3_json(geometry.exit_point_derivative(i, k)));
    exit_points.push_back({{"cable", c.id},
                           {"id", c.exit_point},
                           {"position", vec3_json(at_r.col(i))},
                           {"position_at_r_zero", vec3_json(at_zero.col(i))},
                           {"derivative", derivative}});
    const CableProperties& p = geometry.cable(i);
    cables.push_back({{"id", c.id},
                      {"exit_point", c.exit_point},
                      {"anchor", c.anchor},
                      {"type", c.type},
                      {"anchor_position", vec3_json(geometry.anchors().col(i))},
                      {"tension_min", p.tension_min},
                      {"tension_max", p.tension_max},
                      {"young_modulus", p.young_modulus},
                      {"area", p.area},
                      {"weight_per_length", p.weight_per_length},
                      {"diameter", p.diameter}});
  }
  j["configuration"] = {{"r", values_json(r0)}, {"exit_points", exit_points}};
  const PlatformInertia& platform = geometry.platform();
  json inertia = json::array();
  for (int row = 0; row < 3; ++row) inertia.push_back(vec3_json(platform.inertia.row(row).transpose()));
  j["platform"] = {{"id", cell.platform.id},
                   {"mass", platform.mass},
                   {"center_of_mass", vec3_json(platform.center_of_mass)},
                   {"inertia", inertia}};
  j["cables"] = cables;
  return j;
}

// The row's joint positions for ROS 2: the unstrained lengths, then the parameters.
struct JointRow {
  double time = 0;
  std::vector<double> positions;
};

std::string ros2_yaml(const std::vector<std::string>& joint_names, const std::vector<JointRow>& rows) {
  std::ostringstream out;
  out << "# trajectory_msgs/JointTrajectory written by Cablecell (docs/export-format.md).\n"
         "# Joints: the unstrained length of each cable to pay out (m), then each reconfiguration\n"
         "# parameter's position (m). Velocities are central differences of the positions.\n"
         "header:\n  frame_id: world\njoint_names:\n";
  // Double-quoted with JSON's escapes: a valid YAML scalar whatever the name holds.
  for (const auto& n : joint_names)
    out << "  - " << json(n).dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
  out << "points:\n";
  const std::size_t count = rows.size();
  for (std::size_t s = 0; s < count; ++s) {
    const JointRow& row = rows[s];
    const std::size_t before = s == 0 ? 0 : s - 1;
    const std::size_t after = s + 1 < count ? s + 1 : s;
    const double span = rows[after].time - rows[before].time;
    out << "  - positions: [";
    for (std::size_t k = 0; k < row.positions.size(); ++k) out << (k ? ", " : "") << number(row.positions[k]);
    out << "]\n    velocities: [";
    for (std::size_t k = 0; k < row.positions.size(); ++k) {
      const double v = span > 0 ? (rows[after].positions[k] - rows[before].positions[k]) / span : 0.0;
      out << (k ? ", " : "") << number(v);
    }
    // Whole nanoseconds, rounded, so 0.29 s is not written as 0.289999999 s.
    const auto total_ns = static_cast<long long>(std::llround(row.time * 1e9));
    out << "]\n    time_from_start: {sec: " << total_ns / 1'000'000'000LL
        << ", nanosec: " << total_ns % 1'000'000'000LL << "}\n";
  }
  return out.str();
}

}  // namespace

PackageResult make_controller_package(const model::Cell& cell, const TrajectoryStudy& study,
                                      const ControllerPackageOptions& options) {
  PackageResult out;
  if (!study.complete()) {
    out.refusal = std::string("the analysis is not complete (") + to_string(study.status) + ")" +
                  (study.message.empty() ? "" : ": " + study.message);
    return out;
  }
  const CellGeometry geometry(cell);
  if (geometry.parameter_ids() != study.parameter_ids || geometry.cable_ids() != study.cable_ids ||
      cell.id != study.cell_id) {
    out.refusal =
        "the analysis was computed for another cell (its parameters or cables differ): run it again";
    return out;
  }
  const TrajectoryEnergy& played = energy_of(study, options.strategy);
  const auto& samples = study.trajectory.samples;
  if (!played.feasible) {
    out.refusal =
        std::string("the ") + to_string(options.strategy) + " case is infeasible: " + played.message;
    return out;
  }
  if (played.samples.size() != samples.size() || samples.empty()) {
    out.refusal = std::string("the ") + to_string(options.strategy) + " case has " +
                  std::to_string(played.samples.size()) + " samples for a trajectory of " +
                  std::to_string(samples.size()) + ": run the analysis again";
    return out;
  }

  const int m = geometry.cable_count();
  const int p = geometry.parameter_count();
  const auto& cable_ids = geometry.cable_ids();
  const auto& parameter_ids = geometry.parameter_ids();

  std::ostringstream csv;
  csv << "t [s],x [m],y [m],z [m],theta_x [rad],theta_y [rad],theta_z [rad]";
  for (const auto& id : parameter_ids) csv << "," << csv_field(id + " [m]");
  for (const auto& id : cable_ids) {
    for (const char* axis : {"x", "y", "z"}) csv << "," << csv_field(id + ".exit_" + axis + " [m]");
  }
  for (const auto& id : cable_ids) {
    for (const char* column : {".chord_length [m]", ".unstrained_length [m]", ".sag [m]", ".tension_exit [N]",
                               ".tension_platform [N]"})
      csv << "," << csv_field(id + column);
  }
  csv << ",energy [J]\n";

  std::vector<JointRow> joints;
  if (options.ros2) joints.reserve(samples.size());
  std::array<CatenarySolution, kMaxCables> warm{};
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const TrajectorySample& sample = samples[s];
    const SampleResult& result = played.samples[s];
    const CableChords chords = cable_chords(geometry, result.r, sample.platform_pose());
    const CableState state = cable_state(geometry, chords, result.tension, CableModel::Catenary, &warm);
    if (state.slack_mask != 0 || !state.converged) {
      int cable = 0;
      while (cable + 1 < m && (state.slack_mask >> static_cast<unsigned>(cable) & 1U) == 0) ++cable;
      out.refusal = "sample " + std::to_string(s) + " (t = " + number(sample.time) + " s): the catenary of " +
                    cable_ids[static_cast<std::size_t>(state.slack_mask != 0 ? cable : 0)] +
                    (state.slack_mask != 0 ? " is slack" : " did not converge") +
                    ", so no length can be commanded";
      return out;
    }
    csv << number(sample.time);
    for (int j = 0; j < 6; ++j) csv << "," << number(sample.pose[j]);
    for (int k = 0; k < p; ++k) csv << "," << number(result.r[k]);
    for (int i = 0; i < m; ++i) {
      for (int a = 0; a < 3; ++a) csv << "," << number(chords.exit_points(a, i));
    }
    for (int i = 0; i < m; ++i) {
      csv << "," << number(state.chord_length[i]) << "," << number(state.unstrained_length[i]) << ","
          << number(state.sag[i]) << "," << number(state.tension_exit[i]) << ","
          << number(state.tension_platform[i]);
    }
    csv << "," << number(result.energy) << "\n";
    if (options.ros2) {
      JointRow row;
      row.time = sample.time;
      for (int i = 0; i < m; ++i) row.positions.push_back(state.unstrained_length[i]);
      for (int k = 0; k < p; ++k) row.positions.push_back(result.r[k]);
      joints.push_back(std::move(row));
    }
  }

  ControllerPackage package;
  package.rows = samples.size();
  package.config = config_json(cell, geometry, study, options, played, samples.size());
  package.setpoints_csv = csv.str();
  if (options.ros2) {
    std::vector<std::string> names;
    for (const auto& id : cable_ids) names.push_back(id + "_length");
    for (const auto& id : parameter_ids) names.push_back(id + "_position");
    package.ros2_yaml = ros2_yaml(names, joints);
  }
  out.package = std::move(package);
  return out;
}

const model::OutputFolderKind& controller_package_kind() {
  static const model::OutputFolderKind kind{"controller package",
                                            {"config.json", "setpoints.csv", "trajectory.yaml"},
                                            "config.json",
                                            kControllerConfigFormat};
  return kind;
}

bool check_controller_package_folder(const fs::path& directory, std::string* error) {
  return model::replaceable_folder(directory, controller_package_kind(), error).has_value();
}

bool write_controller_package(const ControllerPackage& package, const fs::path& directory,
                              std::string* error) {
  std::vector<std::pair<std::string, std::string>> files = {
      {"config.json", model::json_document_text(package.config) + "\n"},
      {"setpoints.csv", package.setpoints_csv}};
  if (!package.ros2_yaml.empty()) files.emplace_back("trajectory.yaml", package.ros2_yaml);
  return model::write_folder_atomically(directory, files, controller_package_kind(), error);
}

ExportResult export_controller_package(const model::Cell& cell, const TrajectoryStudy& study,
                                       const ControllerPackageOptions& options, const fs::path& directory,
                                       ProgressSink& progress) {
  ExportResult out;
  progress.stage("writing the controller package");
  const PackageResult made = make_controller_package(cell, study, options);
  if (!made.ok()) {
    out.message = made.refusal;
    return out;
  }
  std::string error;
  if (!write_controller_package(*made.package, directory, &error)) {
    out.status = ExportResult::Status::WriteFailed;
    out.message = error;
    return out;
  }
  progress.progress(1.0);
  out.status = ExportResult::Status::Written;
  out.rows = made.package->rows;
  out.energy = made.package->config["energy"]["total"].get<double>();
  out.files = {"config.json", "setpoints.csv"};
  if (!made.package->ros2_yaml.empty()) out.files.emplace_back("trajectory.yaml");
  return out;
}

// ------------------------------------------------------------------ reading config.json back

namespace {

struct Reader {
  model::Problems problems;
  void problem(const std::string& pointer, const json* value, const std::string& message) {
    problems.push_back({pointer, value != nullptr ? value->dump() : std::string(), message});
  }
  const json* field(const json& object, const std::string& pointer, const char* key) {
    if (!object.is_object() || !object.contains(key)) {
      problem(pointer + "/" + key, nullptr, "missing");
      return nullptr;
    }
    return &object.at(key);
  }
  std::string text(const json& object, const std::string& pointer, const char* key) {
    const json* v = field(object, pointer, key);
    if (v == nullptr) return {};
    if (!v->is_string()) {
      problem(pointer + "/" + key, v, "must be a string");
      return {};
    }
    return v->get<std::string>();
  }
  double real(const json& object, const std::string& pointer, const char* key) {
    const json* v = field(object, pointer, key);
    if (v == nullptr) return 0;
    if (!v->is_number()) {
      problem(pointer + "/" + key, v, "must be a number");
      return 0;
    }
    return v->get<double>();
  }
  Vec3 vec3(const json& v, const std::string& pointer) {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number()) {
      problem(pointer, &v, "must be [x, y, z] in metres");
      return Vec3::Zero();
    }
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
  Vec3 vec3(const json& object, const std::string& pointer, const char* key) {
    const json* v = field(object, pointer, key);
    return v == nullptr ? Vec3::Zero() : vec3(*v, pointer + "/" + key);
  }
  std::vector<double> reals(const json& object, const std::string& pointer, const char* key) {
    std::vector<double> out;
    const json* v = field(object, pointer, key);
    if (v == nullptr) return out;
    if (!v->is_array()) {
      problem(pointer + "/" + key, v, "must be an array of numbers");
      return out;
    }
    for (std::size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_number()) {
        problem(pointer + "/" + key + "/" + std::to_string(i), &(*v)[i], "must be a number");
        continue;
      }
      out.push_back((*v)[i].get<double>());
    }
    return out;
  }
  const json& array(const json& object, const std::string& pointer, const char* key) {
    static const json empty = json::array();
    const json* v = field(object, pointer, key);
    if (v == nullptr) return empty;
    if (!v->is_array()) {
      problem(pointer + "/" + key, v, "must be an array");
      return empty;
    }
    return *v;
  }
};

}  // namespace

Vec3 ControllerConfig::exit_point_at(std::size_t cable, const std::vector<double>& values) const {
  const ExportedExitPoint& e = exit_points.at(cable);
  // A shorter or longer r would silently leave parameters out of the sum.
  if (values.size() != e.derivative.size()) {
    throw std::invalid_argument("exit point of cable " + std::to_string(cable) + ": r has " +
                                std::to_string(values.size()) + " values, the package has " +
                                std::to_string(e.derivative.size()) + " parameters");
  }
  Vec3 a = e.at_zero;
  for (std::size_t k = 0; k < values.size(); ++k) a += e.derivative[k] * values[k];
  return a;
}

model::Loaded<ControllerConfig> controller_config_from_json(const json& j) {
  model::Loaded<ControllerConfig> out;
  Reader rd;
  if (!j.is_object()) {
    rd.problem("", &j, "must be a JSON object (a Cablecell controller config.json)");
    out.problems = std::move(rd.problems);
    return out;
  }
  if (rd.text(j, "", "format") != kControllerConfigFormat && rd.problems.empty()) {
    rd.problem("/format", &j.at("format"), std::string("must be \"") + kControllerConfigFormat + "\"");
  }
  ControllerConfig c;
  if (const json* v = rd.field(j, "", "version"); v != nullptr) {
    // As a 64-bit integer: get<int>() wraps 4294967297 round to 1, which would pass.
    if (!v->is_number_integer() || v->get<std::int64_t>() < 1 ||
        v->get<std::int64_t>() > kControllerConfigVersion) {
      rd.problem("/version", v,
                 "must be an integer from 1 to " + std::to_string(kControllerConfigVersion) +
                     " (a newer Cablecell wrote this file)");
    } else {
      c.version = static_cast<int>(v->get<std::int64_t>());
    }
  }
  if (!rd.problems.empty()) {
    out.problems = std::move(rd.problems);
    return out;
  }
  if (const json* cell = rd.field(j, "", "cell"); cell != nullptr) c.cell_id = rd.text(*cell, "/cell", "id");
  c.mode = rd.text(j, "", "mode");
  if (const json* t = rd.field(j, "", "trajectory"); t != nullptr) {
    c.trajectory_id = rd.text(*t, "/trajectory", "id");
    c.sample_time = rd.real(*t, "/trajectory", "sample_time");
    const double samples = rd.real(*t, "/trajectory", "samples");
    // A count: not a fraction nor negative, and within the doubles that are whole numbers exactly
    // (converting a double beyond std::size_t's range is undefined).
    constexpr double kWholeNumbersUpTo = 9007199254740992.0;  // 2^53
    if (samples >= 0 && samples <= kWholeNumbersUpTo && samples == std::floor(samples)) {
      c.samples = static_cast<std::size_t>(samples);
    } else {
      rd.problem("/trajectory/samples", &t->at("samples"), "must be a whole number >= 0");
    }
  }
  const json& parameters = rd.array(j, "", "parameters");
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    c.parameter_ids.push_back(rd.text(parameters[k], "/parameters/" + std::to_string(k), "id"));
  }
  if (const json* b = rd.field(j, "", "bounds"); b != nullptr) {
    c.r_min = rd.reals(*b, "/bounds", "r_min");
    c.r_max = rd.reals(*b, "/bounds", "r_max");
  }
  c.r_opt = rd.reals(j, "", "r_opt");
  if (const json* conf = rd.field(j, "", "configuration"); conf != nullptr) {
    c.r = rd.reals(*conf, "/configuration", "r");
    const json& exits = rd.array(*conf, "/configuration", "exit_points");
    for (std::size_t i = 0; i < exits.size(); ++i) {
      const std::string at = "/configuration/exit_points/" + std::to_string(i);
      ExportedExitPoint e;
      e.cable = rd.text(exits[i], at, "cable");
      e.id = rd.text(exits[i], at, "id");
      e.position = rd.vec3(exits[i], at, "position");
      e.at_zero = rd.vec3(exits[i], at, "position_at_r_zero");
      const json& derivative = rd.array(exits[i], at, "derivative");
      for (std::size_t k = 0; k < derivative.size(); ++k)
        e.derivative.push_back(rd.vec3(derivative[k], at + "/derivative/" + std::to_string(k)));
      c.exit_points.push_back(std::move(e));
    }
  }
  if (const json* platform = rd.field(j, "", "platform"); platform != nullptr)
    c.platform_mass = rd.real(*platform, "/platform", "mass");
  const json& cables = rd.array(j, "", "cables");
  for (std::size_t i = 0; i < cables.size(); ++i) {
    const std::string at = "/cables/" + std::to_string(i);
    ExportedCable e;
    e.id = rd.text(cables[i], at, "id");
    e.exit_point = rd.text(cables[i], at, "exit_point");
    e.anchor = rd.text(cables[i], at, "anchor");
    e.type = rd.text(cables[i], at, "type");
    e.anchor_position = rd.vec3(cables[i], at, "anchor_position");
    e.tension_min = rd.real(cables[i], at, "tension_min");
    e.tension_max = rd.real(cables[i], at, "tension_max");
    e.young_modulus = rd.real(cables[i], at, "young_modulus");
    e.area = rd.real(cables[i], at, "area");
    e.weight_per_length = rd.real(cables[i], at, "weight_per_length");
    e.diameter = rd.real(cables[i], at, "diameter");
    c.cables.push_back(std::move(e));
  }
  const std::size_t p = c.parameter_ids.size();
  for (const auto* values : {&c.r, &c.r_min, &c.r_max, &c.r_opt}) {
    if (values->size() != p)
      rd.problem(values == &c.r       ? "/configuration/r"
                 : values == &c.r_opt ? "/r_opt"
                                      : "/bounds",
                 nullptr, "must have one value per parameter (" + std::to_string(p) + ")");
  }
  if (c.exit_points.size() != c.cables.size())
    rd.problem("/configuration/exit_points", nullptr, "must have one exit point per cable");
  for (std::size_t i = 0; i < c.exit_points.size(); ++i) {
    if (c.exit_points[i].derivative.size() != p)
      rd.problem("/configuration/exit_points/" + std::to_string(i) + "/derivative", nullptr,
                 "must have one column per parameter (" + std::to_string(p) + ")");
  }
  if (!rd.problems.empty()) {
    out.problems = std::move(rd.problems);
    return out;
  }
  out.value = std::move(c);
  return out;
}

model::Loaded<ControllerConfig> read_controller_config(const fs::path& file) {
  model::Loaded<ControllerConfig> out;
  std::string text;
  std::string why;
  if (!model::read_regular_file(file, model::kMaxCellFileBytes, text, &why)) {
    out.problems.push_back({"", file.string(), "cannot read: " + why});
    return out;
  }
  if (const std::size_t depth = model::json_nesting_depth(text); depth > model::kMaxJsonNesting) {
    out.problems.push_back({"", file.string(),
                            "nested " + std::to_string(depth) + " levels deep; at most " +
                                std::to_string(model::kMaxJsonNesting) + " are read"});
    return out;
  }
  // The parser takes a NUL for the end of the input and would read a config cut short there.
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    out.problems.push_back({"", file.string(), "not valid JSON: a NUL byte at byte " + std::to_string(nul)});
    return out;
  }
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    out.problems.push_back({"", file.string(), "not valid JSON"});
    return out;
  }
  return controller_config_from_json(j);
}

}  // namespace cablecell::analysis
