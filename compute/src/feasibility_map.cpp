// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/feasibility_map.hpp"

#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/wrench_matrix.hpp"
#include "parallel_for.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace cablecell::compute {

const char* to_string(BindingKind kind) {
  switch (kind) {
    case BindingKind::TensionLower:
      return "tension-lower";
    case BindingKind::TensionUpper:
      return "tension-upper";
    case BindingKind::RankDeficient:
      return "rank-deficient";
    case BindingKind::Interference:
      return "interference";
    case BindingKind::None:
      return "none";
  }
  return "?";
}

namespace {

// How far below the smallest margin so far (N) a case must be proven to stay before its least
// widening is skipped: far more than the solvers' disagreement (1e-9 of the limits), far less than
// any margin that matters.
constexpr double kPruneGap = 1.0;

// The cable and side nearest its limit (or most beyond it) for tensions τ: the argument of
// TensionDistribution::margin's minimum, the lower limit first and the lower index first on ties.
void nearest_limit(const CableVector& tension, const CableVector& lo, const CableVector& hi, WorstCase& w) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < tension.size(); ++i) {
    const double below = tension[i] - lo[i];
    const double above = hi[i] - tension[i];
    if (below < best) {
      best = below;
      w.cable = static_cast<int>(i);
      w.upper = false;
    }
    if (above < best) {
      best = above;
      w.cable = static_cast<int>(i);
      w.upper = true;
    }
  }
}

}  // namespace

