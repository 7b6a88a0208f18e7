// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/trajectory_optimum.hpp"

#include "cablecell/compute/feasibility.hpp"
#include "nlopt_result.hpp"
#include "parallel_for.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace cablecell::compute {

const char* to_string(TrajectoryCriterion criterion) {
  switch (criterion) {
    case TrajectoryCriterion::Energy:
      return "energy";
    case TrajectoryCriterion::SumOfTensions:
      return "tensions";
  }
  return "unknown";
}

bool trajectory_criterion_from_string(std::string_view name, TrajectoryCriterion& criterion) {
  if (name == "energy") {
    criterion = TrajectoryCriterion::Energy;
    return true;
  }
  if (name == "tensions") {
    criterion = TrajectoryCriterion::SumOfTensions;
    return true;
  }
  return false;
}

namespace {

// A rank-deficient wrench matrix has no margin (-infinity); the constraint needs a finite value,
// and one far beyond any cable's limits keeps the optimisers away without poisoning them.
constexpr double kRankDeficientMargin = -1e9;

}  // namespace

TrajectoryCriterionValue trajectory_criterion(const CellGeometry& geometry,
                                              const SampledTrajectory& trajectory, const ParameterVector& r,
                                              model::CableModel cable_model, TrajectoryCriterion criterion,
                                              EnergyMode mode) {
  TrajectoryCriterionValue out;
  out.margin = std::numeric_limits<double>::infinity();
  CableVector previous;
  // The sums run in energy_at_fixed_configuration's order, so a feasible r gives its total to the bit.
  for (std::size_t s = 0; s < trajectory.samples.size(); ++s) {
    const auto& sample = trajectory.samples[s];
    const PoseTensions solved =
        solve_pose(geometry, r, sample.platform_pose(), sample_motion(sample), cable_model);
    const TensionDistribution& d = solved.distribution;
    out.margin = std::min(out.margin, std::isfinite(d.margin) ? d.margin : kRankDeficientMargin);
    if (!d.feasible() && out.first_infeasible < 0) out.first_infeasible = static_cast<int>(s);
    // Past an infeasible sample the least-violating tensions stand in, so that the criterion stays
    // continuous for the optimisers; such an r is never the answer.
    if (criterion == TrajectoryCriterion::Energy) {
      if (s > 0) {
        const CableVector change = solved.chords.lengths - previous;
        out.value += sample_energy(d.tension, change, mode);
      }
      previous = solved.chords.lengths;
    } else {
      out.value += d.tension.sum();
    }
  }
  if (trajectory.samples.empty()) out.margin = 0;
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

std::vector<double> to_std(const ParameterVector& v) { return {v.data(), v.data() + v.size()}; }

std::string format_r(const ParameterVector& r) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(4);
  s << '(';
  for (Eigen::Index k = 0; k < r.size(); ++k) s << (k ? ", " : "") << r[k];
  s << ") m";
  return s.str();
}

// One evaluated configuration.
struct Point {
  ParameterVector r;
  TrajectoryCriterionValue value;
};

// The first sample at which r interferes (-1 when none), with its contact, and the least
// clearance over the samples. In parallel over samples; the first in time order is reported.
struct SampleInterference {
  int sample = -1;
  Contact contact;
  double margin = std::numeric_limits<double>::infinity();
};
SampleInterference interference_along(const CellGeometry& geometry, const SampledTrajectory& trajectory,
                                      const ParameterVector& r, const InterferenceChecker& checker,
                                      std::stop_token stop) {
  const std::size_t n = trajectory.samples.size();
  std::vector<double> margins(n, std::numeric_limits<double>::infinity());
  std::vector<std::optional<Contact>> contacts(n);
  detail::parallel_for_index(n, [&](std::size_t s) {
    if (stop.stop_requested()) return;
    const Pose pose = trajectory.samples[s].platform_pose();
    const InterferenceResult result = checker.check(cable_chords(geometry, r, pose), pose);
    margins[s] = result.margin;
    if (!result.free()) contacts[s] = result.contacts.front();
  });
  SampleInterference out;
  for (std::size_t s = 0; s < n; ++s) {
    out.margin = std::min(out.margin, margins[s]);
    if (out.sample < 0 && contacts[s]) {
      out.sample = static_cast<int>(s);
      out.contact = *contacts[s];
    }
  }
  return out;
}

