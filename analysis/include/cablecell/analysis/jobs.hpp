// The jobs a user runs on a workcell, the same for the command line and the designer. Each
// reports progress to a sink, stops when its stop token asks and returns its result by value.
#pragma once

#include "cablecell/analysis/workcell.hpp"
#include "cablecell/compute/bounds.hpp"
#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/offline.hpp"
#include "cablecell/compute/progress.hpp"

#include <stop_token>

namespace cablecell::analysis {

// One configuration over the whole discretised performance set (paper IV.C.1).
compute::FeasibilityReport check_performance_set(const Workcell& workcell, const compute::ParameterVector& r,
                                                 const compute::FeasibilityOptions& options,
                                                 compute::ProgressSink& progress, std::stop_token stop = {});

// The box B_r = [r_min, r_max] (paper eq. 8).
compute::BoundsResult find_bounds(const Workcell& workcell, const compute::BoundsOptions& options,
                                  compute::ProgressSink& progress, std::stop_token stop = {});

// The bounds, then the offline optimum r_opt in them over the boundary poses (paper eq. 11-12).
struct OfflineStudy {
  compute::BoundsResult bounds;
  compute::OfflineResult offline;  // message says why not when the bounds are not certified
};
OfflineStudy find_offline_optimum(const Workcell& workcell, const AnalysisOptions& options,
                                  compute::ProgressSink& progress, std::stop_token stop = {});

}  // namespace cablecell::analysis
