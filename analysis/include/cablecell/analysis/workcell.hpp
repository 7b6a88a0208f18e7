// SPDX-License-Identifier: GPL-3.0-or-later
// A cell made ready for analysis, once, for every job the command line and the designer run: the
// cell, its folder (relative obstacle mesh paths resolve there), the cell geometry, the
// interference checker, the feasibility evaluator over the discretised performance set, and the
// options its analysis settings ask for.
#pragma once

#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/energy.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/offline.hpp"
#include "cablecell/compute/online.hpp"
#include "cablecell/model/cell.hpp"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace cablecell::analysis {

// The options of every job, one cable model and energy mode for all of them.
struct AnalysisOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  compute::EnergyMode mode = compute::EnergyMode::Absolute;
  compute::FeasibilityOptions feasibility;
  compute::BoundsOptions bounds;
  compute::OfflineOptions offline;
  double online_step = 0.005;  // Δr (m)
  int online_iterations = 3;
  bool check_interference = true;  // bounds and online keep every pose interference-free
  // The trajectory's own offline optimum in a study (a search of about 400 whole-trajectory
  // evaluations); a controller export, which plays r_min, r_opt or online, goes without it.
  bool trajectory_optimum = true;

  // The same cable model in every step.
  void set_cable_model(model::CableModel model);
  // Online reconfiguration inside [lower, upper], interference-free when `interference` is set.
  [[nodiscard]] compute::OnlineOptions online(const compute::ParameterVector& lower,
                                              const compute::ParameterVector& upper,
                                              const compute::InterferenceChecker* interference) const;
};
// The options a cell's analysis settings (/analysis) ask for.
AnalysisOptions analysis_options(const model::Cell& cell);

// Why a cell cannot be made ready: the field (JSON pointer into the cell file, "" when the
// whole cell), its value, and what() the whole sentence.
class WorkcellError : public std::runtime_error {
 public:
  WorkcellError(std::string field, std::string value, const std::string& message);
  [[nodiscard]] const std::string& field() const { return field_; }
  [[nodiscard]] const std::string& value() const { return value_; }

 private:
  std::string field_;
  std::string value_;
};

// Not copyable or movable: the evaluator refers to the geometry and the interference checker.
class Workcell {
 public:
  // Throws WorkcellError when the geometry cannot be built (cable or parameter counts) or an
  // obstacle mesh cannot be read.
  explicit Workcell(model::Cell cell, std::filesystem::path folder = {});
  Workcell(const Workcell&) = delete;
  Workcell& operator=(const Workcell&) = delete;

  [[nodiscard]] const model::Cell& cell() const { return cell_; }
  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
  [[nodiscard]] const compute::CellGeometry& geometry() const { return *geometry_; }
  [[nodiscard]] const compute::InterferenceChecker& interference() const { return *interference_; }
  [[nodiscard]] const compute::FeasibilityEvaluator& evaluator() const { return *evaluator_; }
  [[nodiscard]] const AnalysisOptions& options() const { return options_; }

 private:
  model::Cell cell_;
  std::filesystem::path folder_;
  std::unique_ptr<const compute::CellGeometry> geometry_;
  std::unique_ptr<const compute::InterferenceChecker> interference_;
  std::unique_ptr<const compute::FeasibilityEvaluator> evaluator_;
  AnalysisOptions options_;
};

}  // namespace cablecell::analysis
