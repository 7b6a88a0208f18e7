// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/offline.hpp"

#include "cablecell/compute/feasibility.hpp"
#include "cablecell/compute/stiffness.hpp"
#include "nlopt_result.hpp"
#include "parallel_for.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

namespace cablecell::compute {

double sum_of_tensions(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                       model::CableModel cable_model) {
  const PoseTensions t = solve_pose(geometry, r, pose, Motion{}, cable_model);
  if (!t.distribution.feasible()) return std::numeric_limits<double>::infinity();
  return t.distribution.tension.sum();
}

double softest_compliance(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                          model::CableModel cable_model) {
  const PoseTensions t = solve_pose(geometry, r, pose, Motion{}, cable_model);
  if (!t.distribution.feasible()) return std::numeric_limits<double>::infinity();
  const PlatformStiffness k =
      platform_stiffness(geometry, t.chords, pose, t.distribution.tension, cable_model);
  const StiffnessIndices s = stiffness_indices(k.matrix, characteristic_length(geometry.anchors()));
  return s.stable ? 1.0 / s.min_eigenvalue : std::numeric_limits<double>::infinity();
}

double offline_index(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                     const OfflineOptions& options) {
  return options.criterion == model::OfflineCriterion::Compliance
             ? softest_compliance(geometry, r, pose, options.cable_model)
             : sum_of_tensions(geometry, r, pose, options.cable_model);
}

namespace {

// Where a configuration is not wrench-feasible the criterion has no value; a large finite one
// keeps the optimisers from stepping there without poisoning them with infinities.
constexpr double kInfeasiblePenalty = 1e15;

// A box-constrained minimisation with NLopt that keeps the best point it saw, whatever NLopt's
// ending (roundoff_limited, maxeval, forced stop), and central-difference gradients that never
// leave the box.
class BoxMinimiser {
 public:
  using Objective = std::function<double(const ParameterVector&)>;

  BoxMinimiser(Objective f, ParameterVector lower, ParameterVector upper, std::stop_token stop)
      : f_(std::move(f)), lower_(std::move(lower)), upper_(std::move(upper)), stop_(std::move(stop)) {}

  struct Outcome {
    ParameterVector x;
    double value = std::numeric_limits<double>::infinity();
    std::string status;
    int evaluations = 0;
  };

  Outcome run(nlopt::algorithm algorithm, const ParameterVector& start, int max_evaluations) {
    const auto n = static_cast<unsigned>(start.size());
    best_ = Outcome{start, evaluate(start), "start", 0};
    if (n == 0) return best_;
    nlopt::opt opt(algorithm, n);
    opt.set_lower_bounds(to_std(lower_));
    opt.set_upper_bounds(to_std(upper_));
    opt.set_maxeval(max_evaluations);
    opt.set_xtol_abs(1e-7);
    opt.set_ftol_rel(1e-12);
    if (algorithm == nlopt::LN_BOBYQA) {
      std::vector<double> step(n);
      for (unsigned k = 0; k < n; ++k) step[k] = std::max(1e-4, 0.25 * (upper_[k] - lower_[k]));
      opt.set_initial_step(step);
    }
    opt_ = &opt;
    opt.set_min_objective(&BoxMinimiser::trampoline, this);
    std::vector<double> x = to_std(start);
    double value = 0;
    try {
      const nlopt::result r = opt.optimize(x, value);
      best_.status = nlopt_result_name(r);
    } catch (const nlopt::roundoff_limited&) {
      best_.status = "roundoff-limited";
    } catch (const nlopt::forced_stop&) {
      best_.status = "stopped";
    } catch (const std::exception& e) {
      best_.status = std::string("failed: ") + e.what();
    }
    opt_ = nullptr;
    return best_;
  }

 private:
  static std::vector<double> to_std(const ParameterVector& v) { return {v.data(), v.data() + v.size()}; }

  double evaluate(const ParameterVector& x) {
    ++best_.evaluations;
    const double v = f_(x);
    const double value = std::isfinite(v) ? v : kInfeasiblePenalty;
    if (value < best_.value) {
      best_.value = value;
      best_.x = x;
    }
    return value;
  }

  static double trampoline(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<BoxMinimiser*>(data);
    if (self->stop_.stop_requested() && self->opt_ != nullptr) self->opt_->force_stop();
    ParameterVector r = Eigen::Map<const Eigen::VectorXd>(x, n);
    const double value = self->evaluate(r);
    if (grad != nullptr) {
      for (unsigned k = 0; k < n; ++k) {
        const double h = 1e-6 * std::max(1.0, std::abs(r[k]));
        const double hi = std::min(r[k] + h, self->upper_[k]);
        const double lo = std::max(r[k] - h, self->lower_[k]);
        if (hi - lo <= 0) {
          grad[k] = 0;
          continue;
        }
        ParameterVector a = r, b = r;
        a[k] = hi;
        b[k] = lo;
        grad[k] = (self->evaluate(a) - self->evaluate(b)) / (hi - lo);
      }
    }
    return value;
  }

