// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/online.hpp"

#include "cablecell/compute/feasibility.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace cablecell::compute {
namespace {

using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxParameters>;

// The smoothed per-cable length cost φ(Δl) and its derivative for each energy mode; the exact
// value (ε = 0) is what is reported and compared, the smoothed one what the optimiser sees.
double length_cost(double dl, double eps, EnergyMode mode) {
  switch (mode) {
    case EnergyMode::Absolute:
      return std::sqrt(dl * dl + eps * eps);
    case EnergyMode::Motoring:
      return 0.5 * (std::sqrt(dl * dl + eps * eps) - dl);
    case EnergyMode::Regenerative:
      return -dl;
  }
  return 0;
}

double length_cost_derivative(double dl, double eps, EnergyMode mode) {
  switch (mode) {
    case EnergyMode::Absolute:
      return dl / std::sqrt(dl * dl + eps * eps);
    case EnergyMode::Motoring:
      return 0.5 * (dl / std::sqrt(dl * dl + eps * eps) - 1.0);
    case EnergyMode::Regenerative:
      return -1.0;
  }
  return 0;
}

struct Evaluation {
  ParameterVector r;
  PoseTensions solved;
  bool feasible = false;
  double energy = 0;  // exact E_on(s)(r)
  double smooth = 0;  // smoothed E_on(s)(r), the optimiser's objective
};

// One sample's problem: minimise E_on(s)(r) over the step box.
class SampleProblem {
 public:
  SampleProblem(const CellGeometry& geometry, const OnlineOptions& options)
      : geometry_(geometry), options_(options) {
    for (int k = 0; k < geometry.parameter_count(); ++k) {
      CablePoints d(3, geometry.cable_count());
      for (int i = 0; i < geometry.cable_count(); ++i) d.col(i) = geometry.exit_point_derivative(i, k);
      exit_derivative_.push_back(d);
    }
  }

  void set_sample(const Pose& pose, const Motion& motion, const CableVector& previous_length,
                  const ParameterVector& box_lower, const ParameterVector& box_upper) {
    pose_ = pose;
    motion_ = motion;
    previous_length_ = previous_length;
    box_lower_ = box_lower;
    box_upper_ = box_upper;
    evaluations_.clear();
  }

  Evaluation evaluate(const ParameterVector& r) const {
    Evaluation e;
    e.r = r;
    e.solved = solve_pose(geometry_, r, pose_, motion_, options_.cable_model);
    e.feasible = e.solved.distribution.feasible();
    if (e.feasible) {
      const CableVector change = e.solved.chords.lengths - previous_length_;
      e.energy = sample_energy(e.solved.distribution.tension, change, options_.mode);
      for (Eigen::Index i = 0; i < change.size(); ++i) {
        e.smooth +=
            e.solved.distribution.tension[i] * length_cost(change[i], options_.smoothing, options_.mode);
      }
    }
    return e;
  }

  // dτ/dr by central differences whose stencil stays inside the step box (shifted to one side at
  // a face); a component whose stencil leaves the feasible set is taken as zero.
  Jacobian tension_jacobian(const ParameterVector& r, const Evaluation& at_r) const {
    const int m = geometry_.cable_count();
    const auto p = r.size();
    Jacobian j = Jacobian::Zero(m, p);
    const double h = options_.difference_step;
    for (Eigen::Index k = 0; k < p; ++k) {
      const double a = std::max(box_lower_[k], r[k] - h);
      const double b = std::min(box_upper_[k], r[k] + h);
      if (b - a <= 0) continue;
      ParameterVector ra = r, rb = r;
      ra[k] = a;
      rb[k] = b;
      const PoseTensions ta =
          a == r[k] ? at_r.solved : solve_pose(geometry_, ra, pose_, motion_, options_.cable_model);
      const PoseTensions tb =
          b == r[k] ? at_r.solved : solve_pose(geometry_, rb, pose_, motion_, options_.cable_model);
      if (ta.distribution.feasible() && tb.distribution.feasible()) {
        j.col(k) = (tb.distribution.tension - ta.distribution.tension) / (b - a);
      } else if (ta.distribution.feasible() && a != r[k]) {
        j.col(k) = (at_r.solved.distribution.tension - ta.distribution.tension) / (r[k] - a);
      } else if (tb.distribution.feasible() && b != r[k]) {
        j.col(k) = (tb.distribution.tension - at_r.solved.distribution.tension) / (b - r[k]);
      }
    }
    return j;
  }

