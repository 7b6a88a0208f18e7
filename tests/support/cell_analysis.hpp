// SPDX-License-Identifier: GPL-3.0-or-later
// The compute objects a reconfiguration analysis needs, built from one cell (tests, benchmarks).
#pragma once

#include "cablecell/compute/feasibility.hpp"
#include "cablecell/model/cell.hpp"

namespace cablecell::testing {

struct CellAnalysis {
  explicit CellAnalysis(const model::Cell& c)
      : cell(c),
        geometry(cell),
        interference(cell, geometry),
        evaluator(geometry, interference, compute::discretise(cell.performance)) {}
  CellAnalysis(const CellAnalysis&) = delete;
  CellAnalysis& operator=(const CellAnalysis&) = delete;
  model::Cell cell;
  compute::CellGeometry geometry;
  compute::InterferenceChecker interference;
  compute::FeasibilityEvaluator evaluator;
};

inline compute::ParameterVector parameters(std::initializer_list<double> values) {
  compute::ParameterVector r(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (const double v : values) r[k++] = v;
  return r;
}

// The cell's initial configuration (each parameter's `initial`).
inline compute::ParameterVector initial_r(const model::Cell& cell) {
  compute::ParameterVector r(static_cast<Eigen::Index>(cell.parameters.size()));
  for (std::size_t k = 0; k < cell.parameters.size(); ++k)
    r[static_cast<Eigen::Index>(k)] = cell.parameters[k].initial;
  return r;
}

}  // namespace cablecell::testing
