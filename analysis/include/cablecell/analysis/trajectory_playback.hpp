// SPDX-License-Identifier: GPL-3.0-or-later
// A trajectory study with what playing it back needs beside it: the cable limits, the cumulative
// energy of each strategy, and the sum of tensions at every boundary pose of the performance set
// for r_min and r_opt. Computed once in a job; playback and plots only read it, so nothing is
// recomputed while an animation runs.
#pragma once

#include "cablecell/analysis/strategy.hpp"
#include "cablecell/analysis/trajectory_study.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::analysis {

struct TrajectoryAnalysis {
  TrajectoryStudy study;
  std::vector<double> tension_min;  // per cable (N), from its cable type
  std::vector<double> tension_max;
  // Σ τ_i at each boundary pose (study.offline.poses), static equilibrium; +inf where the pose
  // is not wrench-feasible at that configuration.
  std::vector<double> boundary_sum_r_min;
  std::vector<double> boundary_sum_r_opt;
  // Per strategy (kStrategies order), Σ E_on up to and including each sample of that case (J).
  std::array<std::vector<double>, 3> cumulative_energy;

  [[nodiscard]] const compute::TrajectoryEnergy& energy_of(Strategy strategy) const {
    return analysis::energy_of(study, strategy);
  }
  [[nodiscard]] double sample_time() const;
  [[nodiscard]] double duration() const { return study.trajectory.duration(); }
  [[nodiscard]] std::size_t sample_count() const { return study.trajectory.samples.size(); }
};

// study_trajectory with the cell's analysis settings, then the cumulative energies and the
// boundary sums. `trajectory_id` empty: the cell's first trajectory.
std::shared_ptr<const TrajectoryAnalysis> analyse_trajectory(const model::Cell& cell,
                                                             const std::filesystem::path& folder,
                                                             const std::string& trajectory_id,
                                                             compute::ProgressSink& progress,
                                                             std::stop_token stop = {});

// What an animation shows at one instant.
struct PlaybackFrame {
  double time = 0;         // s on the trajectory's clock
  std::size_t sample = 0;  // the sample at or before `time`
  compute::Pose pose;      // linear between the neighbouring samples
  compute::ParameterVector r;
  std::vector<double> tension;   // chord tension per cable (N); empty where the case stopped
  bool feasible = false;         // the case reached this sample with a feasible distribution
  double cumulative_energy = 0;  // of the case up to `sample` (J)
};

// The frame of `strategy` at `time` (clamped to [0, duration]). Between samples the pose, r and
// tensions are interpolated linearly so that slow playback moves smoothly; at a sample's time
// they are that sample's values. Past a case's first infeasible sample r stays at the last
// value reached and there are no tensions.
PlaybackFrame frame_at(const TrajectoryAnalysis& analysis, Strategy strategy, double time);

// The smallest distance of the frame's tensions to their limits (N); 0 without tensions.
double tension_margin(const TrajectoryAnalysis& analysis, const PlaybackFrame& frame);

}  // namespace cablecell::analysis