  // Gradient of the smoothed objective: Σ_i (dτ_i/dr) φ(Δl_i) + τ_i φ'(Δl_i) u_i·dA_i/dr, the
  // second term analytic (exit points are affine in r), the first from `tension_jacobian`.
  void gradient(const Evaluation& e, const Jacobian& dtau, double* grad) const {
    const auto p = e.r.size();
    const CableVector change = e.solved.chords.lengths - previous_length_;
    for (Eigen::Index k = 0; k < p; ++k) grad[k] = 0;
    for (Eigen::Index i = 0; i < change.size(); ++i) {
      const double phi = length_cost(change[i], options_.smoothing, options_.mode);
      const double dphi = length_cost_derivative(change[i], options_.smoothing, options_.mode);
      const double tau = e.solved.distribution.tension[i];
      const Vec3 u = e.solved.chords.directions.col(i);
      for (Eigen::Index k = 0; k < p; ++k) {
        const Vec3 da = exit_derivative_[static_cast<std::size_t>(k)].col(i);
        grad[k] += dtau(i, k) * phi + tau * dphi * u.dot(da);
      }
    }
  }

  // Everything the optimiser evaluated, for choosing the accepted point afterwards.
  std::vector<Evaluation> evaluations_;
  Jacobian frozen_jacobian_;
  double penalty_ = 0;
  ParameterVector penalty_centre_;

  const ParameterVector& box_lower() const { return box_lower_; }
  const ParameterVector& box_upper() const { return box_upper_; }
  const OnlineOptions& options() const { return options_; }

