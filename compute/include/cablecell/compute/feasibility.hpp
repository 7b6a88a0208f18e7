// SPDX-License-Identifier: GPL-3.0-or-later
// Feasibility of one configuration r over the whole discretised performance set: every case
// wrench-feasible with the chosen cable model, every pose interference-free (paper IV.C.1).
#pragma once

#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/interference.hpp"
#include "cablecell/compute/performance_set.hpp"
#include "cablecell/compute/tension_distribution.hpp"

#include <cstdint>
#include <stop_token>
#include <vector>

namespace cablecell::compute {

enum class FailureKind { Tension, RankDeficient, Interference };
const char* to_string(FailureKind kind);

struct FailingCase {
  FailureKind kind = FailureKind::Tension;
  int pose = -1;             // index into PerformanceCases::poses
  int motion = -1;           // index into PerformanceCases::motions (-1 for interference)
  std::uint32_t cables = 0;  // bit i: cable i is involved
  ContactKind contact = ContactKind::CableCable;  // for interference
  int other = -1;                                 // the other cable or obstacle of a contact
  double margin = 0;                              // tension margin (N) or clearance (m); negative
};

struct FeasibilityReport {
  std::size_t case_count = 0;
  std::size_t pose_count = 0;
  std::size_t tension_failures = 0;       // cases
  std::size_t interference_failures = 0;  // poses
  std::size_t interference_contacts = 0;  // contacts over those poses (a pose may have several)
  // In (pose, motion) order, at most max_listed; with list_worst the max_listed worst of each
  // kind: tension and rank-deficient cases by margin, then contacts by clearance.
  std::vector<FailingCase> failures;
  double tension_margin = 0;       // smallest tension margin over every case (N)
  double interference_margin = 0;  // smallest clearance over every pose (m)
  bool complete = true;            // false when stopped early (first failure or cancel)
  [[nodiscard]] bool feasible() const {
    return tension_failures == 0 && interference_failures == 0 && complete;
  }
};

struct FeasibilityOptions {
  model::CableModel cable_model = model::CableModel::Hefty;
  bool check_interference = true;
  bool first_failure_only = false;  // yes/no query: stop at the first failure
  std::size_t max_listed = 200;
  // List the worst failures rather than the first (FeasibilityReport::failures); each pose keeps
  // its max_listed worst of each kind, so memory grows with poses x max_listed.
  bool list_worst = false;
};

class FeasibilityEvaluator {
 public:
  FeasibilityEvaluator(const CellGeometry& geometry, const InterferenceChecker& interference,
                       PerformanceCases cases);

  // Parallel over poses (oneTBB); the same report for any thread count.
  [[nodiscard]] FeasibilityReport evaluate(const ParameterVector& r, const FeasibilityOptions& options,
                                           std::stop_token stop = {}) const;
  // Whether every case is feasible; stops at the first failure.
  [[nodiscard]] bool feasible(const ParameterVector& r, model::CableModel cable_model,
                              std::stop_token stop = {}) const;

  [[nodiscard]] const PerformanceCases& cases() const { return cases_; }
  [[nodiscard]] const CellGeometry& geometry() const { return geometry_; }
  [[nodiscard]] const InterferenceChecker& interference() const { return interference_; }

 private:
  const CellGeometry& geometry_;
  const InterferenceChecker& interference_;
  PerformanceCases cases_;
};

namespace detail {
// required_wrench() for one rotation and many motions: the pose's parts (d = R·O_pC, I_p, the
// weight's moment) once, the same arithmetic per motion, so the same bits (a test compares).
class PoseWrench {
 public:
  PoseWrench(const PlatformInertia& platform, const Mat3& rotation, double gravity = model::kGravity);
  [[nodiscard]] Vec6 operator()(const Motion& motion) const;

 private:
  double mass_;
  Vec3 offset_;         // d
  Mat3 inertia_;        // I_p
  Vec3 weight_;         // m g e_z
  Vec3 weight_moment_;  // d × m g e_z
};
}  // namespace detail

// The chord tension distribution for one pose and motion with the chosen cable model (the
// building block shared by feasibility, offline and online): loading, required wrench, solve.
struct PoseTensions {
  CableChords chords;
  TensionDistribution distribution;
};
PoseTensions solve_pose(const CellGeometry& geometry, const ParameterVector& r, const Pose& pose,
                        const Motion& motion, model::CableModel cable_model);

}  // namespace cablecell::compute