std::string contact_text(const CellGeometry& geometry, const Contact& c) {
  const auto cable = [&](int i) {
    const auto& ids = geometry.cable_ids();
    return i >= 0 && static_cast<std::size_t>(i) < ids.size() ? "cable " + ids[static_cast<std::size_t>(i)]
                                                              : std::string("cable ?");
  };
  std::ostringstream text;
  switch (c.kind) {
    case ContactKind::CableCable:
      text << cable(c.first) << " and " << cable(c.second);
      break;
    case ContactKind::CablePlatform:
      text << cable(c.first) << " and the platform";
      break;
    case ContactKind::CableObstacle:
      text << cable(c.first) << " and obstacle " << c.second;
      break;
    case ContactKind::PlatformObstacle:
      text << "the platform and obstacle " << c.second;
      break;
    case ContactKind::PlatformOutside:
      text << "the platform and the building's walls";
      break;
  }
  text << " (clearance " << c.clearance << " m)";
  return text.str();
}

// Every sample feasible with at least the required margin.
bool acceptable(const TrajectoryCriterionValue& v, double margin) {
  return v.feasible() && v.margin >= margin;
}

// The better of two points: any acceptable one before the others; among acceptable ones the
// lower criterion, among the others the larger margin (the nearer to acceptable).
bool better(const TrajectoryCriterionValue& a, const TrajectoryCriterionValue& b, double margin) {
  const bool ok_a = acceptable(a, margin), ok_b = acceptable(b, margin);
  if (ok_a != ok_b) return ok_a;
  return ok_a ? a.value < b.value : a.margin > b.margin;
}

class Problem {
 public:
  Problem(const CellGeometry& geometry, const SampledTrajectory& trajectory,
          const TrajectoryOptimumOptions& o, std::atomic<int>& evaluations)
      : geometry_(geometry), trajectory_(trajectory), options_(o), evaluations_(evaluations) {}
  [[nodiscard]] TrajectoryCriterionValue operator()(const ParameterVector& r) const {
    evaluations_.fetch_add(1, std::memory_order_relaxed);
    return trajectory_criterion(geometry_, trajectory_, r, options_.cable_model, options_.criterion,
                                options_.mode);
  }
  [[nodiscard]] double margin() const { return options_.tension_margin; }

 private:
  const CellGeometry& geometry_;
  const SampledTrajectory& trajectory_;
  const TrajectoryOptimumOptions& options_;
  std::atomic<int>& evaluations_;
};

// One NLopt run in the box with the feasibility constraint g(r) = m - min_s margin_s <= 0. It keeps
// the best point it evaluated (finite-difference points included), whatever NLopt's ending.
// Gradients are central differences that never leave the box; the objective and the constraint
// share each evaluation, since NLopt asks for both at the same x.
class ConstrainedRun {
 public:
  ConstrainedRun(const Problem& problem, const ParameterVector& lower, const ParameterVector& upper,
                 std::stop_token stop)
      : problem_(problem), lower_(lower), upper_(upper), stop_(std::move(stop)) {}

  struct Outcome {
    Point best;
    std::string status;
  };

  Outcome run(nlopt::algorithm algorithm, const ParameterVector& start, int max_evaluations) {
    const auto n = static_cast<unsigned>(start.size());
    const TrajectoryCriterionValue at_start = evaluate(start);
    // Objective and constraint scaled to order one at the start, for the stopping tolerances.
    value_scale_ = std::max(std::abs(at_start.value), 1e-12);
    margin_scale_ = std::max(std::abs(at_start.margin), 1.0);
    nlopt::opt opt(algorithm, n);
    opt.set_lower_bounds(to_std(lower_));
    opt.set_upper_bounds(to_std(upper_));
    opt.set_maxeval(max_evaluations);
    opt.set_xtol_abs(1e-6);
    opt.set_ftol_rel(1e-10);
    if (algorithm == nlopt::LN_COBYLA) {
      std::vector<double> step(n);
      for (unsigned k = 0; k < n; ++k) step[k] = std::max(1e-4, 0.25 * (upper_[k] - lower_[k]));
      opt.set_initial_step(step);
    }
    opt_ = &opt;
    opt.set_min_objective(&ConstrainedRun::objective, this);
    opt.add_inequality_constraint(&ConstrainedRun::constraint, this, 0.0);
    std::vector<double> x = to_std(start);
    double value = 0;
    Outcome out;
    try {
      out.status = nlopt_result_name(opt.optimize(x, value));
    } catch (const nlopt::roundoff_limited&) {
      out.status = "roundoff-limited";
    } catch (const nlopt::forced_stop&) {
      out.status = "stopped";
    } catch (const std::exception& e) {
      out.status = std::string("failed: ") + e.what();
    }
    opt_ = nullptr;
    out.best = best_;
    return out;
  }