WorstCase worst_case(const FeasibilityEvaluator& evaluator, const ParameterVector& r,
                     const MapOptions& options) {
  const CellGeometry& geometry = evaluator.geometry();
  const PerformanceCases& cases = evaluator.cases();
  WorstCase w;
  w.evaluated = true;
  const CablePoints exits = geometry.exit_points(r);
  const std::size_t motion_count = cases.motions.size();
  // The evaluator's full report, pose by pose: the same solver calls, hence the same margins.
  constexpr std::size_t kBlock = 64;
  std::array<Vec6, kBlock> wrench;
  std::array<TensionSummary, kBlock> summary;
  for (std::size_t p = 0; p < cases.poses.size(); ++p) {
    const Pose& pose = cases.poses[p];
    const CableChords chords = cable_chords(exits, geometry.anchors(), pose);
    const detail::PoseWrench required(geometry.platform(), rotation_matrix(pose.angles));
    const CableLoading loading = cable_loading(geometry, chords, options.cable_model);
    TensionSolver solver;
    if (!solver.factor(wrench_matrix(chords))) {
      w.tension_failures += motion_count;
      if (motion_count > 0 && -std::numeric_limits<double>::infinity() < w.tension_margin) {
        w.tension_margin = -std::numeric_limits<double>::infinity();
        w.tension_pose = static_cast<int>(p);
        w.tension_motion = 0;
      }
    } else if (w.tension_margin < -kPruneGap && geometry.cable_count() == 8) {
      // Past an infeasible case only a case that misses its limits by more can lower the margin:
      // one feasible with every limit widened by δ* − kPruneGap (δ* = −margin) misses them by less
      // than δ* (the yes/no test's tolerance, 1e-9 of the limits, is far inside the gap), so the
      // least widening, several times the cost of the two yes/no tests, is left out for it.
      PolygonHint hint;
      CableVector lower(loading.chord_min.size()), upper(loading.chord_max.size());
      for (std::size_t k = 0; k < motion_count; ++k) {
        const Vec6 f = required(cases.motions[k]) - loading.weight_wrench;
        if (solver.feasible(f, loading.chord_min, loading.chord_max)) continue;
        ++w.tension_failures;
        if (std::isinf(w.tension_margin)) continue;  // a rank-deficient pose: nothing is worse
        const double widening = -w.tension_margin - kPruneGap;
        lower = loading.chord_min.array() - widening;
        upper = loading.chord_max.array() + widening;
        if (solver.feasible(f, lower, upper)) continue;
        const TensionSummary s = solver.summarise(f, loading.chord_min, loading.chord_max, &hint);
        if (s.margin < w.tension_margin) {
          w.tension_margin = s.margin;
          w.tension_pose = static_cast<int>(p);
          w.tension_motion = static_cast<int>(k);
          w.conflict_mask = s.feasible() ? 0U : s.conflict_mask;
        }
      }
    } else {
      PolygonHint hint;
      for (std::size_t k0 = 0; k0 < motion_count; k0 += kBlock) {
        const std::size_t block = std::min(kBlock, motion_count - k0);
        for (std::size_t j = 0; j < block; ++j)
          wrench[j] = required(cases.motions[k0 + j]) - loading.weight_wrench;
        solver.summarise(std::span<const Vec6>(wrench.data(), block), loading.chord_min, loading.chord_max,
                         std::span<TensionSummary>(summary.data(), block), &hint);
        for (std::size_t j = 0; j < block; ++j) {
          const TensionSummary& s = summary[j];
          if (!s.feasible()) ++w.tension_failures;
          if (s.margin < w.tension_margin) {
            w.tension_margin = s.margin;
            w.tension_pose = static_cast<int>(p);
            w.tension_motion = static_cast<int>(k0 + j);
            w.conflict_mask = s.feasible() ? 0U : s.conflict_mask;
          }
        }
      }
    }
    if (options.check_interference) {
      const InterferenceResult contact = evaluator.interference().check(chords, pose, false);
      if (!contact.free()) ++w.interference_failures;
      if (contact.margin < w.clearance) {
        w.clearance = contact.margin;
        w.clearance_pose = static_cast<int>(p);
        w.closest = contact.closest;
      }
    }
  }

  if (w.interference_failures > 0) {
    w.binding = BindingKind::Interference;
  } else if (w.tension_pose < 0) {
    w.binding = BindingKind::None;
  } else if (std::isinf(w.tension_margin) && w.tension_margin < 0) {
    w.binding = BindingKind::RankDeficient;
  } else {
    w.binding = BindingKind::TensionLower;
  }
  // The worst case solved again, in full, for the tensions that name its cable.
  if (w.tension_pose >= 0 && std::isfinite(w.tension_margin)) {
    const Pose& pose = cases.poses[static_cast<std::size_t>(w.tension_pose)];
    const CableChords chords = cable_chords(exits, geometry.anchors(), pose);
    const detail::PoseWrench required(geometry.platform(), rotation_matrix(pose.angles));
    const CableLoading loading = cable_loading(geometry, chords, options.cable_model);
    TensionSolver solver;
    solver.factor(wrench_matrix(chords));
    const Vec6 f =
        required(cases.motions[static_cast<std::size_t>(w.tension_motion)]) - loading.weight_wrench;
    const TensionDistribution d = solver.solve(f, loading.chord_min, loading.chord_max);
    nearest_limit(d.tension, loading.chord_min, loading.chord_max, w);
    if (w.binding == BindingKind::TensionLower && w.upper) w.binding = BindingKind::TensionUpper;
  }
  return w;
}

double MapAxis::value(int i) const {
  if (i >= samples - 1) return upper;
  if (i <= 0) return lower;
  return lower + (upper - lower) * (static_cast<double>(i) / static_cast<double>(samples - 1));
}

ParameterVector FeasibilityMap::configuration(int i, int j) const {
  ParameterVector r = fixed;
  r[x.parameter] = x.value(i);
  r[y.parameter] = y.value(j);
  return r;
}

