// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/bounds.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

namespace cablecell::compute {

const char* to_string(BoundsStatus status) {
  switch (status) {
    case BoundsStatus::Certified:
      return "certified";
    case BoundsStatus::NoFeasiblePoint:
      return "no-feasible-configuration";
    case BoundsStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string format(const ParameterVector& r) {
  std::ostringstream s;
  s.precision(4);
  s << '(';
  for (Eigen::Index k = 0; k < r.size(); ++k) s << (k ? ", " : "") << r[k];
  s << ')';
  return s.str();
}

class BoundSearch {
 public:
  BoundSearch(const FeasibilityEvaluator& evaluator, const BoundsOptions& options, ProgressSink& progress,
              std::stop_token stop)
      : evaluator_(evaluator), options_(options), progress_(progress), stop_(std::move(stop)) {
    const auto& g = evaluator.geometry();
    lower_ = g.lower();
    upper_ = g.upper();
    if (options.use_coupling) {
      groups_ = g.coupling_groups();
    } else {
      for (int k = 0; k < g.parameter_count(); ++k) groups_.push_back({k});
    }
  }

  BoundsResult run() {
    BoundsResult result;
    const auto t0 = Clock::now();
    progress_.stage("start point");
    auto start = find_start();
    if (cancelled()) return finish(result, BoundsStatus::Cancelled, t0);
    if (!start) {
      result.notes.push_back("no feasible configuration found among " + std::to_string(evaluations_) +
                             " candidates spread over the parameter limits");
      return finish(result, BoundsStatus::NoFeasiblePoint, t0);
    }
    result.start = *start;
    result.notes.push_back("feasible start " + format(*start));

    progress_.stage("upper bounds");
    result.upper = push(*start, +1.0);
    result.seconds_upper = seconds_since(t0);
    if (cancelled()) return finish(result, BoundsStatus::Cancelled, t0);
    progress_.stage("lower bounds");
    result.lower = push(*start, -1.0);
    if (cancelled()) return finish(result, BoundsStatus::Cancelled, t0);
    result.search_lower = result.lower;
    result.search_upper = result.upper;
    result.notes.push_back("r_max " + format(result.upper) + ", r_min " + format(result.lower) +
                           " before certification");

    progress_.stage("certification");
    certify(result);
    if (cancelled()) return finish(result, BoundsStatus::Cancelled, t0);
    return finish(result, BoundsStatus::Certified, t0);
  }

 private:
  bool cancelled() const { return stop_.stop_requested(); }

  bool feasible(const ParameterVector& r) {
    ++evaluations_;
    return evaluator_.feasible(r, options_.cable_model, stop_) && !cancelled();
  }

  BoundsResult& finish(BoundsResult& result, BoundsStatus status, Clock::time_point t0) {
    result.status = status;
    result.evaluations = evaluations_;
    result.seconds_total = seconds_since(t0);
    progress_.progress(1.0);
    return result;
  }

  // Same fraction of every parameter's range first (the diagonal of the box), then a seeded
  // sample of the whole box: cheap when the middle is feasible, thorough when it is not.
  std::optional<ParameterVector> find_start() {
    const std::array<double, 9> fractions = {0.5, 0.75, 0.25, 1.0, 0.0, 0.625, 0.375, 0.875, 0.125};
    for (const double t : fractions) {
      const ParameterVector r = lower_ + t * (upper_ - lower_);
      if (feasible(r)) return r;
      if (cancelled()) return std::nullopt;
    }
    std::mt19937_64 rng(options_.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    constexpr int kSamples = 512;
    for (int s = 0; s < kSamples; ++s) {
      ParameterVector r = lower_;
      for (const auto& group : groups_) {
        const double t = unit(rng);
        for (const int k : group) r[k] = lower_[k] + t * (upper_[k] - lower_[k]);
      }
      if (feasible(r)) return r;
      if (cancelled()) return std::nullopt;
      progress_.progress(static_cast<double>(s) / kSamples);
    }
    return std::nullopt;
  }

  // How far every member of a group can move in `direction` before a parameter limit.
  double room(const ParameterVector& r, const std::vector<int>& group, double direction) const {
    double room = std::numeric_limits<double>::infinity();
    for (const int k : group) room = std::min(room, direction > 0 ? upper_[k] - r[k] : r[k] - lower_[k]);
    return std::max(room, 0.0);
  }

  static ParameterVector moved(ParameterVector r, const std::vector<int>& group, double delta) {
    for (const int k : group) r[k] += delta;
    return r;
  }

  // The paper's heuristic (section VI): groups take turns moving by at most dr, so coupled
  // parameters grow together and no group takes all the room; where a step fails, bisection
  // finds the limit to the tolerance and that group stops.
  ParameterVector push(ParameterVector r, double direction) {
    std::vector<bool> done(groups_.size(), false);
    const double span = (upper_ - lower_).cwiseAbs().maxCoeff();
    const double expected_rounds = std::max(1.0, span / options_.step);
    int round = 0;
    while (std::find(done.begin(), done.end(), false) != done.end()) {
      for (std::size_t g = 0; g < groups_.size(); ++g) {
        if (done[g]) continue;
        if (cancelled()) return r;
        const double available = room(r, groups_[g], direction);
        if (available <= options_.tolerance) {
          done[g] = true;
          continue;
        }
        const double step = std::min(options_.step, available);
        const ParameterVector trial = moved(r, groups_[g], direction * step);
        if (feasible(trial)) {
          r = trial;
          continue;
        }
        double good = 0, bad = step;
        while (bad - good > options_.tolerance) {
          const double mid = 0.5 * (good + bad);
          if (feasible(moved(r, groups_[g], direction * mid))) {
            good = mid;
          } else {
            bad = mid;
          }
          if (cancelled()) return r;
        }
        r = moved(r, groups_[g], direction * good);
        done[g] = true;
      }
      ++round;
      progress_.progress(std::min(1.0, round / expected_rounds));
    }
    return r;
  }

  // Every corner, then a seeded sample of interior points (the same unit-cube fractions for
  // every box, so shrinking compares like with like). Stops at the first failure.
  bool box_is_feasible(const ParameterVector& lower, const ParameterVector& upper, BoundsResult& result,
                       std::string* failing) {
    const auto p = static_cast<unsigned>(lower.size());
    auto check = [&](const ParameterVector& q) {
      ++result.certification_points;
      if (feasible(q)) return true;
      if (failing != nullptr) *failing = format(q);
      return false;
    };
    for (unsigned corner = 0; corner < (1U << p); ++corner) {
      ParameterVector q = lower;
      for (unsigned k = 0; k < p; ++k) {
        if ((corner >> k) & 1U) q[k] = upper[k];
      }
      if (!check(q) || cancelled()) return false;
    }
    for (const auto& unit : samples_) {
      const ParameterVector q = lower + unit.cwiseProduct(upper - lower);
      if (!check(q) || cancelled()) return false;
    }
    return true;
  }

  // The feasible set need not contain the box [r_min, r_max]: coupled parameters may tolerate
  // moving together but not apart, and one group's limit may depend on the others. When a
  // point fails, the box is scaled by γ about a feasible point p just below r_max, with γ the
  // largest value bisection finds for which every corner and sample pass. γ -> 0 leaves the
  // single feasible point p, so a certified box always exists once r_max does.
  void certify(BoundsResult& result) {
    std::mt19937_64 rng(options_.seed + 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    samples_.clear();
    for (int s = 0; s < options_.certification_samples; ++s) {
      ParameterVector q(result.lower.size());
      for (Eigen::Index k = 0; k < q.size(); ++k) q[k] = unit(rng);
      samples_.push_back(q);
    }
    std::string failing;
    if (box_is_feasible(result.lower, result.upper, result, &failing)) return;
    if (cancelled()) return;
    result.shrunk = true;
    result.notes.push_back("certification: " + failing + " is infeasible; the box shrinks");

    const ParameterVector full_lower = result.lower, full_upper = result.upper;
    ParameterVector core = full_upper;
    for (const double eta : {0.02, 0.05, 0.1, 0.2, 0.4}) {
      const ParameterVector candidate = full_upper - eta * (full_upper - full_lower);
      if (feasible(candidate)) {
        core = candidate;
        break;
      }
    }
    auto scaled = [&](double gamma, ParameterVector& lower, ParameterVector& upper) {
      lower = core + gamma * (full_lower - core);
      upper = core + gamma * (full_upper - core);
    };
    double good = 0.0, bad = 1.0;
    constexpr int kBisections = 8;
    for (int i = 0; i < kBisections && !cancelled(); ++i) {
      const double gamma = 0.5 * (good + bad);
      ParameterVector lower, upper;
      scaled(gamma, lower, upper);
      if (box_is_feasible(lower, upper, result, nullptr)) {
        good = gamma;
      } else {
        bad = gamma;
      }
      progress_.progress(static_cast<double>(i + 1) / kBisections);
    }
    scaled(good, result.lower, result.upper);
    std::ostringstream note;
    note << "certified box: the full box scaled by " << good << " about " << format(core);
    result.notes.push_back(note.str());
  }

  const FeasibilityEvaluator& evaluator_;
  const BoundsOptions& options_;
  ProgressSink& progress_;
  std::stop_token stop_;
  ParameterVector lower_, upper_;
  std::vector<std::vector<int>> groups_;
  std::vector<ParameterVector> samples_;
  int evaluations_ = 0;
};

}  // namespace

BoundsResult find_bounds(const FeasibilityEvaluator& evaluator, const BoundsOptions& options,
                         ProgressSink& progress, std::stop_token stop) {
  return BoundSearch(evaluator, options, progress, std::move(stop)).run();
}

}  // namespace cablecell::compute
