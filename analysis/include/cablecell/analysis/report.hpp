// SPDX-License-Identifier: GPL-3.0-or-later
// The writers of a trajectory study: report.json (numbers, times, and the paper's numbers beside
// ours for comparison), samples.csv (one row per trajectory sample) and SVG figures, gathered in
// one report folder written as a whole.
#pragma once

#include "cablecell/analysis/trajectory_study.hpp"
#include "cablecell/model/file_access.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

namespace cablecell::analysis {

// The paper's results (section V.B and VI), the comparison table of report.json and
// `cablecell report`.
struct PaperNumbers {
  static constexpr double energy_r_min = 4.5556e5;       // E_ΣOffM (J)
  static constexpr double energy_r_opt = 3.8618e5;       // E_ΣOffline (J)
  static constexpr double energy_online = 3.7955e5;      // E_ΣOnline (J)
  static constexpr double saving_offline = 0.1523;       // (E_OffM - E_Offline) / E_OffM
  static constexpr double saving_online = 0.017187;      // (E_Offline - E_Online) / E_Offline
  static constexpr double seconds_upper_bounds = 120;    // "around 2 min" for r_max
  static constexpr double seconds_bounds_min = 40 * 60;  // "40-50 min" for r_min, all checks
  static constexpr double seconds_bounds_max = 50 * 60;
  static constexpr double seconds_online_min = 0.030;  // "30-40 ms" per online iteration
  static constexpr double seconds_online_max = 0.040;
  static constexpr double sample_time = 0.01;  // dt (s)
};

// Whether a case's energy is known: computed, and every sample feasible.
bool computed(const compute::TrajectoryEnergy& energy);

// Which steps of a study ran and which of its derived numbers can be given: a study that stopped
// early (bad input, no bounds, an infeasible sample) leaves the others unknown, which report.json
// writes as null and `cablecell report` as "n/a", never as 0.
struct ReportSteps {
  bool bounds = false;
  bool offline = false;
  bool fixed_energies = false;
  bool trajectory_optimum = false;
  bool online = false;
  bool saving_offline = false;             // E_OffM and E_Offline both known
  bool saving_online = false;              // E_Offline and E_Online both known
  bool saving_trajectory_optimum = false;  // E_Offline and the trajectory's own optimum known
  bool ordering = false;                   // all three energies known
};
ReportSteps report_steps(const TrajectoryStudy& study);

// Everything in the study except the per-sample table: numbers, the paper's, times, files.
// Numbers the study did not reach are null.
nlohmann::json report_json(const TrajectoryStudy& study);

// One row per trajectory sample: t, the pose (m, degrees), then for each case (r_min, r_opt,
// online) r, tensions, chord lengths, E_on(s) and the cumulative energy. A case that stopped at
// an infeasible sample leaves its later cells empty.
std::string report_csv(const TrajectoryStudy& study);

// File name -> SVG text: trajectory.svg (position and orientation against time),
// parameters.svg (online r_k(t) with r_min, r_max), energy.svg (cumulative energy of the three
// cases), power.svg (instantaneous power E_on(s)/Δt).
std::map<std::string, std::string> report_plots(const TrajectoryStudy& study);

// What a report folder may hold (report.json marks it with "format": kReportFormat).
inline constexpr const char* kReportFormat = "cablecell-report";
inline constexpr int kReportVersion = 2;
const model::OutputFolderKind& report_folder_kind();

// File name -> contents of a report folder: report.json, samples.csv and `plots` (the SVG of
// report_plots(), and PNG copies where the caller has them).
std::map<std::string, std::string> report_files(const TrajectoryStudy& study,
                                                std::map<std::string, std::string> plots);

// Replaces `directory` with `files` as a whole (model::write_folder_atomically): a folder that
// holds anything but a previous report is refused untouched. False with `error` on failure.
bool write_report_folder(const std::map<std::string, std::string>& files,
                         const std::filesystem::path& directory, std::string* error = nullptr);

}  // namespace cablecell::analysis
