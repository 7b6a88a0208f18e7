// SPDX-License-Identifier: GPL-3.0-or-later
// Maps of the feasible region in the reconfiguration parameters r: for every configuration of a
// grid over two parameters (the others fixed), or of a line through r-space, the worst case over
// the whole discretised performance set and the constraint that sets it (docs/method.md,
// "Maps of the feasible region").
#pragma once

#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/progress.hpp"

#include <cstdint>
#include <limits>
#include <stop_token>
#include <utility>
#include <vector>

namespace cablecell::compute {

// What decides a configuration's feasibility.
enum class BindingKind : std::uint8_t {
  TensionLower,   // a cable's lower limit (τ_min at the platform end) at the worst case
  TensionUpper,   // a cable's upper limit (τ_max at the winch end)
  RankDeficient,  // W has rank < 6 at a pose: no tension balances an arbitrary wrench
  Interference,   // a pose interferes (a pair of cables, a cable and the platform or an obstacle, ...)
  None            // not evaluated (stopped), or an empty performance set
};
const char* to_string(BindingKind kind);

// One configuration's worst case over every pose and motion of the performance set.
struct WorstCase {
  // Smallest TensionSummary::margin over every case (N): the smallest distance of the tensions to
  // their limits, negative by how far the least-violating tensions miss them; -infinity when W is
  // rank deficient at some pose. FeasibilityReport::tension_margin, bit for bit, but for that case:
  // the report lists a rank-deficient pose's cases as failures and leaves them out of its margin.
  double tension_margin = std::numeric_limits<double>::infinity();
  int tension_pose = -1;            // the first case (pose-major order) with that margin
  int tension_motion = -1;          // its motion (0 for a rank-deficient pose)
  int cable = -1;                   // the cable nearest its limit there (most beyond it when infeasible)
  bool upper = false;               // that limit is the upper one
  std::uint32_t conflict_mask = 0;  // infeasible worst case: the cables whose limits must widen
  // Smallest clearance over every pose and pair (m), FeasibilityReport::interference_margin;
  // +infinity without the interference check.
  double clearance = std::numeric_limits<double>::infinity();
  int clearance_pose = -1;                // the first pose with that clearance
  Contact closest;                        // the pair there (InterferenceResult::closest)
  std::size_t tension_failures = 0;       // cases without feasible tensions
  std::size_t interference_failures = 0;  // poses that interfere
  BindingKind binding = BindingKind::None;
  bool evaluated = false;
  // FeasibilityReport::feasible() at this configuration.
  [[nodiscard]] bool feasible() const {
    return evaluated && tension_failures == 0 && interference_failures == 0;
  }
};

struct MapOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  bool check_interference = true;
};

// The worst case at one configuration; one thread (maps run their points in parallel).
// Binding: Interference when any pose interferes (no tension distribution repairs a collision),
// otherwise RankDeficient or the tension limit at the worst case.
WorstCase worst_case(const FeasibilityEvaluator& evaluator, const ParameterVector& r,
                     const MapOptions& options);

// `samples` evenly spaced values from lower to upper, both ends exact.
struct MapAxis {
  int parameter = 0;  // index into r
  double lower = 0;
  double upper = 0;
  int samples = 2;
  [[nodiscard]] double value(int i) const;
};

// Point (i, j) is x.value(i), y.value(j) with the other parameters at `fixed`; row-major in y:
// points[j * x.samples + i].
struct FeasibilityMap {
  MapAxis x, y;
  ParameterVector fixed;
  std::vector<WorstCase> points;
  bool complete = true;  // false when stopped: the points not reached have evaluated = false
  [[nodiscard]] const WorstCase& at(int i, int j) const {
    return points[static_cast<std::size_t>(j) * static_cast<std::size_t>(x.samples) +
                  static_cast<std::size_t>(i)];
  }
  [[nodiscard]] ParameterVector configuration(int i, int j) const;
};

// Every point in parallel, each on one thread, so the map is the same for any thread count.
// std::invalid_argument when an axis names no parameter of the cell, both axes the same one, an
// axis has fewer than 2 samples or a non-finite end, or `fixed` has the wrong size.
FeasibilityMap feasibility_map(const FeasibilityEvaluator& evaluator, const ParameterVector& fixed, MapAxis x,
                               MapAxis y, const MapOptions& options, ProgressSink& progress,
                               std::stop_token stop = {});

// r(t) = from + t d̂ (d̂ = direction / |direction|, so t is in metres of r-space) at `samples`
// evenly spaced t from t_lower to t_upper.
struct FeasibilityProfile {
  ParameterVector from;
  ParameterVector direction;  // unit length
  std::vector<double> t;
  std::vector<WorstCase> points;
  bool complete = true;
  [[nodiscard]] ParameterVector configuration(std::size_t k) const { return from + t[k] * direction; }
};

// std::invalid_argument when the sizes differ from the cell's parameter count, the direction is
// zero or not finite, t_lower > t_upper, or samples < 2.
FeasibilityProfile feasibility_profile(const FeasibilityEvaluator& evaluator, const ParameterVector& from,
                                       const ParameterVector& direction, double t_lower, double t_upper,
                                       int samples, const MapOptions& options, ProgressSink& progress,
                                       std::stop_token stop = {});

// The t for which from + t d̂ lies in [lower, upper] (every parameter), d̂ the unit direction;
// nullopt-like {1, 0} (lower > upper) when the line misses the box.
std::pair<double, double> line_span_in_box(const ParameterVector& from, const ParameterVector& direction,
                                           const ParameterVector& lower, const ParameterVector& upper);

}  // namespace cablecell::compute
