// The paper's section V end to end (Nguyen et al. 2014, V.A-V.B and VI): bounds B_r, the offline
// optimum r_opt, the trajectory, the energy at r_min and at r_opt, online reconfiguration from
// r_opt, the two saving rates, the time of each step, and the paper's numbers beside ours.
// Writers turn a report into JSON, a per-sample CSV table and SVG figures.
#pragma once

#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/offline.hpp"
#include "cablecell/compute/online.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/trajectory.hpp"
#include "cablecell/model/cell.hpp"
#include "cablecell/model/file_access.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::compute {

// The paper's results (section V.B and VI) for comparison.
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

struct ReportOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  EnergyMode mode = EnergyMode::Absolute;
  BoundsOptions bounds;
  OfflineOptions offline;
  double online_step = 0.005;  // Δr (m)
  int online_iterations = 3;
  bool check_interference = true;  // bounds and online keep every pose interference-free
};
// The options a cell's analysis settings ask for.
ReportOptions report_options(const model::Cell& cell);

enum class ReportStatus {
  Complete,    // every step ran and every trajectory sample is feasible in all three cases
  Infeasible,  // no certified bounds, no offline optimum, or a trajectory sample infeasible
  BadInput,    // unknown trajectory, or a trajectory that cannot be sampled
  Cancelled
};
const char* to_string(ReportStatus status);

struct ReportTimes {
  double upper_bounds = 0;  // finding r_max (s)
  double bounds = 0;        // the whole bound search with certification (s)
  double offline = 0;
  double trajectory = 0;
  double fixed_energies = 0;        // both fixed-configuration energies
  double online = 0;                // the whole online run
  double online_sample_median = 0;  // per sample
  double online_sample_max = 0;
  double total = 0;  // wall time of run_report
};

struct PaperReport {
  ReportStatus status = ReportStatus::BadInput;
  std::string message;  // what went wrong, in words (empty when Complete)
  std::string cell_id;
  std::string trajectory_id;
  ReportOptions options;
  std::vector<std::string> parameter_ids;
  std::vector<std::string> cable_ids;
  BoundsResult bounds;
  OfflineResult offline;
  SampledTrajectory trajectory;
  TrajectoryEnergy at_r_min;  // E_OffM
  TrajectoryEnergy at_r_opt;  // E_Offline
  // At the search's extreme lower configuration (paper eq. 8's r_min, before certification),
  // which the paper's E_OffM may mean when its box is not certified; empty when not computed.
  TrajectoryEnergy at_search_r_min;
  OnlineResult online;          // E_Online
  double saving_offline = 0;    // (E_OffM - E_Offline) / E_OffM
  double saving_online = 0;     // (E_Offline - E_Online) / E_Offline
  bool ordering_holds = false;  // E_OffM > E_Offline > E_Online
  ReportTimes seconds;
  [[nodiscard]] bool complete() const { return status == ReportStatus::Complete; }
};

// Runs every step; each later step needs the earlier ones, so the report stops at the first
// step that cannot go on and says why. `base_dir` resolves relative obstacle mesh paths; an empty
// `trajectory_id` takes the cell's first trajectory.
PaperReport run_report(const model::Cell& cell, const std::filesystem::path& base_dir,
                       const std::string& trajectory_id, const ReportOptions& options, ProgressSink& progress,
                       std::stop_token stop = {});

// Everything in the report except the per-sample table: numbers, the paper's, times, files.
nlohmann::json report_json(const PaperReport& report);

// One row per trajectory sample: t, the pose (m, degrees), then for each case (r_min, r_opt,
// online) r, tensions, chord lengths, E_on(s) and the cumulative energy. A case that stopped at
// an infeasible sample leaves its later cells empty.
std::string report_csv(const PaperReport& report);

// File name -> SVG text: trajectory.svg (position and orientation against time),
// parameters.svg (online r_k(t) with r_min, r_max), energy.svg (cumulative energy of the three
// cases), power.svg (instantaneous power E_on(s)/Δt).
std::map<std::string, std::string> report_plots(const PaperReport& report);

// What a report folder may hold (report.json marks it with "format": kReportFormat).
inline constexpr const char* kReportFormat = "cablecell-report";
inline constexpr int kReportVersion = 1;
const model::OutputFolderKind& report_folder_kind();

// File name -> contents of a report folder: report.json, samples.csv and `plots` (the SVG of
// report_plots(), and PNG copies where the caller has them).
std::map<std::string, std::string> report_files(const PaperReport& report,
                                                std::map<std::string, std::string> plots);

// Replaces `directory` with `files` as a whole (model::write_folder_atomically): a folder that
// holds anything but a previous report is refused untouched. False with `error` on failure.
bool write_report_folder(const std::map<std::string, std::string>& files,
                         const std::filesystem::path& directory, std::string* error = nullptr);

}  // namespace cablecell::compute
