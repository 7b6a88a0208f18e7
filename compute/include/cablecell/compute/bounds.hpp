// SPDX-License-Identifier: GPL-3.0-or-later
// Bounds on the reconfiguration parameters (paper eq. 8 and section VI): the box
// B_r = [r_min, r_max] inside which every configuration is feasible over the performance set.
#pragma once

#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/progress.hpp"

#include <cstdint>
#include <stop_token>
#include <string>
#include <vector>

namespace cablecell::compute {

enum class BoundsStatus {
  Certified,        // every corner and every sampled interior point is feasible
  NoFeasiblePoint,  // no feasible configuration was found at all
  Cancelled
};
const char* to_string(BoundsStatus status);

struct BoundsOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  double step = 0.1;         // dr: the stride of the search (m)
  double tolerance = 0.001;  // bisection tolerance on each bound (m)
  bool use_coupling = true;  // the paper's heuristic: move coupled parameters together
  int certification_samples = 64;
  std::uint64_t seed = 2014;  // for the certification samples
};

struct BoundsResult {
  BoundsStatus status = BoundsStatus::NoFeasiblePoint;
  ParameterVector lower;  // r_min
  ParameterVector upper;  // r_max
  ParameterVector start;  // the feasible configuration the search grew from
  // The extreme feasible configurations the search reached (paper eq. 8) before certification;
  // the certified box [lower, upper] lies between them.
  ParameterVector search_lower, search_upper;
  bool shrunk = false;  // certification found failing points and shrank the box
  int evaluations = 0;  // full feasibility checks
  int certification_points = 0;
  double seconds_upper = 0;  // time to find r_max
  double seconds_total = 0;
  std::vector<std::string> notes;  // what the search did, in words
  [[nodiscard]] bool certified() const { return status == BoundsStatus::Certified; }
};

BoundsResult find_bounds(const FeasibilityEvaluator& evaluator, const BoundsOptions& options,
                         ProgressSink& progress, std::stop_token stop = {});

}  // namespace cablecell::compute
