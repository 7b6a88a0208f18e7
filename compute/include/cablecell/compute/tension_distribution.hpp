// Tension distribution: tensions τ with W τ = f and τ_min <= τ <= τ_max.
// For m = n + 2 cables (the paper's 8 cables, 6 DOF) the feasible set is a convex polygon in
// the 2-D null space of W; we return its area centroid (Lamaury & Gouttefarde 2013), which moves
// continuously with the pose. For any other m a general method finds a feasible τ when one
// exists. Nothing here allocates on the heap.
#pragma once

#include "cablecell/compute/types.hpp"

#include <array>
#include <cstdint>

namespace cablecell::compute {

enum class TensionStatus : std::uint8_t {
  Feasible,      // tension holds W τ = f within the limits
  Infeasible,    // no τ within the limits balances f; conflict_mask names the cables
  RankDeficient  // W has rank < 6: the cables cannot balance an arbitrary wrench here
};

const char* to_string(TensionStatus status);

struct TensionDistribution {
  TensionStatus status = TensionStatus::Infeasible;
  CableVector tension;        // the chosen τ (valid when Feasible)
  // Polygon of feasible λ in the null space (m = n + 2 only), counter-clockwise.
  std::array<Vec2, 2 * kMaxCables> vertices{};
  int vertex_count = 0;
  double area = 0;            // polygon area in λ-space (0 at the border of the workspace)
  std::uint32_t binding_mask = 0;   // bit i: cable i's bound is an edge of the polygon
  std::uint32_t conflict_mask = 0;  // when Infeasible: cables whose bounds cannot be met together
  // Smallest distance of τ to its limits, min_i min(τ_i - τ_min,i, τ_max,i - τ_i) (N);
  // negative when Infeasible (by how much the best τ found misses).
  double margin = 0;
  [[nodiscard]] bool feasible() const { return status == TensionStatus::Feasible; }
};

// W factored once per pose, then solved for many wrenches (the 64 acceleration cases of a pose).
class TensionSolver {
 public:
  // Returns false when W is rank deficient (then solve() reports RankDeficient).
  bool factor(const WrenchMatrix& w);
  [[nodiscard]] TensionDistribution solve(const Vec6& wrench, const CableVector& tension_min,
                                          const CableVector& tension_max) const;
  // Only whether a feasible τ exists (faster: no centroid).
  [[nodiscard]] bool feasible(const Vec6& wrench, const CableVector& tension_min,
                              const CableVector& tension_max) const;
  [[nodiscard]] int cable_count() const;

 private:
  WrenchMatrix w_;
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxCables, 6> pseudo_inverse_;  // W⁺ (m x 6)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxCables> null_basis_;
  int null_dimension_ = 0;
  bool full_rank_ = false;
};

// One call: factor and solve.
TensionDistribution distribute_tensions(const WrenchMatrix& w, const Vec6& wrench,
                                        const CableVector& tension_min,
                                        const CableVector& tension_max);

}  // namespace cablecell::compute
