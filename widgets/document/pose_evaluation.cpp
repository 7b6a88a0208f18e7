// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/document/pose_evaluation.hpp"

#include "cablecell/analysis/pose_evaluation.hpp"

#include <exception>
#include <numbers>

namespace cablecell::widgets {

PoseEvaluation evaluate_pose(const model::Cell& cell, const compute::ParameterVector& r,
                             const compute::Pose& pose) {
  PoseEvaluation out;
  analysis::TensionLimits limits = analysis::tension_limits(cell);
  out.tension_min = std::move(limits.min);
  out.tension_max = std::move(limits.max);
  try {
    const analysis::PoseEvaluation e = analysis::evaluate_pose(cell, r, pose);
    const compute::TensionDistribution& d = e.distribution;
    out.margin = d.margin;
    if (d.feasible()) {
      out.status = PoseEvaluation::Status::Feasible;
      out.tension.assign(d.tension.data(), d.tension.data() + d.tension.size());
      out.message = QStringLiteral("feasible, margin %1 N").arg(d.margin, 0, 'f', 0);
      if (e.stiffness_indices) {
        const compute::StiffnessIndices& k = *e.stiffness_indices;
        out.has_stiffness = true;
        out.stiffness_min_eigenvalue = k.min_eigenvalue;
        out.stiffness_displacement = k.displacement;
        out.stiffness_rotation = k.rotation;
        out.stiffness = k.stable
                            ? QStringLiteral("stiffness %1 N/m, %2 mm under %3 N, %4° under %5 N m")
                                  .arg(k.min_eigenvalue, 0, 'g', 3)
                                  .arg(k.displacement * 1e3, 0, 'f', 2)
                                  .arg(e.reference.force, 0, 'f', 0)
                                  .arg(k.rotation * 180.0 / std::numbers::pi, 0, 'f', 3)
                                  .arg(e.reference.moment, 0, 'f', 0)
                            : QStringLiteral("NOT stable: stiffness %1 N/m").arg(k.min_eigenvalue, 0, 'g', 3);
      }
    } else {
      out.status = PoseEvaluation::Status::Infeasible;
      out.conflict_mask = d.conflict_mask;
      QStringList names;
      for (std::size_t i = 0; i < cell.cables.size() && i < 32; ++i) {
        if (d.conflict_mask & (1u << i)) names << QString::fromStdString(cell.cables[i].id);
      }
      out.message = QStringLiteral("%1%2").arg(QString::fromLatin1(compute::to_string(d.status)),
                                               names.isEmpty() ? QString() : ": " + names.join(", "));
    }
  } catch (const std::exception& e) {
    out.status = PoseEvaluation::Status::NotComputed;
    out.message = QString::fromUtf8(e.what());
  }
  return out;
}

}  // namespace cablecell::widgets