 private:
  TrajectoryCriterionValue evaluate(const ParameterVector& r) {
    const TrajectoryCriterionValue v = problem_(r);
    if (!have_best_ || better(v, best_.value, problem_.margin())) {
      best_ = {r, v};
      have_best_ = true;
    }
    return v;
  }

  // Evaluates x (and the gradients when asked) unless the last call did.
  void update(unsigned n, const double* x, bool need_gradient) {
    ParameterVector r = Eigen::Map<const Eigen::VectorXd>(x, n);
    const bool same = cached_ && r == cached_r_;
    if (!same) {
      if (stop_.stop_requested() && opt_ != nullptr) opt_->force_stop();
      cached_value_ = evaluate(r);
      cached_r_ = r;
      cached_ = true;
      has_gradient_ = false;
    }
    if (need_gradient && !has_gradient_) {
      value_gradient_.resize(n);
      margin_gradient_.resize(n);
      for (unsigned k = 0; k < n; ++k) {
        const double h = 1e-6 * std::max(1.0, std::abs(r[k]));
        const double hi = std::min(r[k] + h, upper_[k]);
        const double lo = std::max(r[k] - h, lower_[k]);
        if (hi - lo <= 0) {
          value_gradient_[k] = margin_gradient_[k] = 0;
          continue;
        }
        ParameterVector a = r, b = r;
        a[k] = hi;
        b[k] = lo;
        const TrajectoryCriterionValue fa = evaluate(a), fb = evaluate(b);
        value_gradient_[k] = (fa.value - fb.value) / (hi - lo);
        margin_gradient_[k] = (fa.margin - fb.margin) / (hi - lo);
      }
      has_gradient_ = true;
    }
  }

  static double objective(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<ConstrainedRun*>(data);
    self->update(n, x, grad != nullptr);
    if (grad != nullptr) {
      for (unsigned k = 0; k < n; ++k) grad[k] = self->value_gradient_[k] / self->value_scale_;
    }
    return self->cached_value_.value / self->value_scale_;
  }

  static double constraint(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<ConstrainedRun*>(data);
    self->update(n, x, grad != nullptr);
    if (grad != nullptr) {
      for (unsigned k = 0; k < n; ++k) grad[k] = -self->margin_gradient_[k] / self->margin_scale_;
    }
    return (self->problem_.margin() - self->cached_value_.margin) / self->margin_scale_;
  }

  const Problem& problem_;
  const ParameterVector& lower_;
  const ParameterVector& upper_;
  std::stop_token stop_;
  nlopt::opt* opt_ = nullptr;
  Point best_;
  bool have_best_ = false;
  double value_scale_ = 1, margin_scale_ = 1;
  bool cached_ = false, has_gradient_ = false;
  ParameterVector cached_r_;
  TrajectoryCriterionValue cached_value_;
  std::vector<double> value_gradient_, margin_gradient_;
};

