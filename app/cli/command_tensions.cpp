// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell tensions`: the tension distribution of one configuration at one pose.
#include "cablecell/analysis/pose_evaluation.hpp"
#include "cablecell/model/validation.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_text.hpp"

#include <bit>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <ostream>

namespace cablecell::cli {
namespace {

// The same magnitude limits as the cell file's (model/validation.hpp): beyond them the wrench
// overflows or the tension solver cannot resolve it.
bool within(std::string_view option, const std::vector<double>& values, double limit, const char* unit,
            Context& ctx) {
  for (const double v : values) {
    if (std::abs(v) > limit) {
      ctx.err << "cablecell tensions: " << option << ": " << v << " must be at most " << limit << ' ' << unit
              << " in size\n";
      return false;
    }
  }
  return true;
}

// `count` numbers from `option`, each at most `limit` in size; nullopt when the option is absent
// (`ok` stays true) or wrong (`ok` false, with a message).
std::optional<std::vector<double>> numbers_option(const Arguments& args, std::string_view option, int count,
                                                  double limit, const char* unit, Context& ctx, bool& ok) {
  const auto text = args.value(option);
  if (!text) return std::nullopt;
  auto v = parse_numbers(option, *text, count, ctx);
  if (!v || !within(option, *v, limit, unit, ctx)) {
    ok = false;
    return std::nullopt;
  }
  return v;
}

std::optional<compute::Vec3> vec3_option(const Arguments& args, std::string_view option, double limit,
                                         const char* unit, Context& ctx, bool& ok) {
  const auto v = numbers_option(args, option, 3, limit, unit, ctx, ok);
  if (!v) return std::nullopt;
  return compute::Vec3((*v)[0], (*v)[1], (*v)[2]);
}

// The stiffness indices (docs/method.md, "Stiffness"); null when there are no tensions.
nlohmann::json stiffness_json(const analysis::PoseEvaluation& e) {
  if (!e.stiffness || !e.stiffness_indices) return nullptr;
  const compute::StiffnessIndices& s = *e.stiffness_indices;
  nlohmann::json j;
  j["characteristic_length_m"] = e.characteristic_length;
  j["reference_force_N"] = e.reference.force;
  j["reference_moment_Nm"] = e.reference.moment;
  j["stable"] = s.stable;
  j["min_eigenvalue_N_per_m"] = s.min_eigenvalue;
  j["max_eigenvalue_N_per_m"] = s.max_eigenvalue;
  j["softest_direction_scaled"] = vector_json(s.softest_direction);
  j["displacement_m"] = s.displacement;  // null (infinite) when not stable
  j["rotation_rad"] = s.rotation;
  j["matrix_SI"] = matrix_json(e.stiffness->matrix);
  j["slack_cables"] = std::popcount(e.stiffness->slack_mask);
  return j;
}

void print_stiffness(const analysis::PoseEvaluation& e, std::ostream& o) {
  if (!e.stiffness_indices) return;
  const compute::StiffnessIndices& s = *e.stiffness_indices;
  o << std::setprecision(3) << "\nstiffness (rotations scaled by L_c = " << e.characteristic_length
    << " m):" << (s.stable ? "" : " NOT stable") << '\n';
  o << std::scientific << std::setprecision(4) << "  eigenvalues " << s.min_eigenvalue << " to "
    << s.max_eigenvalue << " N/m\n"
    << std::fixed;
  if (s.stable) {
    o << std::setprecision(3) << "  displacement " << s.displacement * 1e3 << " mm under "
      << std::setprecision(0) << e.reference.force << " N, rotation " << std::setprecision(4)
      << s.rotation * 180.0 / std::numbers::pi << " deg under " << std::setprecision(0) << e.reference.moment
      << " N m\n";
  }
}

int run_tensions(const Arguments& args, Context& ctx) {
  auto loaded = cell_from_arguments(args, ctx);
  if (!loaded) return kBadInput;
  const model::Cell& cell = loaded->cell;
  const auto r = configuration_from_arguments(args, cell, ctx);
  const auto cable_model = cable_model_from_arguments(args, cell, ctx);
  if (!r || !cable_model) return kBadInput;
  const auto pose_text = args.value("--pose");
  if (!pose_text) {
    ctx.err << "cablecell tensions: --pose x,y,z,θx,θy,θz is required (m and degrees)\n";
    return kBadInput;
  }
  const auto pose_values = parse_numbers("--pose", *pose_text, 6, ctx);
  if (!pose_values ||
      !within("--pose", {(*pose_values)[0], (*pose_values)[1], (*pose_values)[2]}, model::kMaxLength, "m",
              ctx) ||
      !within("--pose", {(*pose_values)[3], (*pose_values)[4], (*pose_values)[5]}, 1e6, "degrees", ctx))
    return kBadInput;
  const double rad = std::numbers::pi / 180.0;
  const auto& pv = *pose_values;
  const compute::Pose pose{compute::Vec3(pv[0], pv[1], pv[2]), compute::Vec3(pv[3], pv[4], pv[5]) * rad};
  bool ok = true;
  analysis::PoseOptions options;
  options.cable_model = *cable_model;
  options.acceleration = vec3_option(args, "--acc", model::kMaxAcceleration, "m/s²", ctx, ok);
  options.angular_acceleration = vec3_option(args, "--alpha", model::kMaxAcceleration, "rad/s²", ctx, ok);
  options.angular_velocity = vec3_option(args, "--omega", model::kMaxAngularVelocity, "rad/s", ctx, ok);
  // Forces and moments within the cell file's limits on them (/performance/external_wrench).
  if (const auto w =
          numbers_option(args, "--wrench", 6, std::numeric_limits<double>::infinity(), "", ctx, ok)) {
    if (!within("--wrench", {(*w)[0], (*w)[1], (*w)[2]}, model::kMaxForce, "N", ctx) ||
        !within("--wrench", {(*w)[3], (*w)[4], (*w)[5]}, model::kMaxMoment, "N m", ctx))
      return kBadInput;
    compute::Vec6 wrench = compute::Vec6::Zero();
    for (int k = 0; k < 6; ++k) wrench[k] = (*w)[static_cast<std::size_t>(k)];
    options.external_wrench = wrench;
  }
  if (!ok) return kBadInput;

  const analysis::PoseEvaluation e = analysis::evaluate_pose(cell, *r, pose, options);
  const compute::CellGeometry geometry(cell);
  const auto& chords = e.chords;
  const auto& d = e.distribution;
  const compute::WrenchMatrix& w = e.wrench_matrix;
  const compute::Vec6& f = e.required_wrench;
  const compute::CableLoading& loading = e.loading;
  const int m = geometry.cable_count();
  const compute::CableState& state = e.state;

  if (args.has("--json")) {
    nlohmann::json j = json_document("tensions", 1);
    j["cell"] = loaded->source;
    j["model"] = to_string(*cable_model);
    j["configuration"] = parameters_to_json(cell, *r);
    j["pose"] = pose_to_json(pose);
    j["feasible"] = d.feasible();
    j["status"] = compute::to_string(d.status);
    j["margin_N"] = d.margin;  // null (minus infinity) when rank deficient
    j["polygon_area_N2"] = d.area;
    j["required_wrench_SI"] = vector_json(f);
    j["cable_weight_wrench_SI"] = vector_json(loading.weight_wrench);
    j["wrench_matrix_SI"] = matrix_json(w);
    auto cables = nlohmann::json::array();
    for (int i = 0; i < m; ++i) {
      nlohmann::json c;
      c["id"] = geometry.cable_ids()[static_cast<std::size_t>(i)];
      c["exit_point_m"] = {chords.exit_points(0, i), chords.exit_points(1, i), chords.exit_points(2, i)};
      c["anchor_m"] = {chords.anchors(0, i), chords.anchors(1, i), chords.anchors(2, i)};
      c["chord_length_m"] = chords.lengths[i];
      c["binding"] = ((d.binding_mask >> i) & 1U) != 0;
      c["in_conflict"] = ((d.conflict_mask >> i) & 1U) != 0;
      if (d.feasible()) {
        c["tension_N"] = d.tension[i];
        c["tension_platform_N"] = state.tension_platform[i];
        c["tension_exit_N"] = state.tension_exit[i];
        c["unstrained_length_m"] = state.unstrained_length[i];
        c["sag_m"] = state.sag[i];
        c["axial_stiffness_N_per_m"] = e.stiffness->axial_stiffness[i];
      }
      cables.push_back(c);
    }
    j["cables"] = cables;
    j["stiffness"] = stiffness_json(e);
    ctx.out << json_text(j) << '\n';
    return d.feasible() ? kOk : kInfeasible;
  }

  auto& o = ctx.out;
  o << "cell " << loaded->source << ", model " << to_string(*cable_model) << ", r = " << format_vector(*r, 3)
    << '\n';
  o << std::fixed << std::setprecision(3);
  o << "pose (" << pv[0] << ", " << pv[1] << ", " << pv[2] << ") m, (" << pv[3] << ", " << pv[4] << ", "
    << pv[5] << ") deg\n";
  o << (d.feasible() ? "feasible" : "NOT feasible") << " (" << compute::to_string(d.status) << "), margin "
    << std::setprecision(1) << d.margin << " N\n";
  o << std::setprecision(1) << "required wrench  F = (" << f[0] << ", " << f[1] << ", " << f[2]
    << ") N, M = (" << f[3] << ", " << f[4] << ", " << f[5] << ") N m\n\n";
  o << "cable        tension N   at platform   at exit   chord m  unstrained m   exit point (world)        "
       "anchor (world)\n";
  for (int i = 0; i < m; ++i) {
    o << std::left << std::setw(12) << geometry.cable_ids()[static_cast<std::size_t>(i)] << std::right;
    if (d.feasible()) {
      o << std::setprecision(1) << std::setw(10) << d.tension[i] << std::setw(14) << state.tension_platform[i]
        << std::setw(10) << state.tension_exit[i];
    } else {
      o << std::setw(10) << "-" << std::setw(14) << "-" << std::setw(10) << "-";
    }
    o << std::setprecision(4) << std::setw(10) << chords.lengths[i] << std::setw(14)
      << (d.feasible() ? state.unstrained_length[i] : chords.lengths[i]);
    o << std::setprecision(3) << "   (" << chords.exit_points(0, i) << ", " << chords.exit_points(1, i)
      << ", " << chords.exit_points(2, i) << ")   (" << chords.anchors(0, i) << ", " << chords.anchors(1, i)
      << ", " << chords.anchors(2, i) << ")";
    if (((d.conflict_mask >> i) & 1U) != 0) o << "  in conflict";
    o << '\n';
  }
  o << "\nwrench matrix W (rows Fx Fy Fz Mx My Mz):\n" << std::setprecision(4);
  for (int row = 0; row < 6; ++row) {
    for (int i = 0; i < m; ++i) o << std::setw(9) << w(row, i);
    o << '\n';
  }
  print_stiffness(e, o);
  return d.feasible() ? kOk : kInfeasible;
}

}  // namespace

Command make_tensions_command() {
  return Command{
      "tensions",
      "CELL.json --pose x,y,z,θx,θy,θz [--r r1,...,rp] [options]",
      "The tension distribution of one configuration at one pose: feasible or not, the tension of "
      "every cable at both ends, exit points and anchors in the world, chord and unstrained "
      "lengths, the wrench matrix, the required wrench and the platform's stiffness indices. Angles in "
      "degrees.",
      {example_option(),
       configuration_option(),
       {"--pose", "x,y,z,θx,θy,θz", "platform pose (m, degrees)"},
       {"--acc", "ax,ay,az", "linear acceleration (m/s²)"},
       {"--alpha", "αx,αy,αz", "angular acceleration (rad/s²)"},
       {"--omega", "ωx,ωy,ωz", "angular velocity (rad/s); default: the performance set's"},
       {"--wrench", "Fx,Fy,Fz,Mx,My,Mz",
        "external wrench on the platform (N, N m); default: the performance set's"},
       {"--model", "straight|hefty|catenary", "cable model; default: the cell's"},
       {"--json", "", "print JSON (fields in docs/cli.md)"}},
      0,
      1,
      run_tensions,
      {},
      {{kOk, "the tension distribution is feasible"},
       {kInfeasible, "no tensions within the limits hold the platform (or W is rank deficient)"},
       {kBadInput, "a bad cell, option value or usage"}}};
}

}  // namespace cablecell::cli
