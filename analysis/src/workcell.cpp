// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/analysis/workcell.hpp"

#include "cablecell/compute/performance_set.hpp"

#include <utility>
#include <variant>

namespace cablecell::analysis {
namespace {

// The mesh a message from the interference checker names, as its field in the cell file.
std::pair<std::string, std::string> mesh_field(const model::Cell& cell, const std::string& message) {
  auto names = [&message](const model::MeshShape& mesh) {
    return message.find("'" + mesh.path + "'") != std::string::npos;
  };
  if (const auto* mesh = std::get_if<model::MeshShape>(&cell.platform.shape); mesh != nullptr && names(*mesh))
    return {"/platform/shape/path", mesh->path};
  const auto& obstacles = cell.building.obstacles;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const auto* mesh = std::get_if<model::MeshShape>(&obstacles[k].shape);
    if (mesh != nullptr && names(*mesh))
      return {"/building/obstacles/" + std::to_string(k) + "/shape/path", mesh->path};
  }
  return {};
}

}  // namespace

void AnalysisOptions::set_cable_model(model::CableModel model) {
  cable_model = model;
  feasibility.cable_model = model;
  bounds.cable_model = model;
  offline.cable_model = model;
}

compute::OnlineOptions AnalysisOptions::online(const compute::ParameterVector& lower,
                                               const compute::ParameterVector& upper,
                                               const compute::InterferenceChecker* interference) const {
  compute::OnlineOptions o;
  o.cable_model = cable_model;
  o.mode = mode;
  o.step = online_step;
  o.iterations = online_iterations;
  o.lower = lower;
  o.upper = upper;
  o.interference = check_interference ? interference : nullptr;
  return o;
}

AnalysisOptions analysis_options(const model::Cell& cell) {
  const auto& a = cell.analysis;
  AnalysisOptions o;
  o.set_cable_model(a.cable_model);
  o.mode = a.energy_mode;
  o.bounds.step = a.bound_step;
  o.bounds.tolerance = a.bound_tolerance;
  o.bounds.certification_samples = a.certification_samples;
  o.offline.max_evaluations = a.offline_max_evaluations;
  o.offline.criterion = a.offline_criterion;
  o.online_step = a.online_step;
  o.online_iterations = a.online_iterations;
  return o;
}

WorkcellError::WorkcellError(std::string field, std::string value, const std::string& message)
    : std::runtime_error(message), field_(std::move(field)), value_(std::move(value)) {}

Workcell::Workcell(model::Cell cell, std::filesystem::path folder)
    : cell_(std::move(cell)), folder_(std::move(folder)), options_(analysis_options(cell_)) {
  try {
    geometry_ = std::make_unique<const compute::CellGeometry>(cell_);
  } catch (const std::exception& e) {
    const std::size_t cables = cell_.cables.size();
    const std::size_t parameters = cell_.parameters.size();
    if (cables < 1 || cables > static_cast<std::size_t>(compute::kMaxCables))
      throw WorkcellError("/cables", std::to_string(cables) + " cables", e.what());
    if (parameters > static_cast<std::size_t>(compute::kMaxParameters))
      throw WorkcellError("/parameters", std::to_string(parameters) + " parameters", e.what());
    throw WorkcellError("", "", e.what());
  }
  try {
    interference_ = std::make_unique<const compute::InterferenceChecker>(cell_, *geometry_, folder_);
  } catch (const std::exception& e) {
    auto [field, value] = mesh_field(cell_, e.what());
    throw WorkcellError(std::move(field), std::move(value), e.what());
  }
  evaluator_ = std::make_unique<const compute::FeasibilityEvaluator>(*geometry_, *interference_,
                                                                     compute::discretise(cell_.performance));
}

}  // namespace cablecell::analysis
