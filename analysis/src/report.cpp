// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/report.hpp"

#include "cablecell/analysis/csv.hpp"
#include "cablecell/analysis/svg_plot.hpp"

#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/json_document.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>

namespace cablecell::analysis {

using namespace compute;

namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

nlohmann::json vector_json(const ParameterVector& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) j.push_back(v[k]);
  return j;
}

// A case's total, or null when it was not computed (the study stopped before it) or stopped at
// an infeasible sample (the sum so far is no energy of the trajectory).
nlohmann::json total_or_null(const TrajectoryEnergy& e) {
  return computed(e) ? nlohmann::json(e.total) : nlohmann::json(nullptr);
}

nlohmann::json value_or_null(bool known, double v) {
  return known ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json energy_json(const TrajectoryEnergy& e) {
  if (e.samples.empty()) return nullptr;
  nlohmann::json j;
  j["label"] = e.label;
  j["mode"] = to_string(e.mode);
  j["total_J"] = total_or_null(e);
  j["feasible"] = e.feasible;
  j["first_infeasible"] = e.first_infeasible;
  j["samples"] = e.samples.size();
  if (!e.message.empty()) j["message"] = e.message;
  return j;
}

std::string csv_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

}  // namespace

bool computed(const TrajectoryEnergy& e) { return !e.samples.empty() && e.feasible; }

ReportSteps report_steps(const TrajectoryStudy& r) {
  ReportSteps s;
  s.bounds = r.bounds.evaluations > 0 || r.bounds.lower.size() > 0;
  s.offline = r.offline.ok || !r.offline.message.empty();
  s.fixed_energies = !r.at_r_min.samples.empty();
  s.trajectory_optimum = r.trajectory_optimum.ok || !r.trajectory_optimum.message.empty();
  s.online = !r.online.energy.samples.empty();
  s.saving_offline = computed(r.at_r_min) && computed(r.at_r_opt);
  s.saving_online = computed(r.at_r_opt) && computed(r.online.energy);
  s.saving_trajectory_optimum = computed(r.at_r_opt) && r.trajectory_optimum.ok;
  s.ordering = s.saving_offline && s.saving_online;
  return s;
}

nlohmann::json report_json(const TrajectoryStudy& r) {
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
                    {"pose_criterion", model::to_string(r.offline.pose_criterion)},
                    {"on_upper_bounds", r.offline.on_upper_bounds},
                    {"distance_to_upper_m", r.offline.distance_to_upper},
                    {"poses", r.offline.poses.size()}};
  }
  if (r.trajectory_optimum.ok || !r.trajectory_optimum.message.empty()) {
    const TrajectoryOptimum& t = r.trajectory_optimum;
    nlohmann::json o = {
        {"ok", t.ok}, {"criterion", to_string(t.criterion)}, {"energy_mode", to_string(t.mode)}};
    if (!t.message.empty()) o["message"] = t.message;
    if (t.ok) {
      o["r"] = vector_json(t.r);
      o["energy_J"] = t.energy.total;
      o["sum_of_tensions_N"] = t.sum_of_tensions;
      o["tension_margin_N"] = t.tension_margin;
      o["interference_checked"] = t.interference_checked;
      if (t.interference_checked) o["interference_margin_m"] = t.interference_margin;
      o["interference_rejected"] = t.interference_rejected;
      o["grid_points_per_parameter"] = t.grid_points;
      o["grid_size"] = t.grid_size;
      o["grid_feasible"] = t.grid_feasible;
      o["local_method"] = "LD_SLSQP";
      o["local_status"] = t.optimiser_status;
      o["cross_check"] = {{"method", "LN_COBYLA"},
                          {"r", vector_json(t.cross_check_r)},
                          {"energy_J", t.cross_check_value},
                          {"status", t.cross_check_status}};
      o["evaluations"] = t.evaluations;
    }
    j["trajectory_optimum"] = o;
  }
  const bool sampled = !r.trajectory.samples.empty();
  j["trajectory_samples"] = r.trajectory.samples.size();
  j["trajectory_duration_s"] = value_or_null(sampled, r.trajectory.duration());
  nlohmann::json energies;
  energies["r_min"] = energy_json(r.at_r_min);
  energies["r_opt"] = energy_json(r.at_r_opt);
  energies["online"] = energy_json(r.online.energy);
  if (r.trajectory_optimum.ok) energies["trajectory_optimum"] = energy_json(r.trajectory_optimum.energy);
  if (!r.at_search_r_min.samples.empty()) energies["search_r_min"] = energy_json(r.at_search_r_min);
  j["energy"] = energies;
  const ReportSteps ran = report_steps(r);
  j["E_OffM_J"] = total_or_null(r.at_r_min);
  j["E_Offline_J"] = total_or_null(r.at_r_opt);
  j["E_Online_J"] = total_or_null(r.online.energy);
  if (r.trajectory_optimum.ok) j["E_TrajectoryOptimum_J"] = r.trajectory_optimum.energy.total;
  j["saving_offline"] = value_or_null(ran.saving_offline, r.saving_offline);
  j["saving_online"] = value_or_null(ran.saving_online, r.saving_online);
  if (r.trajectory_optimum.ok)
    j["saving_trajectory_optimum"] =
        value_or_null(ran.saving_trajectory_optimum, r.saving_trajectory_optimum);
  j["ordering_holds"] = ran.ordering ? nlohmann::json(r.ordering_holds) : nlohmann::json(nullptr);
  j["seconds"] = {{"upper_bounds", value_or_null(ran.bounds, r.seconds.upper_bounds)},
                  {"bounds", value_or_null(ran.bounds, r.seconds.bounds)},
                  {"offline", value_or_null(ran.offline, r.seconds.offline)},
                  {"trajectory", value_or_null(sampled, r.seconds.trajectory)},
                  {"fixed_energies", value_or_null(ran.fixed_energies, r.seconds.fixed_energies)},
                  {"trajectory_optimum", value_or_null(ran.trajectory_optimum, r.seconds.trajectory_optimum)},
                  {"online", value_or_null(ran.online, r.seconds.online)},
                  {"online_sample_median", value_or_null(ran.online, r.seconds.online_sample_median)},
                  {"online_sample_max", value_or_null(ran.online, r.seconds.online_sample_max)},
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

std::string report_csv(const TrajectoryStudy& r) {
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

std::map<std::string, std::string> report_plots(const TrajectoryStudy& r) {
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

std::map<std::string, std::string> report_files(const TrajectoryStudy& report,
                                                std::map<std::string, std::string> plots) {
  std::map<std::string, std::string> files = std::move(plots);
  files["samples.csv"] = report_csv(report);
  files["report.json"] = model::json_document_text(report_json(report)) + "\n";
  return files;
}

bool write_report_folder(const std::map<std::string, std::string>& files,
                         const std::filesystem::path& directory, std::string* error) {
  const std::vector<std::pair<std::string, std::string>> list(files.begin(), files.end());
  return model::write_folder_atomically(directory, list, report_folder_kind(), error);
}

}  // namespace cablecell::analysis