  Objective f_;
  ParameterVector lower_, upper_;
  std::stop_token stop_;
  Outcome best_;
  nlopt::opt* opt_ = nullptr;
};

}  // namespace

OfflineResult optimise_offline(const CellGeometry& geometry, const std::vector<Pose>& poses,
                               const ParameterVector& lower, const ParameterVector& upper,
                               const OfflineOptions& options, ProgressSink& progress, std::stop_token stop,
                               double tolerance) {
  const auto t0 = std::chrono::steady_clock::now();
  OfflineResult result;
  result.poses = poses;
  result.pose_criterion = options.criterion;
  const std::size_t n = poses.size();
  if (n == 0) {
    result.message = "no boundary poses: the performance set is empty";
    return result;
  }
  if (geometry.parameter_count() == 0) {
    result.message = "the cell has no reconfiguration parameters (/parameters is empty): nothing to optimise";
    return result;
  }
  if (lower.size() != upper.size() || lower.size() != geometry.parameter_count() ||
      ((upper - lower).array() < 0).any()) {
    result.message = "the box [r_min, r_max] does not match the cell's parameters";
    return result;
  }
  const ParameterVector middle = 0.5 * (lower + upper);

  // Step 1 (eq. 11): the best configuration for each pose alone. Independent per pose, so
  // parallel; results land at their pose's index, so the answer is thread-count independent.
  progress.stage("offline step 1: per-pose optima");
  result.r_star.assign(n, middle);
  result.f_star.assign(n, 0.0);
  std::vector<int> evaluations(n, 0);
  ProgressCounter counter(progress, static_cast<long long>(n));
  detail::parallel_for_index(n, [&](std::size_t k) {
    if (stop.stop_requested()) return;
    BoxMinimiser minimiser(
        [&](const ParameterVector& r) { return offline_index(geometry, r, poses[k], options); }, lower, upper,
        stop);
    auto best = minimiser.run(nlopt::LD_LBFGS, middle, options.max_evaluations);
    if (options.criterion == model::OfflineCriterion::Compliance) {
      // 1/λ_min has a kink where the two softest directions swap, often right at the optimum,
      // where finite-difference gradients stall LBFGS: polish without derivatives.
      BoxMinimiser polish(
          [&](const ParameterVector& r) { return offline_index(geometry, r, poses[k], options); }, lower,
          upper, stop);
      const auto polished = polish.run(nlopt::LN_BOBYQA, best.x, options.max_evaluations);
      best.evaluations += polished.evaluations;
      if (polished.value < best.value) {
        best.value = polished.value;
        best.x = polished.x;
      }
    }
    // For suspended cells the optimum usually sits on r_max (paper eq. 20): try it too.
    const double at_upper = offline_index(geometry, upper, poses[k], options);
    if (at_upper < best.value) {
      best.value = at_upper;
      best.x = upper;
    }
    result.r_star[k] = best.x;
    result.f_star[k] = best.value;
    evaluations[k] = best.evaluations + 1;
    counter.add(1);
  });
  for (const int e : evaluations) result.evaluations += e;
  if (stop.stop_requested()) {
    result.message = "cancelled";
    return result;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!(result.f_star[k] < kInfeasiblePenalty)) {
      result.message =
          "boundary pose " + std::to_string(k) + " is not wrench-feasible anywhere in [r_min, r_max]" +
          (options.criterion == model::OfflineCriterion::Compliance ? " with a stable platform" : "");
      return result;
    }
  }

  // Step 2 (eq. 12): the global criterion over every pose.
  progress.stage("offline step 2: global criterion");
  auto criterion = [&](const ParameterVector& r) {
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double f = offline_index(geometry, r, poses[k], options);
      if (!std::isfinite(f)) return std::numeric_limits<double>::infinity();
      const double e = (result.f_star[k] - f) / result.f_star[k];
      sum += e * e;
    }
    return sum / static_cast<double>(n);
  };
  BoxMinimiser global(criterion, lower, upper, stop);
  auto best = global.run(nlopt::LD_LBFGS, middle, options.max_evaluations);
  const double at_upper = criterion(upper);
  if (at_upper < best.value) {
    best.value = at_upper;
    best.x = upper;
  }
  result.evaluations += best.evaluations * static_cast<int>(n);
  result.optimiser_status = best.status;
  progress.progress(0.5);
  if (options.cross_check) {
    BoxMinimiser check(criterion, lower, upper, stop);
    const auto other = check.run(nlopt::LN_BOBYQA, middle, options.max_evaluations);
    result.cross_check_r = other.x;
    result.cross_check_criterion = other.value;
    result.evaluations += other.evaluations * static_cast<int>(n);
    if (other.value < best.value) {
      // Keep the better answer: the two methods agreeing is the check, the better one the result.
      best.x = other.x;
      best.value = other.value;
      result.optimiser_status += " (BOBYQA better)";
    }
  }
  progress.progress(1.0);
  if (stop.stop_requested()) {
    result.message = "cancelled";
    return result;
  }

  result.r_opt = best.x;
  result.criterion = best.value;
  result.f_opt.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    result.f_opt[k] = offline_index(geometry, result.r_opt, poses[k], options);
    result.f_sum_opt += result.f_opt[k];
  }
  result.distance_to_upper = (result.r_opt - upper).cwiseAbs().maxCoeff();
  result.on_upper_bounds = result.distance_to_upper <= tolerance;
  result.ok = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cablecell::compute
