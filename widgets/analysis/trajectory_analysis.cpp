// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/analysis/trajectory_analysis.hpp"

#include "widgets/document/cell_document.hpp"

#include <QCoreApplication>

namespace cablecell::widgets {

std::shared_ptr<const TrajectoryAnalysis> stored_trajectory_analysis(const CellDocument& document) {
  const auto& kept = document.results().trajectory;
  return kept ? kept->value : nullptr;
}

QString to_display_string(Strategy strategy) {
  switch (strategy) {
    case Strategy::FixedAtRMin:
      return QCoreApplication::translate("Strategy", "fixed at r_min");
    case Strategy::FixedAtROpt:
      return QCoreApplication::translate("Strategy", "fixed at r_opt");
    case Strategy::Online:
      return QCoreApplication::translate("Strategy", "online reconfiguration");
  }
  return {};
}

PoseEvaluation evaluation_of(const TrajectoryAnalysis& analysis, Strategy strategy,
                             const PlaybackFrame& frame) {
  PoseEvaluation out;
  out.tension_min = analysis.tension_min;
  out.tension_max = analysis.tension_max;
  const QString when =
      QStringLiteral("t = %1 s, %2").arg(frame.time, 0, 'f', 2).arg(to_display_string(strategy));
  if (!frame.feasible) {
    out.status = PoseEvaluation::Status::Infeasible;
    out.message =
        QStringLiteral("%1: %2").arg(when, QString::fromStdString(analysis.energy_of(strategy).message));
    return out;
  }
  out.status = PoseEvaluation::Status::Feasible;
  out.tension = frame.tension;
  out.margin = analysis::tension_margin(analysis, frame);
  out.message = when;
  return out;
}

}  // namespace cablecell::widgets