void check_inputs(const CellGeometry& geometry, const SampledTrajectory& trajectory,
                  const ParameterVector& lower, const ParameterVector& upper,
                  const TrajectoryOptimumOptions& o) {
  const int p = geometry.parameter_count();
  if (p == 0)
    throw std::invalid_argument(
        "the cell has no reconfiguration parameters (/parameters is empty): nothing to optimise");
  if (lower.size() != p || upper.size() != p) {
    throw std::invalid_argument("the box has " + std::to_string(lower.size()) + " lower and " +
                                std::to_string(upper.size()) + " upper bounds for the cell's " +
                                std::to_string(p) + " parameters");
  }
  const auto& ids = geometry.parameter_ids();
  for (int k = 0; k < p; ++k) {
    const std::string name = "parameter " + ids[static_cast<std::size_t>(k)];
    if (!std::isfinite(lower[k]) || !std::isfinite(upper[k])) {
      throw std::invalid_argument("the box is not finite: " + name + " has r_min = " +
                                  std::to_string(lower[k]) + ", r_max = " + std::to_string(upper[k]));
    }
    if (lower[k] > upper[k]) {
      throw std::invalid_argument("the box is empty: " + name + " has r_min = " + std::to_string(lower[k]) +
                                  " m > r_max = " + std::to_string(upper[k]) + " m");
    }
  }
  if (trajectory.samples.empty()) throw std::invalid_argument("the trajectory has no samples");
  if (o.grid_points < 2)
    throw std::invalid_argument("grid_points = " + std::to_string(o.grid_points) +
                                ": at least 2 per parameter");
  if (o.max_grid_size < 1)
    throw std::invalid_argument("max_grid_size = " + std::to_string(o.max_grid_size) + ": at least 1");
  if (o.starts < 0) throw std::invalid_argument("starts = " + std::to_string(o.starts) + ": at least 0");
  if (!(o.tension_margin >= 0) || !std::isfinite(o.tension_margin))
    throw std::invalid_argument("tension_margin = " + std::to_string(o.tension_margin) + " N: at least 0");
  if (o.max_evaluations < 1)
    throw std::invalid_argument("max_evaluations = " + std::to_string(o.max_evaluations) + ": at least 1");
  for (std::size_t i = 0; i < o.seeds.size(); ++i) {
    if (o.seeds[i].size() != p || !o.seeds[i].allFinite()) {
      throw std::invalid_argument("seeds[" + std::to_string(i) + "] is not a finite configuration of " +
                                  std::to_string(p) + " parameters");
    }
  }
}

// The grid's points per parameter: as many as asked while the grid stays within max_grid_size
// (at least 2), one for a parameter the box fixes.
std::vector<int> grid_counts(const ParameterVector& lower, const ParameterVector& upper, int points,
                             int max_size) {
  const auto p = static_cast<std::size_t>(lower.size());
  std::vector<int> counts(p);
  int free = 0;
  for (std::size_t k = 0; k < p; ++k)
    free += upper[static_cast<Eigen::Index>(k)] > lower[static_cast<Eigen::Index>(k)];
  int g = points;
  while (g > 2 && std::pow(static_cast<double>(g), free) > static_cast<double>(max_size)) --g;
  for (std::size_t k = 0; k < p; ++k)
    counts[k] = upper[static_cast<Eigen::Index>(k)] > lower[static_cast<Eigen::Index>(k)] ? g : 1;
  return counts;
}

ParameterVector grid_point(const ParameterVector& lower, const ParameterVector& upper,
                           const std::vector<int>& counts, std::size_t index) {
  ParameterVector r = lower;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const auto ki = static_cast<Eigen::Index>(k);
    const auto n = static_cast<std::size_t>(counts[k]);
    const std::size_t i = index % n;
    index /= n;
    // The last point is r_max itself, not lower + (n-1)·step with its rounding.
    if (n > 1)
      r[ki] = i + 1 == n
                  ? upper[ki]
                  : lower[ki] + (upper[ki] - lower[ki]) * static_cast<double>(i) / static_cast<double>(n - 1);
  }
  return r;
}

}  // namespace

