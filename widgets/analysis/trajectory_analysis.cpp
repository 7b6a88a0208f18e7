#include "widgets/analysis/trajectory_analysis.hpp"

#include "widgets/document/cell_document.hpp"

#include "cablecell/compute/offline.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cablecell::widgets {

std::shared_ptr<const TrajectoryAnalysis> stored_trajectory_analysis(const CellDocument& document) {
  const std::any* stored = document.result(QString::fromLatin1(kTrajectoryAnalysisKey));
  const auto* held = stored ? std::any_cast<std::shared_ptr<const TrajectoryAnalysis>>(stored) : nullptr;
  return held ? *held : nullptr;
}

namespace {

std::size_t index_of(PlaybackMode mode) { return static_cast<std::size_t>(mode); }

}  // namespace

QString to_display_string(PlaybackMode mode) {
  switch (mode) {
    case PlaybackMode::RMin:
      return QCoreApplication::translate("PlaybackMode", "fixed at r_min");
    case PlaybackMode::ROpt:
      return QCoreApplication::translate("PlaybackMode", "fixed at r_opt");
    case PlaybackMode::Online:
      return QCoreApplication::translate("PlaybackMode", "online reconfiguration");
  }
  return {};
}

const compute::TrajectoryEnergy& TrajectoryAnalysis::energyOf(PlaybackMode mode) const {
  switch (mode) {
    case PlaybackMode::RMin:
      return report.at_r_min;
    case PlaybackMode::ROpt:
      return report.at_r_opt;
    case PlaybackMode::Online:
      break;
  }
  return report.online.energy;
}

double TrajectoryAnalysis::sampleTime() const {
  const auto& samples = report.trajectory.samples;
  return samples.size() >= 2 ? samples[1].time - samples[0].time : compute::PaperNumbers::sample_time;
}

std::shared_ptr<const TrajectoryAnalysis> analyse_trajectory(const model::Cell& cell,
                                                             const std::filesystem::path& base_dir,
                                                             const std::string& trajectory_id,
                                                             compute::ProgressSink& progress,
                                                             std::stop_token stop) {
  auto analysis = std::make_shared<TrajectoryAnalysis>();
  analysis->report =
      compute::run_report(cell, base_dir, trajectory_id, compute::report_options(cell), progress, stop);
  for (const auto& cable : cell.cables) {
    const model::CableType* type = cell.find_cable_type(cable.type);
    analysis->tension_min.push_back(type ? type->tension_min : 0.0);
    analysis->tension_max.push_back(type ? type->tension_max : 0.0);
  }
  for (const PlaybackMode mode : kPlaybackModes) {
    auto& sums = analysis->cumulative_energy[index_of(mode)];
    double total = 0;
    for (const auto& sample : analysis->energyOf(mode).samples) {
      total += sample.feasible ? sample.energy : 0.0;
      sums.push_back(total);
    }
  }
  const auto& report = analysis->report;
  if (report.offline.ok && !stop.stop_requested()) {
    progress.stage("sum of tensions at the boundary poses");
    const compute::CellGeometry geometry(cell);
    const auto& poses = report.offline.poses;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (stop.stop_requested()) break;
      analysis->boundary_sum_r_min.push_back(
          compute::sum_of_tensions(geometry, report.bounds.lower, poses[k], report.options.cable_model));
      analysis->boundary_sum_r_opt.push_back(
          compute::sum_of_tensions(geometry, report.offline.r_opt, poses[k], report.options.cable_model));
      progress.progress(static_cast<double>(k + 1) / static_cast<double>(poses.size()));
    }
  }
  return analysis;
}

PlaybackFrame frame_at(const TrajectoryAnalysis& analysis, PlaybackMode mode, double time) {
  PlaybackFrame frame;
  const auto& samples = analysis.report.trajectory.samples;
  if (samples.empty()) return frame;
  time = std::clamp(time, samples.front().time, samples.back().time);
  frame.time = time;
  // Samples are every sample_time except the last, placed exactly at the end.
  const double dt = analysis.sampleTime();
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

  const auto& energy = analysis.energyOf(mode);
  const auto& cumulative = analysis.cumulative_energy[index_of(mode)];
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

PoseEvaluation evaluation_of(const TrajectoryAnalysis& analysis, PlaybackMode mode,
                             const PlaybackFrame& frame) {
  PoseEvaluation out;
  out.tension_min = analysis.tension_min;
  out.tension_max = analysis.tension_max;
  const QString when = QStringLiteral("t = %1 s, %2").arg(frame.time, 0, 'f', 2).arg(to_display_string(mode));
  if (!frame.feasible) {
    out.status = PoseEvaluation::Status::Infeasible;
    const auto& energy = analysis.energyOf(mode);
    out.message = QStringLiteral("%1: %2").arg(when, QString::fromStdString(energy.message));
    return out;
  }
  out.status = PoseEvaluation::Status::Feasible;
  out.tension = frame.tension;
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < out.tension.size() && i < out.tension_min.size(); ++i)
    margin = std::min({margin, out.tension[i] - out.tension_min[i], out.tension_max[i] - out.tension[i]});
  out.margin = std::isfinite(margin) ? margin : 0.0;
  out.message = when;
  return out;
}

}  // namespace cablecell::widgets
