// SPDX-License-Identifier: GPL-3.0-or-later
// `cablecell feasibility`: one configuration over the whole discretised performance set.
#include "cablecell/analysis/jobs.hpp"
#include "cli/analysis_support.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_text.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <iomanip>
#include <limits>
#include <ostream>

namespace cablecell::cli {
namespace {

constexpr std::size_t kDefaultMaxFailures = 20;

std::string cables_of(const compute::CellGeometry& g, std::uint32_t mask) {
  std::string s;
  for (int i = 0; i < g.cable_count(); ++i) {
    if (((mask >> i) & 1U) == 0) continue;
    if (!s.empty()) s += ", ";
    s += g.cable_ids()[static_cast<std::size_t>(i)];
  }
  return s.empty() ? "-" : s;
}

nlohmann::json pose_or_null(const compute::PerformanceCases& cases, int pose) {
  if (pose < 0) return nullptr;
  return pose_to_json(cases.poses[static_cast<std::size_t>(pose)]);
}

// The worst stiffness indices over the poses (docs/method.md, "Stiffness").
nlohmann::json stiffness_json(const analysis::PerformanceStiffness& s,
                              const compute::PerformanceCases& cases) {
  nlohmann::json j;
  j["poses_evaluated"] = s.evaluated;
  j["unstable_poses"] = s.unstable;
  j["characteristic_length_m"] = s.characteristic_length;
  j["reference_force_N"] = s.reference.force;
  j["reference_moment_Nm"] = s.reference.moment;
  const bool any = s.evaluated > 0;
  j["min_eigenvalue_N_per_m"] = any ? nlohmann::json(s.min_eigenvalue) : nlohmann::json(nullptr);
  j["min_eigenvalue_pose"] = pose_or_null(cases, s.min_eigenvalue_pose);
  j["max_displacement_m"] = any ? nlohmann::json(s.max_displacement) : nlohmann::json(nullptr);
  j["max_displacement_pose"] = pose_or_null(cases, s.max_displacement_pose);
  j["max_rotation_rad"] = any ? nlohmann::json(s.max_rotation) : nlohmann::json(nullptr);
  j["max_rotation_pose"] = pose_or_null(cases, s.max_rotation_pose);
  return j;
}

void print_pose(const compute::Pose& pose, std::ostream& o) {
  o << std::setprecision(2) << "(" << pose.position.x() << ", " << pose.position.y() << ", "
    << pose.position.z() << "; " << pose.angles.x() * 57.29577951308232 << ", "
    << pose.angles.y() * 57.29577951308232 << ", " << pose.angles.z() * 57.29577951308232 << " deg)";
}

void print_stiffness(const analysis::PerformanceStiffness& s, const compute::PerformanceCases& cases,
                     std::ostream& o) {
  o << "stiffness at rest over " << s.evaluated << " of " << s.pose_count << " poses";
  if (s.evaluated == 0) {
    o << '\n';
    return;
  }
  o << " (L_c " << std::setprecision(3) << s.characteristic_length << " m";
  if (s.unstable > 0) o << ", " << s.unstable << " NOT stable";
  o << "): smallest eigenvalue " << std::scientific << std::setprecision(4) << s.min_eigenvalue << std::fixed
    << " N/m at ";
  print_pose(cases.poses[static_cast<std::size_t>(s.min_eigenvalue_pose)], o);
  o << "\n  largest displacement " << std::setprecision(3) << s.max_displacement * 1e3 << " mm under "
    << std::setprecision(0) << s.reference.force << " N at ";
  print_pose(cases.poses[static_cast<std::size_t>(s.max_displacement_pose)], o);
  o << ", largest rotation " << std::setprecision(4) << s.max_rotation * 57.29577951308232 << " deg under "
    << std::setprecision(0) << s.reference.moment << " N m at ";
  print_pose(cases.poses[static_cast<std::size_t>(s.max_rotation_pose)], o);
  o << '\n';
}

int run_feasibility(const Arguments& args, Context& ctx) {
  auto loaded = cell_from_arguments(args, ctx);
  if (!loaded) return kBadInput;
  const auto r = configuration_from_arguments(args, loaded->cell, ctx);
  const auto cable_model = cable_model_from_arguments(args, loaded->cell, ctx);
  if (!r || !cable_model) return kBadInput;
  const auto workcell = make_workcell(*loaded, ctx);
  if (!workcell) return kBadInput;
  compute::FeasibilityOptions options = workcell->options().feasibility;
  options.cable_model = *cable_model;
  options.check_interference = !args.has("--no-interference");
  std::size_t max_failures = kDefaultMaxFailures;
  if (const auto text = args.value("--max-failures")) {
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), max_failures);
    if (text->empty() || ec != std::errc() || ptr != text->data() + text->size()) {
      ctx.err << "cablecell feasibility: --max-failures: '" << *text
              << "' is not a whole number (0 lists every failure)\n";
      return kBadInput;
    }
  }
  // The worst of each kind; the counts cover every failure whatever is listed.
  options.list_worst = true;
  options.max_listed = max_failures == 0 ? std::numeric_limits<std::size_t>::max() : max_failures;
  compute::NullProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  const compute::FeasibilityReport report = analysis::check_performance_set(*workcell, *r, options, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const analysis::PerformanceStiffness stiffness =
      analysis::check_performance_stiffness(*workcell, *r, *cable_model, progress);
  const auto& cases = workcell->evaluator().cases();
  const auto& g = workcell->geometry();
  const std::vector<compute::FailingCase>& listed = report.failures;
  const std::size_t interference_listed =
      static_cast<std::size_t>(std::count_if(listed.begin(), listed.end(), [](const compute::FailingCase& f) {
        return f.kind == compute::FailureKind::Interference;
      }));
  const std::size_t tension_listed = listed.size() - interference_listed;
  const std::size_t tension_entries = report.tension_failures;
  const std::size_t interference_entries = report.interference_contacts;

  if (args.has("--json")) {
    nlohmann::json j = json_document("feasibility", 1);
    j["cell"] = loaded->source;
    j["model"] = to_string(*cable_model);
    j["configuration"] = parameters_to_json(loaded->cell, *r);
    j["feasible"] = report.feasible();
    j["cases"] = report.case_count;
    j["poses"] = report.pose_count;
    j["tension_failures"] = report.tension_failures;
    j["interference_failures"] = report.interference_failures;
    j["tension_margin_N"] = report.tension_margin;
    j["interference_margin_m"] =
        options.check_interference ? nlohmann::json(report.interference_margin) : nlohmann::json(nullptr);
    j["seconds"] = seconds;
    j["interference_contacts"] = report.interference_contacts;
    j["failures_total"] = report.tension_failures + report.interference_contacts;
    j["failures_listed"] = listed.size();
    j["max_failures"] = max_failures;
    auto failures = nlohmann::json::array();
    for (const auto& f : listed) {
      nlohmann::json e;
      e["kind"] = compute::to_string(f.kind);
      e["pose"] = pose_to_json(cases.poses[static_cast<std::size_t>(f.pose)]);
      if (f.motion >= 0) {
        const auto& m = cases.motions[static_cast<std::size_t>(f.motion)];
        e["acceleration_m_per_s2"] = {m.acceleration.x(), m.acceleration.y(), m.acceleration.z()};
        e["angular_acceleration_rad_per_s2"] = {m.angular_acceleration.x(), m.angular_acceleration.y(),
                                                m.angular_acceleration.z()};
      } else {
        e["contact"] = compute::to_string(f.contact);
        e["other"] = f.other;
      }
      auto ids = nlohmann::json::array();
      for (int i = 0; i < g.cable_count(); ++i) {
        if (((f.cables >> i) & 1U) != 0) ids.push_back(g.cable_ids()[static_cast<std::size_t>(i)]);
      }
      e["cables"] = ids;
      // A tension failure misses its limits by a force, an interference by a distance.
      if (f.kind == compute::FailureKind::Interference) {
        e["clearance_m"] = f.margin;
      } else {
        e["margin_N"] = f.margin;  // null (minus infinity) when rank deficient
      }
      failures.push_back(e);
    }
    j["failures"] = failures;
    j["stiffness"] = stiffness_json(stiffness, cases);
    ctx.out << json_text(j) << '\n';
    return report.feasible() ? kOk : kInfeasible;
  }

  auto& o = ctx.out;
  o << "cell " << loaded->source << ", model " << to_string(*cable_model) << ", r = " << format_vector(*r, 3)
    << '\n';
  o << report.case_count << " cases (" << report.pose_count << " poses x " << cases.motions.size()
    << " motions) in " << std::fixed << std::setprecision(1) << seconds * 1e3 << " ms\n";
  o << (report.feasible() ? "FEASIBLE" : "INFEASIBLE") << ": " << report.tension_failures
    << " cases fail the tension limits, " << report.interference_failures << " poses interfere\n";
  o << "tension margin " << std::setprecision(1) << report.tension_margin << " N, clearance margin ";
  if (options.check_interference) {
    o << std::setprecision(4) << report.interference_margin << " m\n";
  } else {
    o << "n/a (not checked)\n";
  }
  print_stiffness(stiffness, cases, o);
  if (!listed.empty()) {
    o << '\n';
    if (tension_listed > 0)
      o << (tension_listed == tension_entries ? "every one" : "the worst " + std::to_string(tension_listed))
        << " of " << tension_entries << " failing case" << (tension_entries == 1 ? "" : "s")
        << " (least margin first)";
    if (tension_listed > 0 && interference_listed > 0) o << ", then ";
    if (interference_listed > 0)
      o << (interference_listed == interference_entries ? "every one"
                                                        : "the worst " + std::to_string(interference_listed))
        << " of " << interference_entries << " contact" << (interference_entries == 1 ? "" : "s")
        << " (least clearance first)";
    o << ":\n";
    for (const auto& f : listed) {
      const auto& pose = cases.poses[static_cast<std::size_t>(f.pose)];
      o << "  " << std::left << std::setw(13) << compute::to_string(f.kind) << std::right << " pose ("
        << std::setprecision(2) << pose.position.x() << ", " << pose.position.y() << ", " << pose.position.z()
        << "; " << pose.angles.x() * 57.29577951308232 << ", " << pose.angles.y() * 57.29577951308232 << ", "
        << pose.angles.z() * 57.29577951308232 << " deg)";
      if (f.motion >= 0) {
        const auto& m = cases.motions[static_cast<std::size_t>(f.motion)];
        o << " a (" << m.acceleration.x() << ", " << m.acceleration.y() << ", " << m.acceleration.z()
          << ") α (" << m.angular_acceleration.x() << ", " << m.angular_acceleration.y() << ", "
          << m.angular_acceleration.z() << ")";
      } else {
        o << ' ' << compute::to_string(f.contact);
      }
      o << " cables " << cables_of(g, f.cables)
        << (f.kind == compute::FailureKind::Interference ? ", clearance " : ", margin ")
        << std::setprecision(3) << f.margin
        << (f.kind == compute::FailureKind::Interference ? " m\n" : " N\n");
    }
  }
  return report.feasible() ? kOk : kInfeasible;
}

}  // namespace

Command make_feasibility_command() {
  return Command{
      "feasibility",
      "CELL.json [--r r1,...,rp] [options]",
      "Checks one configuration over the whole discretised performance set: wrench feasibility of every "
      "case and interference at every pose, with counts, failing cases and margins, and the worst of the "
      "platform's stiffness indices at rest over the poses.",
      {example_option(),
       configuration_option(),
       {"--model", "straight|hefty|catenary", "cable model; default: the cell's"},
       {"--no-interference", "", "check the tension limits only"},
       {"--max-failures", "N",
        "list the N worst failures of each kind (tension, interference); 0 lists all; default " +
            std::to_string(kDefaultMaxFailures)},
       {"--json", "", "print JSON (fields in docs/cli.md)"}},
      0,
      1,
      run_feasibility,
      {},
      {{kOk, "every case is feasible and no pose interferes"},
       {kInfeasible, "a case fails the tension limits or a pose interferes"},
       {kBadInput, "a bad cell, option value or usage"}}};
}

}  // namespace cablecell::cli
