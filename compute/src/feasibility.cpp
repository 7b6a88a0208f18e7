// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/feasibility.hpp"

#include "cablecell/compute/dynamics.hpp"
#include "cablecell/compute/rotation.hpp"
#include "cablecell/compute/wrench_matrix.hpp"
#include "parallel_for.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <limits>
#include <span>

namespace cablecell::compute {

const char* to_string(FailureKind kind) {
  switch (kind) {
    case FailureKind::Tension:
      return "tension";
    case FailureKind::RankDeficient:
      return "rank-deficient";
    case FailureKind::Interference:
      return "interference";
  }
  return "?";
}

PoseTensions solve_pose(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                        const Motion& motion, model::CableModel cable_model) {
  PoseTensions out;
  out.chords = cable_chords(geometry, r, pose);
  const CableLoading loading = cable_loading(geometry, out.chords, cable_model);
  // The half-weights of the cables load the platform too: the chords balance f minus them.
  const Vec6 f =
      required_wrench(geometry.platform(), rotation_matrix(pose.angles), motion) - loading.weight_wrench;
  out.distribution = distribute_tensions(wrench_matrix(out.chords), f, loading.chord_min, loading.chord_max);
  return out;
}

namespace detail {

PoseWrench::PoseWrench(const PlatformInertia& platform, const Mat3& rotation, double gravity)
    : mass_(platform.mass), offset_(rotation * platform.center_of_mass) {
  const double m = mass_;
  const Vec3& d = offset_;
  inertia_ = rotation * platform.inertia * rotation.transpose() +
             m * (d.dot(d) * Mat3::Identity() - d * d.transpose());
  weight_ = Vec3(0.0, 0.0, m * gravity);
  weight_moment_ = d.cross(weight_);
}

Vec6 PoseWrench::operator()(const Motion& motion) const {
  const double m = mass_;
  const Vec3& d = offset_;
  const Vec3& a = motion.acceleration;
  const Vec3& w = motion.angular_velocity;
  const Vec3& alpha = motion.angular_acceleration;
  const Vec3 force = m * (a + alpha.cross(d) + w.cross(w.cross(d)));
  const Vec3 moment = m * d.cross(a) + inertia_ * alpha + w.cross(inertia_ * w);
  Vec6 f;
  f.head<3>() = force + weight_ - motion.external_wrench.head<3>();
  f.tail<3>() = moment + weight_moment_ - motion.external_wrench.tail<3>();
  return f;
}

}  // namespace detail

FeasibilityEvaluator::FeasibilityEvaluator(const CellGeometry& geometry,
                                           const InterferenceChecker& interference, PerformanceCases cases)
    : geometry_(geometry), interference_(interference), cases_(std::move(cases)) {}

namespace {

struct PoseOutcome {
  std::vector<FailingCase> failures;  // capped per pose
  std::size_t tension_failures = 0;
  bool interference_failure = false;
  std::size_t contacts = 0;
  double tension_margin = std::numeric_limits<double>::infinity();
  double interference_margin = std::numeric_limits<double>::infinity();
  bool evaluated = false;
};

// Keeps the `count` worst failures of each kind: tension and rank-deficient ones (by margin, the
// latter at minus infinity) first, then interferences (by clearance); ties keep their order.
void keep_worst(std::vector<FailingCase>& failures, std::size_t count) {
  const auto interference = [](const FailingCase& f) { return f.kind == FailureKind::Interference; };
  std::stable_sort(failures.begin(), failures.end(), [&](const FailingCase& a, const FailingCase& b) {
    if (interference(a) != interference(b)) return !interference(a);
    return a.margin < b.margin;
  });
  std::array<std::size_t, 2> kept{};
  std::vector<FailingCase> worst;
  for (const FailingCase& f : failures) {
    std::size_t& n = kept[interference(f) ? 1 : 0];
    if (n >= count) continue;
    ++n;
    worst.push_back(f);
  }
  failures = std::move(worst);
}

std::uint32_t mask_of(int a, int b) {
  std::uint32_t m = 0;
  if (a >= 0) m |= 1U << static_cast<unsigned>(a);
  if (b >= 0) m |= 1U << static_cast<unsigned>(b);
  return m;
}

}  // namespace

FeasibilityReport FeasibilityEvaluator::evaluate(const ParameterVector& r, const FeasibilityOptions& options,
                                                 std::stop_token stop) const {
  const auto pose_count = cases_.poses.size();
  const auto motion_count = cases_.motions.size();
  std::vector<PoseOutcome> outcomes(pose_count);
  std::atomic<bool> failed{false};
  const CablePoints exits = geometry_.exit_points(r);

  auto evaluate_pose = [&](std::size_t p) {
    if (stop.stop_requested() || (options.first_failure_only && failed.load(std::memory_order_relaxed)))
      return;
    PoseOutcome& out = outcomes[p];
    out.evaluated = true;
    const Pose& pose = cases_.poses[p];
    const CableChords chords = cable_chords(exits, geometry_.anchors(), pose);
    const detail::PoseWrench required(geometry_.platform(), rotation_matrix(pose.angles));
    const CableLoading loading = cable_loading(geometry_, chords, options.cable_model);
    TensionSolver solver;
    const bool full_rank = solver.factor(wrench_matrix(chords));
    PolygonHint hint;  // the pose's acceleration cases mostly share a few polygons
    // The full report summarises the motions a block at a time (four wrenches per vector, see
    // TensionSolver::summarise()); the quick answer stops at the first failure, one by one.
    constexpr std::size_t kBlock = 64;
    std::array<Vec6, kBlock> wrench;
    std::array<TensionSummary, kBlock> summary;
    for (std::size_t k0 = 0; k0 < motion_count; k0 += kBlock) {
      const std::size_t block = std::min(kBlock, motion_count - k0);
      for (std::size_t j = 0; j < block; ++j)
        wrench[j] = required(cases_.motions[k0 + j]) - loading.weight_wrench;
      if (full_rank && !options.first_failure_only) {
        solver.summarise(std::span<const Vec6>(wrench.data(), block), loading.chord_min, loading.chord_max,
                         std::span<TensionSummary>(summary.data(), block), &hint);
      }
      for (std::size_t j = 0; j < block; ++j) {
        FailingCase failure;
        failure.pose = static_cast<int>(p);
        failure.motion = static_cast<int>(k0 + j);
        if (!full_rank) {
          failure.kind = FailureKind::RankDeficient;
          failure.margin = -std::numeric_limits<double>::infinity();
        } else if (options.first_failure_only) {
          if (solver.feasible(wrench[j], loading.chord_min, loading.chord_max)) continue;
          failure.kind = FailureKind::Tension;
        } else {
          const TensionSummary& d = summary[j];
          out.tension_margin = std::min(out.tension_margin, d.margin);
          if (d.feasible()) continue;
          failure.kind = FailureKind::Tension;
          failure.cables = d.conflict_mask;
          failure.margin = d.margin;
        }
        ++out.tension_failures;
        if (options.list_worst || out.failures.size() < options.max_listed) out.failures.push_back(failure);
        if (options.first_failure_only) {
          failed = true;
          return;
        }
      }
    }
    if (options.check_interference) {
      const InterferenceResult contact = interference_.check(chords, pose, options.first_failure_only);
      out.interference_margin = contact.margin;
      if (!contact.free()) {
        out.interference_failure = true;
        out.contacts = contact.contacts.size();
        for (const Contact& c : contact.contacts) {
          if (!options.list_worst && out.failures.size() >= options.max_listed) break;
          FailingCase failure;
          failure.kind = FailureKind::Interference;
          failure.pose = static_cast<int>(p);
          failure.contact = c.kind;
          const bool second_is_cable = c.kind == ContactKind::CableCable;
          failure.cables = mask_of(c.first, second_is_cable ? c.second : -1);
          failure.other = c.second;
          failure.margin = c.clearance;
          out.failures.push_back(failure);
        }
        if (options.first_failure_only) failed = true;
      }
    }
    if (options.list_worst) keep_worst(out.failures, options.max_listed);
  };

  detail::parallel_for_index(pose_count, evaluate_pose);

  // Merge in pose order so the report does not depend on the thread count.
  FeasibilityReport report;
  report.case_count = cases_.case_count();
  report.pose_count = pose_count;
  report.tension_margin = std::numeric_limits<double>::infinity();
  report.interference_margin = std::numeric_limits<double>::infinity();
  for (const PoseOutcome& out : outcomes) {
    if (!out.evaluated) {
      report.complete = false;
      continue;
    }
    report.tension_failures += out.tension_failures;
    report.interference_failures += out.interference_failure ? 1 : 0;
    report.interference_contacts += out.contacts;
    report.tension_margin = std::min(report.tension_margin, out.tension_margin);
    report.interference_margin = std::min(report.interference_margin, out.interference_margin);
    for (const FailingCase& f : out.failures) {
      if (options.list_worst || report.failures.size() < options.max_listed) report.failures.push_back(f);
    }
  }
  if (options.list_worst) keep_worst(report.failures, options.max_listed);
  if (options.first_failure_only && report.tension_failures + report.interference_failures > 0) {
    // The answer (infeasible) is final, but counts and margins cover only what was evaluated.
    report.complete = false;
  }
  if (!options.check_interference) report.interference_margin = 0;
  return report;
}

bool FeasibilityEvaluator::feasible(const ParameterVector& r, model::CableModel cable_model,
                                    std::stop_token stop) const {
  FeasibilityOptions options;
  options.cable_model = cable_model;
  options.first_failure_only = true;
  options.max_listed = 1;
  return evaluate(r, options, std::move(stop)).feasible();
}

}  // namespace cablecell::compute