 private:
  const CellGeometry& geometry_;
  const OnlineOptions& options_;
  std::vector<CablePoints> exit_derivative_;  // dA_i/dr_k, one matrix per parameter
  Pose pose_;
  Motion motion_;
  CableVector previous_length_;
  ParameterVector box_lower_, box_upper_;
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  auto& problem = *static_cast<SampleProblem*>(data);
  ParameterVector r = Eigen::Map<const Eigen::VectorXd>(x, n);
  // NLopt stays inside its bounds; clamping only guards against round-off at a face.
  r = r.cwiseMax(problem.box_lower()).cwiseMin(problem.box_upper());
  Evaluation e = problem.evaluate(r);
  double value = 0;
  if (e.feasible) {
    value = e.smooth;
    if (grad != nullptr) {
      const Jacobian dtau = problem.options().tension_jacobian_each_evaluation
                                ? problem.tension_jacobian(r, e)
                                : problem.frozen_jacobian_;
      problem.gradient(e, dtau, grad);
    }
  } else {
    // Outside the feasible set: worse than anything feasible met so far, rising away from the
    // start so that the line search steps back towards it.
    const ParameterVector d = r - problem.penalty_centre_;
    value = problem.penalty_ * (1.0 + d.squaredNorm());
    if (grad != nullptr) {
      for (unsigned k = 0; k < n; ++k) grad[k] = 2.0 * problem.penalty_ * d[k];
    }
  }
  problem.evaluations_.push_back(std::move(e));
  return value;
}

bool interference_free(const OnlineOptions& options, const Evaluation& e, const Pose& pose) {
  if (options.interference == nullptr) return true;
  return options.interference->check(e.solved.chords, pose, true).free();
}

// The 2p face centres and (for p <= 8) the 2^p corners of the step box.
std::vector<ParameterVector> restoration_candidates(const ParameterVector& centre, const ParameterVector& lo,
                                                    const ParameterVector& hi) {
  std::vector<ParameterVector> out;
  const auto p = centre.size();
  for (Eigen::Index k = 0; k < p; ++k) {
    ParameterVector a = centre, b = centre;
    a[k] = lo[k];
    b[k] = hi[k];
    out.push_back(a);
    out.push_back(b);
  }
  if (p <= 8) {
    for (unsigned mask = 0; mask < (1U << static_cast<unsigned>(p)); ++mask) {
      ParameterVector c(p);
      for (Eigen::Index k = 0; k < p; ++k)
        c[k] = (mask >> static_cast<unsigned>(k) & 1U) != 0 ? hi[k] : lo[k];
      out.push_back(c);
    }
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double upper = *mid;
  const double lower = *std::max_element(v.begin(), mid);
  return 0.5 * (lower + upper);
}

void check_options(const CellGeometry& geometry, const ParameterVector& start, const OnlineOptions& o,
                   const ParameterVector& lower, const ParameterVector& upper) {
  const auto p = geometry.parameter_count();
  auto fail = [](const std::string& what) { throw std::invalid_argument("online reconfiguration: " + what); };
  if (start.size() != p)
    fail("start has " + std::to_string(start.size()) + " values, the cell has " + std::to_string(p) +
         " parameters");
  if (lower.size() != p || upper.size() != p) fail("the bounds must have " + std::to_string(p) + " values");
  if (!(o.step > 0) || !std::isfinite(o.step)) fail("step " + std::to_string(o.step) + " must be > 0");
  if (o.iterations < 1) fail("iterations " + std::to_string(o.iterations) + " must be >= 1");
  if (!(o.smoothing > 0)) fail("smoothing " + std::to_string(o.smoothing) + " must be > 0");
  if (!(o.difference_step > 0)) fail("difference_step " + std::to_string(o.difference_step) + " must be > 0");
  for (Eigen::Index k = 0; k < p; ++k) {
    const std::string name = geometry.parameter_ids()[static_cast<std::size_t>(k)];
    if (!(lower[k] <= upper[k]))
      fail(name + ": lower bound " + std::to_string(lower[k]) + " > upper bound " + std::to_string(upper[k]));
    if (!(start[k] >= lower[k] - 1e-12 && start[k] <= upper[k] + 1e-12)) {
      fail(name + ": start " + std::to_string(start[k]) + " is outside [" + std::to_string(lower[k]) + ", " +
           std::to_string(upper[k]) + "]");
    }
  }
}

}  // namespace

int online_max_evaluations(int iterations) { return 1 + 2 * iterations; }

OnlineResult reconfigure_online(const CellGeometry& geometry, const SampledTrajectory& trajectory,
                                const ParameterVector& start, const OnlineOptions& options,
                                ProgressSink& progress, std::stop_token stop) {
  const ParameterVector lower = options.lower.size() == 0 ? geometry.lower() : options.lower;
  const ParameterVector upper = options.upper.size() == 0 ? geometry.upper() : options.upper;
  check_options(geometry, start, options, lower, upper);

  OnlineResult out;
  out.energy.label = "online";
  out.energy.mode = options.mode;
  const auto& samples = trajectory.samples;
  if (samples.empty()) return out;
  out.energy.samples.reserve(samples.size());
  progress.stage("online reconfiguration");

  const auto p = start.size();
  const int m = geometry.cable_count();
  SampleProblem problem(geometry, options);

  // Sample 0: the platform starts at rest in the start configuration.
  {
    const auto& s0 = samples.front();
    ParameterVector r0 = start.cwiseMax(lower).cwiseMin(upper);
    problem.set_sample(s0.platform_pose(), sample_motion(s0), CableVector::Zero(m), r0, r0);
    Evaluation e = problem.evaluate(r0);
    SampleResult first;
    first.time = s0.time;
    first.r = r0;
    first.tension = e.solved.distribution.tension;
    first.length = e.solved.chords.lengths;
    first.feasible = e.feasible && interference_free(options, e, s0.platform_pose());
    out.energy.samples.push_back(first);
    if (!first.feasible) {
      out.energy.feasible = false;
      out.energy.first_infeasible = 0;
      out.energy.message = e.feasible ? "sample 0: the start configuration interferes"
                                      : infeasible_sample_message(s0, 0, e.solved.distribution);
      return out;
    }
  }

  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(p));
  opt.set_min_objective(nlopt_objective, &problem);
  // NLopt bounds evaluations, not iterations: LBFGS spends one evaluation at the start point and
  // then, per iteration, one when its line search accepts the first trial step and more when it
  // backtracks; 1 + 2·iterations lets each iteration backtrack once.
  opt.set_maxeval(online_max_evaluations(options.iterations));
  opt.set_xtol_abs(1e-9);
  std::vector<double> x(static_cast<std::size_t>(p)), box_lo(x.size()), box_hi(x.size());

  std::vector<double> seconds;
  seconds.reserve(samples.size());
  ProgressCounter counter(progress, static_cast<long long>(samples.size()));
  counter.add(1);

