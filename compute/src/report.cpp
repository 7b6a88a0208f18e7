#include "cablecell/compute/report.hpp"
#include "cablecell/compute/csv.hpp"

#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/performance_set.hpp"
#include "cablecell/compute/svg_plot.hpp"
#include "cablecell/compute/trajectory_check.hpp"
#include "cablecell/model/cell_io.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace cablecell::compute {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

nlohmann::json vector_json(const ParameterVector& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) j.push_back(v[k]);
  return j;
}

nlohmann::json energy_json(const TrajectoryEnergy& e) {
  nlohmann::json j;
  j["label"] = e.label;
  j["mode"] = to_string(e.mode);
  j["total_J"] = e.total;
  j["feasible"] = e.feasible;
  j["first_infeasible"] = e.first_infeasible;
  j["samples"] = e.samples.size();
  if (!e.message.empty()) j["message"] = e.message;
  return j;
}

// Relative saving (a - b) / a; 0 when a is not a positive finite energy.
double saving(double a, double b) {
  return a > 0 && std::isfinite(a) && std::isfinite(b) ? (a - b) / a : 0.0;
}

std::string csv_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

}  // namespace

const char* to_string(ReportStatus status) {
  switch (status) {
    case ReportStatus::Complete:
      return "complete";
    case ReportStatus::Infeasible:
      return "infeasible";
    case ReportStatus::BadInput:
      return "bad input";
    case ReportStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

ReportOptions report_options(const model::Cell& cell) {
  const auto& a = cell.analysis;
  ReportOptions o;
  o.cable_model = a.cable_model;
  o.mode = a.energy_mode;
  o.bounds.cable_model = a.cable_model;
  o.bounds.step = a.bound_step;
  o.bounds.tolerance = a.bound_tolerance;
  o.bounds.certification_samples = a.certification_samples;
  o.offline.cable_model = a.cable_model;
  o.offline.max_evaluations = a.offline_max_evaluations;
  o.online_step = a.online_step;
  o.online_iterations = a.online_iterations;
  return o;
}

PaperReport run_report(const model::Cell& cell, const std::filesystem::path& base_dir,
                       const std::string& trajectory_id, const ReportOptions& options, ProgressSink& progress,
                       std::stop_token stop) {
  const auto wall = Clock::now();
  PaperReport report;
  report.cell_id = cell.id;
  report.options = options;
  auto finish = [&](ReportStatus status, std::string message) {
    report.status = status;
    report.message = std::move(message);
    report.seconds.total = since(wall);
    return report;
  };

  const model::Trajectory* trajectory = nullptr;
  if (trajectory_id.empty()) {
    if (cell.trajectories.empty())
      return finish(ReportStatus::BadInput, "the cell has no trajectory (/trajectories is empty)");
    trajectory = &cell.trajectories.front();
  } else {
    trajectory = cell.find_trajectory(trajectory_id);
    if (trajectory == nullptr) {
      std::string known;
      for (const auto& t : cell.trajectories) known += (known.empty() ? "" : ", ") + t.id;
      return finish(ReportStatus::BadInput, "no trajectory '" + trajectory_id + "' in the cell (it has: " +
                                                (known.empty() ? "none" : known) + ")");
    }
  }
  report.trajectory_id = trajectory->id;

  // The trajectory first: a bad one is bad input, found before minutes of bound search.
  auto start = Clock::now();
  auto sampled = sample_trajectory(*trajectory);
  report.seconds.trajectory = since(start);
  if (!sampled.ok()) {
    const auto index = static_cast<std::size_t>(trajectory - cell.trajectories.data());
    std::string why = "trajectory '" + trajectory->id + "' cannot be sampled:";
    for (const auto& p : sampled.problems) {
      why += " /trajectories/" + std::to_string(index) + p.pointer + ": " + p.value + " — " + p.message + ";";
    }
    return finish(ReportStatus::BadInput, why);
  }
  report.trajectory = std::move(*sampled.value);

  const CellGeometry geometry(cell);
  if (geometry.parameter_count() == 0) {
    return finish(ReportStatus::BadInput,
                  "the cell has no reconfiguration parameters (/parameters is empty): no bounds, optimum or "
                  "reconfiguration to compute");
  }
  report.parameter_ids = geometry.parameter_ids();
  report.cable_ids = geometry.cable_ids();
  std::optional<InterferenceChecker> interference;
  try {
    interference.emplace(cell, geometry, base_dir);
  } catch (const std::runtime_error& e) {
    return finish(ReportStatus::BadInput, e.what());
  }
  // A trajectory outside the performance set would run where the bounds promise nothing.
  const TrajectoryCheck check = check_trajectory(cell, report.trajectory, &*interference);
  if (!check.ok()) {
    return finish(ReportStatus::BadInput,
                  "trajectory '" + trajectory->id + "' " + to_string(check.fault) + ": " + check.message);
  }
  const FeasibilityEvaluator evaluator(geometry, *interference, discretise(cell.performance));

  // Bounds B_r (paper eq. 8).
  start = Clock::now();
  report.bounds = find_bounds(evaluator, options.bounds, progress, stop);
  report.seconds.bounds = since(start);
  report.seconds.upper_bounds = report.bounds.seconds_upper;
  if (report.bounds.status == BoundsStatus::Cancelled)
    return finish(ReportStatus::Cancelled, "cancelled during the bound search");
  if (!report.bounds.certified()) {
    return finish(ReportStatus::Infeasible,
                  std::string("no bounds: ") + to_string(report.bounds.status) +
                      " (no configuration is feasible over the whole performance set)");
  }

  // Offline optimum r_opt over the boundary poses (paper eq. 11-12, 17).
  start = Clock::now();
  report.offline =
      optimise_offline(geometry, boundary_poses(cell.performance), report.bounds.lower, report.bounds.upper,
                       options.offline, progress, stop, options.bounds.tolerance);
  report.seconds.offline = since(start);
  if (stop.stop_requested()) return finish(ReportStatus::Cancelled, "cancelled during offline optimisation");
  if (!report.offline.ok)
    return finish(ReportStatus::Infeasible, "offline optimisation failed: " + report.offline.message);

  // Energies with the configuration fixed at r_min and at r_opt.
  progress.stage("energy at r_min and r_opt");
  start = Clock::now();
  report.at_r_min = energy_at_fixed_configuration(geometry, report.trajectory, report.bounds.lower,
                                                  options.cable_model, options.mode, "r_min");
  progress.progress(0.5);
  report.at_r_opt = energy_at_fixed_configuration(geometry, report.trajectory, report.offline.r_opt,
                                                  options.cable_model, options.mode, "r_opt");
  if (report.bounds.search_lower.size() == report.bounds.lower.size() &&
      (report.bounds.search_lower - report.bounds.lower).cwiseAbs().maxCoeff() > 0) {
    report.at_search_r_min =
        energy_at_fixed_configuration(geometry, report.trajectory, report.bounds.search_lower,
                                      options.cable_model, options.mode, "search r_min");
  }
  progress.progress(1.0);
  report.seconds.fixed_energies = since(start);

  // Online reconfiguration from r_opt (paper V.B).
  OnlineOptions online;
  online.cable_model = options.cable_model;
  online.mode = options.mode;
  online.step = options.online_step;
  online.iterations = options.online_iterations;
  online.lower = report.bounds.lower;
  online.upper = report.bounds.upper;
  online.interference = options.check_interference ? &*interference : nullptr;
  start = Clock::now();
  report.online =
      reconfigure_online(geometry, report.trajectory, report.offline.r_opt, online, progress, stop);
  report.seconds.online = since(start);
  report.seconds.online_sample_median = report.online.median_sample_seconds;
  report.seconds.online_sample_max = report.online.max_sample_seconds;
  if (report.online.cancelled)
    return finish(ReportStatus::Cancelled, "cancelled during online reconfiguration");

  const double e_min = report.at_r_min.total, e_opt = report.at_r_opt.total,
               e_on = report.online.energy.total;
  report.saving_offline = saving(e_min, e_opt);
  report.saving_online = saving(e_opt, e_on);
  report.ordering_holds = e_min > e_opt && e_opt > e_on;

  std::string infeasible;
  for (const auto* e : {&report.at_r_min, &report.at_r_opt, &report.online.energy}) {
    if (!e->feasible) infeasible += (infeasible.empty() ? "" : "; ") + e->label + ": " + e->message;
  }
  if (!infeasible.empty()) return finish(ReportStatus::Infeasible, infeasible);
  return finish(ReportStatus::Complete, "");
}

nlohmann::json report_json(const PaperReport& r) {
  nlohmann::json j;
  j["format"] = kReportFormat;
  j["version"] = kReportVersion;
  j["status"] = to_string(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["cell"] = r.cell_id;
  j["trajectory"] = r.trajectory_id;
  j["cable_model"] = r.options.cable_model == model::CableModel::Straight ? "straight"
                     : r.options.cable_model == model::CableModel::Hefty  ? "hefty"
                                                                          : "catenary";
  j["energy_mode"] = to_string(r.options.mode);
  j["parameters"] = r.parameter_ids;
  j["online_step_m"] = r.options.online_step;
  j["online_iterations"] = r.options.online_iterations;
  if (r.bounds.lower.size() > 0) {
    j["bounds"] = {{"status", to_string(r.bounds.status)},
                   {"r_min", vector_json(r.bounds.lower)},
                   {"r_max", vector_json(r.bounds.upper)},
                   {"evaluations", r.bounds.evaluations},
                   {"shrunk", r.bounds.shrunk}};
  }
  if (r.offline.ok) {
    j["offline"] = {{"r_opt", vector_json(r.offline.r_opt)},
                    {"criterion", r.offline.criterion},
                    {"on_upper_bounds", r.offline.on_upper_bounds},
                    {"distance_to_upper_m", r.offline.distance_to_upper},
                    {"poses", r.offline.poses.size()}};
  }
  j["trajectory_samples"] = r.trajectory.samples.size();
  j["trajectory_duration_s"] = r.trajectory.duration();
  nlohmann::json energies;
  energies["r_min"] = energy_json(r.at_r_min);
  energies["r_opt"] = energy_json(r.at_r_opt);
  energies["online"] = energy_json(r.online.energy);
  if (!r.at_search_r_min.samples.empty()) energies["search_r_min"] = energy_json(r.at_search_r_min);
  j["energy"] = energies;
  j["E_OffM_J"] = r.at_r_min.total;
  j["E_Offline_J"] = r.at_r_opt.total;
  j["E_Online_J"] = r.online.energy.total;
  j["saving_offline"] = r.saving_offline;
  j["saving_online"] = r.saving_online;
  j["ordering_holds"] = r.ordering_holds;
  j["seconds"] = {{"upper_bounds", r.seconds.upper_bounds},
                  {"bounds", r.seconds.bounds},
                  {"offline", r.seconds.offline},
                  {"trajectory", r.seconds.trajectory},
                  {"fixed_energies", r.seconds.fixed_energies},
                  {"online", r.seconds.online},
                  {"online_sample_median", r.seconds.online_sample_median},
                  {"online_sample_max", r.seconds.online_sample_max},
                  {"total", r.seconds.total}};
  j["paper"] = {
      {"E_OffM_J", PaperNumbers::energy_r_min},
      {"E_Offline_J", PaperNumbers::energy_r_opt},
      {"E_Online_J", PaperNumbers::energy_online},
      {"saving_offline", PaperNumbers::saving_offline},
      {"saving_online", PaperNumbers::saving_online},
      {"seconds_upper_bounds", PaperNumbers::seconds_upper_bounds},
      {"seconds_bounds", {PaperNumbers::seconds_bounds_min, PaperNumbers::seconds_bounds_max}},
      {"seconds_online_iteration", {PaperNumbers::seconds_online_min, PaperNumbers::seconds_online_max}}};
  return j;
}

std::string report_csv(const PaperReport& r) {
  std::ostringstream csv;
  const std::array<const TrajectoryEnergy*, 3> cases = {&r.at_r_min, &r.at_r_opt, &r.online.energy};
  csv << "t_s,x_m,y_m,z_m,theta_x_deg,theta_y_deg,theta_z_deg";
  for (const auto* e : cases) {
    for (const auto& id : r.parameter_ids) csv << ',' << csv_field(e->label + '_' + id + "_m");
    for (std::size_t i = 0; i < r.cable_ids.size(); ++i)
      csv << ',' << e->label << "_tension_" << i + 1 << "_N";
    for (std::size_t i = 0; i < r.cable_ids.size(); ++i)
      csv << ',' << e->label << "_length_" << i + 1 << "_m";
    csv << ',' << e->label << "_E_on_J," << e->label << "_E_cumulative_J";
  }
  csv << '\n';
  std::array<double, 3> cumulative{};
  const std::size_t columns_per_case = r.parameter_ids.size() + 2 * r.cable_ids.size() + 2;
  for (std::size_t s = 0; s < r.trajectory.samples.size(); ++s) {
    const auto& sample = r.trajectory.samples[s];
    csv << csv_number(sample.time);
    for (int k = 0; k < 3; ++k) csv << ',' << csv_number(sample.pose[k]);
    for (int k = 3; k < 6; ++k) csv << ',' << csv_number(degrees(sample.pose[k]));
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const auto& samples = cases[c]->samples;
      if (s >= samples.size() || !samples[s].feasible) {
        for (std::size_t k = 0; k < columns_per_case; ++k) csv << ',';
        continue;
      }
      const auto& x = samples[s];
      for (Eigen::Index k = 0; k < x.r.size(); ++k) csv << ',' << csv_number(x.r[k]);
      for (Eigen::Index i = 0; i < x.tension.size(); ++i) csv << ',' << csv_number(x.tension[i]);
      for (Eigen::Index i = 0; i < x.length.size(); ++i) csv << ',' << csv_number(x.length[i]);
      cumulative[c] += x.energy;
      csv << ',' << csv_number(x.energy) << ',' << csv_number(cumulative[c]);
    }
    csv << '\n';
  }
  return csv.str();
}

std::map<std::string, std::string> report_plots(const PaperReport& r) {
  std::map<std::string, std::string> files;
  const auto& samples = r.trajectory.samples;
  std::vector<double> t;
  t.reserve(samples.size());
  for (const auto& s : samples) t.push_back(s.time);

  // The trajectory (the paper's Fig. 7): position and orientation against time.
  {
    LinePlot position{
        "Platform position along trajectory " + r.trajectory_id, "time t (s)", "position (m)", {}};
    LinePlot orientation{"Platform orientation", "time t (s)", "angle (deg)", {}};
    const char* names[6] = {"x", "y", "z", "θx", "θy", "θz"};
    for (int k = 0; k < 6; ++k) {
      PlotSeries series{names[k], t, {}, {}, false};
      for (const auto& s : samples) series.y.push_back(k < 3 ? s.pose[k] : degrees(s.pose[k]));
      (k < 3 ? position : orientation).series.push_back(std::move(series));
    }
    files["trajectory.svg"] = render_svg({position, orientation});
  }

  // r(t) online with the bounds r_min, r_max (the paper's Fig. 8, top).
  {
    LinePlot plot{"Reconfiguration parameters, online (Δr = " +
                      tick_label(r.options.online_step * 1000, 0.1) + " mm per sample)",
                  "time t (s)",
                  "r_k (m)",
                  {}};
    const std::array<const char*, 8> colors = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                               "#9467bd", "#8c564b", "#e377c2", "#17becf"};
    const auto& online = r.online.energy.samples;
    for (std::size_t k = 0; k < r.parameter_ids.size(); ++k) {
      const auto ki = static_cast<Eigen::Index>(k);
      const std::string color = colors[k % colors.size()];
      PlotSeries series{r.parameter_ids[k] + "(t)", {}, {}, color, false};
      for (const auto& s : online) {
        if (!s.feasible) break;
        series.x.push_back(s.time);
        series.y.push_back(s.r[ki]);
      }
      plot.series.push_back(std::move(series));
      if (r.bounds.lower.size() > ki && !t.empty()) {
        plot.series.push_back({k == 0 ? "r_min, r_max" : "",
                               {t.front(), t.back()},
                               {r.bounds.lower[ki], r.bounds.lower[ki]},
                               color,
                               true});
        plot.series.push_back(
            {"", {t.front(), t.back()}, {r.bounds.upper[ki], r.bounds.upper[ki]}, color, true});
      }
    }
    files["parameters.svg"] = render_svg(plot);
  }

  // Cumulative energy and instantaneous power of the three cases (the paper's Fig. 8, bottom).
  {
    LinePlot energy{
        std::string("Cumulative energy (") + to_string(r.options.mode) + ")", "time t (s)", "energy (J)", {}};
    LinePlot power{"Instantaneous power E_on(s) / Δt", "time t (s)", "power (W)", {}};
    const std::array<std::pair<const TrajectoryEnergy*, const char*>, 3> cases = {
        std::pair{&r.at_r_min, "E_OffM (r_min)"}, std::pair{&r.at_r_opt, "E_Offline (r_opt)"},
        std::pair{&r.online.energy, "E_Online"}};
    for (const auto& [e, name] : cases) {
      PlotSeries cumulative{name, {}, {}, {}, false};
      PlotSeries instantaneous{name, {}, {}, {}, false};
      double sum = 0;
      for (std::size_t s = 0; s < e->samples.size(); ++s) {
        const auto& x = e->samples[s];
        if (!x.feasible) break;
        sum += x.energy;
        cumulative.x.push_back(x.time);
        cumulative.y.push_back(sum);
        if (s > 0) {
          const double dt = x.time - e->samples[s - 1].time;
          if (dt > 0) {
            instantaneous.x.push_back(x.time);
            instantaneous.y.push_back(x.energy / dt);
          }
        }
      }
      energy.series.push_back(std::move(cumulative));
      power.series.push_back(std::move(instantaneous));
    }
    files["energy.svg"] = render_svg(energy);
    files["power.svg"] = render_svg(power);
  }
  return files;
}

const model::OutputFolderKind& report_folder_kind() {
  static const model::OutputFolderKind kind = [] {
    model::OutputFolderKind k{"report", {"report.json", "samples.csv"}, "report.json", kReportFormat};
    for (const char* plot : {"trajectory", "parameters", "energy", "power"}) {
      k.names.push_back(std::string(plot) + ".svg");
      k.names.push_back(std::string(plot) + ".png");
    }
    return k;
  }();
  return kind;
}

std::map<std::string, std::string> report_files(const PaperReport& report,
                                                std::map<std::string, std::string> plots) {
  std::map<std::string, std::string> files = std::move(plots);
  files["samples.csv"] = report_csv(report);
  files["report.json"] = report_json(report).dump(2) + "\n";
  return files;
}

bool write_report_folder(const std::map<std::string, std::string>& files,
                         const std::filesystem::path& directory, std::string* error) {
  const std::vector<std::pair<std::string, std::string>> list(files.begin(), files.end());
  return model::write_folder_atomically(directory, list, report_folder_kind(), error);
}

}  // namespace cablecell::compute