TrajectoryOptimum optimise_for_trajectory(const CellGeometry& geometry, const SampledTrajectory& trajectory,
                                          const ParameterVector& lower, const ParameterVector& upper,
                                          const TrajectoryOptimumOptions& options, ProgressSink& progress,
                                          std::stop_token stop) {
  check_inputs(geometry, trajectory, lower, upper, options);
  const auto t0 = Clock::now();
  TrajectoryOptimum result;
  result.criterion = options.criterion;
  result.mode = options.mode;
  result.lower = lower;
  result.upper = upper;
  std::atomic<int> evaluations{0};
  const Problem problem(geometry, trajectory, options, evaluations);
  auto finish = [&](TrajectoryOptimum& r) -> TrajectoryOptimum& {
    r.evaluations = evaluations.load();
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };
  auto cancelled = [&]() -> TrajectoryOptimum& {
    result.cancelled = true;
    result.message = "cancelled";
    return finish(result);
  };

  // The coarse grid, corners included. Each point lands at its index: the same answer for any
  // thread count.
  progress.stage("trajectory optimum: grid");
  const std::vector<int> counts = grid_counts(lower, upper, options.grid_points, options.max_grid_size);
  result.grid_points = *std::max_element(counts.begin(), counts.end());
  std::size_t grid_size = 1;
  for (const int c : counts) grid_size *= static_cast<std::size_t>(c);
  result.grid_size = static_cast<int>(grid_size);
  std::vector<Point> points(grid_size + options.seeds.size());
  {
    ProgressCounter counter(progress, static_cast<long long>(points.size()));
    detail::parallel_for_index(points.size(), [&](std::size_t i) {
      if (stop.stop_requested()) return;
      ParameterVector r = i < grid_size ? grid_point(lower, upper, counts, i)
                                        : options.seeds[i - grid_size].cwiseMax(lower).cwiseMin(upper);
      points[i].value = problem(r);
      points[i].r = std::move(r);
      counter.add(1);
    });
  }
  if (stop.stop_requested()) return cancelled();
  for (std::size_t i = 0; i < grid_size; ++i) {
    if (!acceptable(points[i].value, options.tension_margin)) continue;
    ++result.grid_feasible;
    if (result.grid_best_r.size() == 0 || points[i].value.value < result.grid_best_value) {
      result.grid_best_r = points[i].r;
      result.grid_best_value = points[i].value.value;
    }
  }

  // Local solves from the best distinct points (feasible first, else the nearest to feasible),
  // and the derivative-free cross-check from the best of them, side by side.
  progress.stage("trajectory optimum: local solves");
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return better(points[a].value, points[b].value, options.tension_margin);
  });
  std::vector<ParameterVector> starts;
  for (const std::size_t i : order) {
    if (static_cast<int>(starts.size()) >= options.starts) break;
    const bool repeated = std::any_of(starts.begin(), starts.end(), [&](const ParameterVector& s) {
      return (s - points[i].r).cwiseAbs().maxCoeff() <= 1e-9;
    });
    if (!repeated) starts.push_back(points[i].r);
  }
  const std::size_t local_count = starts.size();
  const bool cross_check = options.cross_check && !points.empty();
  const std::size_t tasks = local_count + (cross_check ? 1 : 0);
  std::vector<ConstrainedRun::Outcome> outcomes(tasks);
  {
    ProgressCounter counter(progress, static_cast<long long>(tasks));
    detail::parallel_for_index(tasks, [&](std::size_t t) {
      if (stop.stop_requested()) return;
      ConstrainedRun run(problem, lower, upper, stop);
      outcomes[t] = t < local_count
                        ? run.run(nlopt::LD_SLSQP, starts[t], options.max_evaluations)
                        : run.run(nlopt::LN_COBYLA, points[order.front()].r, options.max_evaluations);
      counter.add(1);
    });
  }
  if (stop.stop_requested()) return cancelled();

  // The best point of all, in a fixed order (grid, seeds, local solves, cross-check): ties keep
  // the earlier one.
  Point best = points[order.front()];
  std::size_t best_local = 0;
  for (std::size_t t = 0; t < local_count; ++t) {
    if (better(outcomes[t].best.value, outcomes[best_local].best.value, options.tension_margin))
      best_local = t;
  }
  if (local_count > 0) {
    result.local_r = outcomes[best_local].best.r;
    result.local_value = outcomes[best_local].best.value.value;
    result.optimiser_status = outcomes[best_local].status;
    if (better(outcomes[best_local].best.value, best.value, options.tension_margin))
      best = outcomes[best_local].best;
  }
  if (cross_check) {
    const auto& check = outcomes.back();
    result.cross_check_r = check.best.r;
    result.cross_check_value = check.best.value.value;
    result.cross_check_status = check.status;
    if (better(check.best.value, best.value, options.tension_margin)) {
      // Keep the better answer: the two methods agreeing is the check, the better one the result.
      best = check.best;
      result.optimiser_status += " (COBYLA better)";
    }
  }

  if (best.value.feasible() && !acceptable(best.value, options.tension_margin)) {
    result.message = "no configuration in the box r_min = " + format_r(lower) +
                     ", r_max = " + format_r(upper) + " keeps every sample's tensions " +
                     std::to_string(options.tension_margin) +
                     " N from their limits (tension_margin); the nearest, r = " + format_r(best.r) +
                     ", keeps " + std::to_string(best.value.margin) + " N";
    return finish(result);
  }
  if (!best.value.feasible()) {
    const auto s = static_cast<std::size_t>(best.value.first_infeasible);
    const PoseTensions solved = solve_pose(geometry, best.r, trajectory.samples[s].platform_pose(),
                                           sample_motion(trajectory.samples[s]), options.cable_model);
    result.message =
        "no configuration in the box r_min = " + format_r(lower) + ", r_max = " + format_r(upper) +
        " keeps every sample feasible; the nearest, r = " + format_r(best.r) + ": " +
        infeasible_sample_message(trajectory.samples[s], best.value.first_infeasible, solved.distribution);
    return finish(result);
  }

  if (options.interference != nullptr) {
    progress.stage("trajectory optimum: interference at every sample");
    // Every acceptable configuration evaluated, best first (ties keep the fixed order).
    std::vector<Point> candidates{best};
    for (const auto& p : points) candidates.push_back(p);
    for (const auto& o : outcomes) candidates.push_back(o.best);
    std::stable_sort(candidates.begin(), candidates.end(), [&](const Point& a, const Point& b) {
      return better(a.value, b.value, options.tension_margin);
    });
    int tried = 0;
    std::vector<ParameterVector> seen;
    std::optional<std::pair<Point, SampleInterference>> first_rejected;
    bool found = false;
    for (const Point& c : candidates) {
      if (!acceptable(c.value, options.tension_margin) || tried >= kMaxInterferenceCandidates) break;
      if (std::any_of(seen.begin(), seen.end(), [&](const ParameterVector& r) { return r == c.r; })) continue;
      seen.push_back(c.r);
      ++tried;
      const SampleInterference along =
          interference_along(geometry, trajectory, c.r, *options.interference, stop);
      if (stop.stop_requested()) return cancelled();
      progress.progress(static_cast<double>(tried) / kMaxInterferenceCandidates);
      if (along.sample < 0) {
        best = c;
        result.interference_checked = true;
        result.interference_margin = along.margin;
        found = true;
        break;
      }
      ++result.interference_rejected;
      if (!first_rejected) first_rejected.emplace(c, along);
    }
    if (!found) {
      std::ostringstream text;
      text << "no configuration evaluated in the box r_min = " << format_r(lower)
           << ", r_max = " << format_r(upper) << " is interference-free at every sample (" << tried
           << " tried, best first)";
      if (first_rejected) {
        const auto& [point, along] = *first_rejected;
        const auto s = static_cast<std::size_t>(along.sample);
        text << "; the best, r = " << format_r(point.r) << ", at sample " << along.sample
             << " (t = " << trajectory.samples[s].time << " s): " << contact_text(geometry, along.contact);
      }
      result.message = text.str();
      return finish(result);
    }
  }

  result.r = best.r;
  result.tension_margin = best.value.margin;
  result.energy = energy_at_fixed_configuration(geometry, trajectory, best.r, options.cable_model,
                                                options.mode, "trajectory optimum");
  for (const auto& s : result.energy.samples) result.sum_of_tensions += s.tension.sum();
  result.value =
      options.criterion == TrajectoryCriterion::Energy ? result.energy.total : result.sum_of_tensions;
  result.ok = result.energy.feasible;
  if (!result.ok)
    result.message = "the optimum found is infeasible on a second evaluation: " + result.energy.message;
  progress.progress(1.0);
  return finish(result);
}

}  // namespace cablecell::compute
