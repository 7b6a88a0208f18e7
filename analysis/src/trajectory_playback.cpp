// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/trajectory_playback.hpp"

#include "cablecell/analysis/pose_evaluation.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/offline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cablecell::analysis {
namespace {

// A trajectory of one sample has no spacing of its own: the method's dt.
constexpr double kSingleSampleTime = 0.01;

}  // namespace

double TrajectoryAnalysis::sample_time() const {
  const auto& samples = study.trajectory.samples;
  return samples.size() >= 2 ? samples[1].time - samples[0].time : kSingleSampleTime;
}

std::shared_ptr<const TrajectoryAnalysis> analyse_trajectory(const model::Cell& cell,
                                                             const std::filesystem::path& folder,
                                                             const std::string& trajectory_id,
                                                             compute::ProgressSink& progress,
                                                             std::stop_token stop) {
  auto analysis = std::make_shared<TrajectoryAnalysis>();
  analysis->study = study_trajectory(cell, folder, trajectory_id, analysis_options(cell), progress, stop);
  TensionLimits limits = tension_limits(cell);
  analysis->tension_min = std::move(limits.min);
  analysis->tension_max = std::move(limits.max);
  for (const Strategy strategy : kStrategies) {
    auto& sums = analysis->cumulative_energy[index_of(strategy)];
    double total = 0;
    for (const auto& sample : analysis->energy_of(strategy).samples) {
      total += sample.feasible ? sample.energy : 0.0;
      sums.push_back(total);
    }
  }
  const auto& study = analysis->study;
  if (study.offline.ok && !stop.stop_requested()) {
    progress.stage("sum of tensions at the boundary poses");
    const compute::CellGeometry geometry(cell);
    const auto& poses = study.offline.poses;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (stop.stop_requested()) break;
      analysis->boundary_sum_r_min.push_back(
          compute::sum_of_tensions(geometry, study.bounds.lower, poses[k], study.options.cable_model));
      analysis->boundary_sum_r_opt.push_back(
          compute::sum_of_tensions(geometry, study.offline.r_opt, poses[k], study.options.cable_model));
      progress.progress(static_cast<double>(k + 1) / static_cast<double>(poses.size()));
    }
  }
  return analysis;
}

PlaybackFrame frame_at(const TrajectoryAnalysis& analysis, Strategy strategy, double time) {
  PlaybackFrame frame;
  const auto& samples = analysis.study.trajectory.samples;
  if (samples.empty()) return frame;
  time = std::clamp(time, samples.front().time, samples.back().time);
  frame.time = time;
  // Samples are every sample_time except the last, placed exactly at the end.
  const double dt = analysis.sample_time();
  auto lower = static_cast<std::size_t>(std::max(0.0, std::floor((time - samples.front().time) / dt + 1e-9)));
  lower = std::min(lower, samples.size() - 1);
  while (lower > 0 && samples[lower].time > time) --lower;
  while (lower + 1 < samples.size() && samples[lower + 1].time <= time) ++lower;
  const std::size_t upper = std::min(lower + 1, samples.size() - 1);
  const double span = samples[upper].time - samples[lower].time;
  const double w = span > 0 ? std::clamp((time - samples[lower].time) / span, 0.0, 1.0) : 0.0;
  frame.sample = lower;
  const compute::Vec6 pose = (1 - w) * samples[lower].pose + w * samples[upper].pose;
  frame.pose = compute::Pose{pose.head<3>(), pose.tail<3>()};

  const auto& energy = analysis.energy_of(strategy);
  const auto& cumulative = analysis.cumulative_energy[index_of(strategy)];
  if (energy.samples.empty()) return frame;
  const std::size_t reached = energy.samples.size();  // samples the case computed
  const std::size_t a = std::min(lower, reached - 1);
  frame.cumulative_energy = a < cumulative.size() ? cumulative[a] : 0.0;
  const auto& sa = energy.samples[a];
  frame.feasible = lower < reached && sa.feasible;
  if (!frame.feasible) {
    frame.r = sa.r;
    return frame;
  }
  const std::size_t b = upper < reached && energy.samples[upper].feasible ? upper : a;
  const auto& sb = energy.samples[b];
  const double wb = b == a ? 0.0 : w;
  frame.r = (1 - wb) * sa.r + wb * sb.r;
  frame.tension.resize(static_cast<std::size_t>(sa.tension.size()));
  for (Eigen::Index i = 0; i < sa.tension.size(); ++i)
    frame.tension[static_cast<std::size_t>(i)] = (1 - wb) * sa.tension[i] + wb * sb.tension[i];
  return frame;
}

double tension_margin(const TrajectoryAnalysis& analysis, const PlaybackFrame& frame) {
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < frame.tension.size() && i < analysis.tension_min.size(); ++i) {
    margin = std::min(
        {margin, frame.tension[i] - analysis.tension_min[i], analysis.tension_max[i] - frame.tension[i]});
  }
  return std::isfinite(margin) ? margin : 0.0;
}

}  // namespace cablecell::analysis
