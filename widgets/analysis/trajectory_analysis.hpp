// The trajectory analysis of the open cell (paper section V end to end, compute::run_report) and
// what the designer needs beside it: the cable limits and the sum of tensions at every boundary
// pose of the performance set for r_min and r_opt. Computed once in a job; playback and the plots
// only read it, so nothing is recomputed while the animation runs.
#pragma once

#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/report.hpp"
#include "cablecell/model/cell.hpp"
#include "widgets/document/pose_evaluation.hpp"

#include <QString>

#include <filesystem>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::widgets {

// The document result of the trajectory job (a std::shared_ptr<const TrajectoryAnalysis>).
inline constexpr char kTrajectoryAnalysisKey[] = "Trajectory analysis";

struct TrajectoryAnalysis;
class CellDocument;
// The document's trajectory analysis, or null when there is none (stale ones included).
std::shared_ptr<const TrajectoryAnalysis> stored_trajectory_analysis(const CellDocument& document);

// The three ways of driving the same trajectory that the paper compares.
enum class PlaybackMode { RMin, ROpt, Online };
inline constexpr PlaybackMode kPlaybackModes[] = {PlaybackMode::RMin, PlaybackMode::ROpt,
                                                  PlaybackMode::Online};
QString to_display_string(PlaybackMode mode);

struct TrajectoryAnalysis {
  compute::PaperReport report;
  std::vector<double> tension_min;  // per cable (N), from its cable type
  std::vector<double> tension_max;
  // Σ τ_i at each boundary pose (report.offline.poses), static equilibrium; +inf where the pose
  // is not wrench-feasible at that configuration.
  std::vector<double> boundary_sum_r_min;
  std::vector<double> boundary_sum_r_opt;
  // Per mode (kPlaybackModes order), Σ E_on up to and including each sample of that case (J).
  std::vector<double> cumulative_energy[3];

  // The energy case played in `mode` (r_min, r_opt or online).
  [[nodiscard]] const compute::TrajectoryEnergy& energyOf(PlaybackMode mode) const;
  [[nodiscard]] double sampleTime() const;
  [[nodiscard]] double duration() const { return report.trajectory.duration(); }
  [[nodiscard]] std::size_t sampleCount() const { return report.trajectory.samples.size(); }
};

// The job's work: run_report with compute::report_options(cell) (cell copied by the caller, so
// the worker never reads the document), then the boundary sums. `trajectory_id` empty: the
// cell's first trajectory.
std::shared_ptr<const TrajectoryAnalysis> analyse_trajectory(const model::Cell& cell,
                                                             const std::filesystem::path& base_dir,
                                                             const std::string& trajectory_id,
                                                             compute::ProgressSink& progress,
                                                             std::stop_token stop);

// What the animation shows at one instant.
struct PlaybackFrame {
  double time = 0;         // s on the trajectory's clock
  std::size_t sample = 0;  // the sample at or before `time`
  compute::Pose pose;      // linear between the neighbouring samples
  compute::ParameterVector r;
  std::vector<double> tension;   // chord tension per cable (N); empty where the case stopped
  bool feasible = false;         // the case reached this sample with a feasible distribution
  double cumulative_energy = 0;  // of the case up to `sample` (J)
};

// The frame of `mode` at `time` (clamped to [0, duration]). Between samples the pose, r and
// tensions are interpolated linearly so that slow playback moves smoothly; at a sample's time
// they are that sample's values. Past a case's first infeasible sample r stays at the last
// value reached and there are no tensions.
PlaybackFrame frame_at(const TrajectoryAnalysis& analysis, PlaybackMode mode, double time);

// The frame's tensions as the view and the tension chart read them (colours, limits, message).
PoseEvaluation evaluation_of(const TrajectoryAnalysis& analysis, PlaybackMode mode,
                             const PlaybackFrame& frame);

}  // namespace cablecell::widgets