namespace {

void check_axis(const MapAxis& a, int parameter_count, const char* name) {
  if (a.parameter < 0 || a.parameter >= parameter_count) {
    throw std::invalid_argument(std::string("feasibility map: the ") + name + " axis names parameter " +
                                std::to_string(a.parameter) + " of " + std::to_string(parameter_count));
  }
  if (a.samples < 2) {
    throw std::invalid_argument(std::string("feasibility map: the ") + name + " axis has " +
                                std::to_string(a.samples) + " samples, at least 2 are needed");
  }
  if (!std::isfinite(a.lower) || !std::isfinite(a.upper)) {
    throw std::invalid_argument(std::string("feasibility map: the ") + name + " axis range is not finite");
  }
}

// Every worst case of `configurations` into its own slot, in parallel, stopping when asked.
std::vector<WorstCase> evaluate_all(const FeasibilityEvaluator& evaluator,
                                    const std::vector<ParameterVector>& configurations,
                                    const MapOptions& options, ProgressSink& progress,
                                    const std::stop_token& stop, bool& complete) {
  std::vector<WorstCase> out(configurations.size());
  ProgressCounter counter(progress, static_cast<long long>(configurations.size()));
  detail::parallel_for_index(configurations.size(), [&](std::size_t k) {
    if (stop.stop_requested()) return;
    out[k] = worst_case(evaluator, configurations[k], options);
    counter.add(1);
  });
  complete = std::all_of(out.begin(), out.end(), [](const WorstCase& w) { return w.evaluated; });
  return out;
}

}  // namespace

FeasibilityMap feasibility_map(const FeasibilityEvaluator& evaluator, const ParameterVector& fixed, MapAxis x,
                               MapAxis y, const MapOptions& options, ProgressSink& progress,
                               std::stop_token stop) {
  const int p = evaluator.geometry().parameter_count();
  if (fixed.size() != p) {
    throw std::invalid_argument("feasibility map: " + std::to_string(fixed.size()) + " fixed values for " +
                                std::to_string(p) + " parameters");
  }
  check_axis(x, p, "x");
  check_axis(y, p, "y");
  if (x.parameter == y.parameter)
    throw std::invalid_argument("feasibility map: both axes name one parameter");
  FeasibilityMap map;
  map.x = x;
  map.y = y;
  map.fixed = fixed;
  std::vector<ParameterVector> configurations;
  configurations.reserve(static_cast<std::size_t>(x.samples) * static_cast<std::size_t>(y.samples));
  for (int j = 0; j < y.samples; ++j)
    for (int i = 0; i < x.samples; ++i) configurations.push_back(map.configuration(i, j));
  progress.stage("feasibility map");
  map.points = evaluate_all(evaluator, configurations, options, progress, stop, map.complete);
  return map;
}

FeasibilityProfile feasibility_profile(const FeasibilityEvaluator& evaluator, const ParameterVector& from,
                                       const ParameterVector& direction, double t_lower, double t_upper,
                                       int samples, const MapOptions& options, ProgressSink& progress,
                                       std::stop_token stop) {
  const int p = evaluator.geometry().parameter_count();
  if (from.size() != p || direction.size() != p) {
    throw std::invalid_argument("feasibility profile: r and the direction need " + std::to_string(p) +
                                " values each");
  }
  const double norm = direction.norm();
  if (!std::isfinite(norm) || norm == 0 || !from.allFinite()) {
    throw std::invalid_argument("feasibility profile: the direction must be finite and not zero");
  }
  if (samples < 2 || !std::isfinite(t_lower) || !std::isfinite(t_upper) || t_lower > t_upper) {
    throw std::invalid_argument("feasibility profile: needs at least 2 samples over a finite span");
  }
  FeasibilityProfile profile;
  profile.from = from;
  profile.direction = direction / norm;
  const MapAxis span{0, t_lower, t_upper, samples};
  std::vector<ParameterVector> configurations;
  for (int k = 0; k < samples; ++k) {
    profile.t.push_back(span.value(k));
    configurations.push_back(profile.configuration(static_cast<std::size_t>(k)));
  }
  progress.stage("feasibility profile");
  profile.points = evaluate_all(evaluator, configurations, options, progress, stop, profile.complete);
  return profile;
}

std::pair<double, double> line_span_in_box(const ParameterVector& from, const ParameterVector& direction,
                                           const ParameterVector& lower, const ParameterVector& upper) {
  const double norm = direction.norm();
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < from.size(); ++k) {
    const double d = norm > 0 ? direction[k] / norm : 0.0;
    if (d == 0) {
      if (from[k] < lower[k] || from[k] > upper[k]) return {1, 0};
      continue;
    }
    const double a = (lower[k] - from[k]) / d;
    const double b = (upper[k] - from[k]) / d;
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return {1, 0};
  return {lo, hi};
}

}  // namespace cablecell::compute