  for (std::size_t s = 1; s < samples.size(); ++s) {
    if (stop.stop_requested()) {
      out.cancelled = true;
      out.energy.message = "cancelled at sample " + std::to_string(s);
      break;
    }
    const auto clock_start = std::chrono::steady_clock::now();
    const auto& sample = samples[s];
    const SampleResult& previous = out.energy.samples.back();
    const ParameterVector lo = (previous.r.array() - options.step).matrix().cwiseMax(lower);
    const ParameterVector hi = (previous.r.array() + options.step).matrix().cwiseMin(upper);
    const Pose pose = sample.platform_pose();
    problem.set_sample(pose, sample_motion(sample), previous.length, lo, hi);

    // Staying put is the reference: never accept anything worse when it is feasible.
    const Evaluation stay = problem.evaluate(previous.r);
    const bool stay_ok = stay.feasible && interference_free(options, stay, pose);
    auto admissible = [&](const Evaluation& c) {
      return c.feasible && (!stay_ok || c.energy <= stay.energy) && ((c.r - lo).array() >= -1e-12).all() &&
             ((hi - c.r).array() >= -1e-12).all();
    };

    // Where the optimiser starts: r(s-1), or when that is infeasible here, the best feasible face
    // centre or corner of the step box (feasibility restored first).
    std::vector<Evaluation> restoration;
    bool restored = false;
    Evaluation from = stay;
    if (!stay.feasible) {
      restored = true;
      for (const auto& c : restoration_candidates(previous.r, lo, hi))
        restoration.push_back(problem.evaluate(c));
      for (const auto& e : restoration) {
        if (e.feasible && (!from.feasible || e.energy < from.energy)) from = e;
      }
    }

    std::vector<Evaluation> candidates;
    if (from.feasible) {
      problem.frozen_jacobian_ = problem.tension_jacobian(from.r, from);
      problem.penalty_ = 10.0 * (std::abs(from.smooth) + 1.0);
      problem.penalty_centre_ = from.r;
      for (Eigen::Index k = 0; k < p; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        x[ku] = from.r[k];
        box_lo[ku] = lo[k];
        box_hi[ku] = hi[k];
      }
      opt.set_lower_bounds(box_lo);
      opt.set_upper_bounds(box_hi);
      double value = 0;
      try {
        opt.optimize(x, value);
      } catch (const nlopt::roundoff_limited&) {
        // Round-off stopped the line search: the best point evaluated so far is kept below.
      } catch (const std::runtime_error&) {
        // Any other NLopt failure: choose among the points evaluated so far.
      }
      candidates = std::move(problem.evaluations_);
      candidates.push_back(from);
    }
    candidates.push_back(stay);

    // The lowest exact E_on(s) among admissible, interference-free points.
    auto choose = [&](std::vector<Evaluation>& pool) -> const Evaluation* {
      std::sort(pool.begin(), pool.end(), [](const Evaluation& l, const Evaluation& r) {
        if (l.feasible != r.feasible) return l.feasible;
        return l.energy < r.energy;
      });
      for (const auto& c : pool) {
        if (admissible(c) && interference_free(options, c, pose)) return &c;
      }
      return nullptr;
    };
    const Evaluation* chosen = choose(candidates);
    if (chosen == nullptr && !restored) {
      // Feasible but interfering everywhere the optimiser looked: try the box's faces and corners.
      restored = true;
      for (const auto& c : restoration_candidates(previous.r, lo, hi))
        restoration.push_back(problem.evaluate(c));
      chosen = choose(restoration);
    }

    SampleResult result;
    result.time = sample.time;
    if (chosen == nullptr) {
      result.r = previous.r;
      result.tension = stay.solved.distribution.tension;
      result.length = stay.solved.chords.lengths;
      result.feasible = false;
      result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
      seconds.push_back(result.seconds);
      out.energy.samples.push_back(result);
      out.energy.feasible = false;
      out.energy.first_infeasible = static_cast<int>(s);
      out.energy.message =
          "sample " + std::to_string(s) + " (t = " + std::to_string(sample.time) + " s): no feasible" +
          std::string(options.interference != nullptr ? ", interference-free" : "") +
          " configuration found in the step box around r(s-1) (tried r(s-1), the box's face centres"
          " and corners, and the optimiser's points)";
      if (!stay.feasible)
        out.energy.message += "; staying put: " + infeasible_sample_message(sample, static_cast<int>(s),
                                                                            stay.solved.distribution);
      break;
    }
    result.r = chosen->r;
    result.tension = chosen->solved.distribution.tension;
    result.length = chosen->solved.chords.lengths;
    result.energy = chosen->energy;
    result.feasible = true;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    seconds.push_back(result.seconds);
    out.energy.total += result.energy;
    out.energy.samples.push_back(std::move(result));
    counter.add(1);
  }
  out.median_sample_seconds = median(seconds);
  out.max_sample_seconds = seconds.empty() ? 0.0 : *std::max_element(seconds.begin(), seconds.end());
  return out;
}

}  // namespace cablecell::compute
