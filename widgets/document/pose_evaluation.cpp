#include "widgets/document/pose_evaluation.hpp"

#include "cablecell/compute/feasibility.hpp"

#include <exception>

namespace cablecell::widgets {

PoseEvaluation evaluate_pose(const model::Cell& cell, const compute::ParameterVector& r,
                             const compute::Pose& pose) {
  PoseEvaluation out;
  for (const auto& cable : cell.cables) {
    const model::CableType* type = cell.find_cable_type(cable.type);
    out.tension_min.push_back(type ? type->tension_min : 0.0);
    out.tension_max.push_back(type ? type->tension_max : 0.0);
  }
  try {
    const compute::CellGeometry geometry(cell);
    if (r.size() != geometry.parameter_count()) {
      out.message = QStringLiteral("%1 parameter values for %2 parameters")
                        .arg(r.size())
                        .arg(geometry.parameter_count());
      return out;
    }
    compute::Motion motion;
    motion.angular_velocity = cell.performance.angular_velocity;
    motion.external_wrench = cell.performance.external_wrench;
    const compute::PoseTensions solved =
        compute::solve_pose(geometry, r, pose, motion, cell.analysis.cable_model);
    const compute::TensionDistribution& d = solved.distribution;
    out.margin = d.margin;
    if (d.feasible()) {
      out.status = PoseEvaluation::Status::Feasible;
      out.tension.assign(d.tension.data(), d.tension.data() + d.tension.size());
      out.message = QStringLiteral("feasible, margin %1 N").arg(d.margin, 0, 'f', 0);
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
