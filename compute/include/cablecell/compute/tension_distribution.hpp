// SPDX-License-Identifier: GPL-3.0-or-later
// Tension distribution: tensions τ with W τ = f and τ_min <= τ <= τ_max.
// All solutions of W τ = f are τ = τ_p + N λ (τ_p the minimum-norm solution, N an orthonormal
// basis of ker W). For m = n + 2 cables (the paper's 8 cables, 6 DOF) the feasible set is a
// convex polygon in λ; we return its area centroid (Lamaury & Gouttefarde 2013), which moves
// continuously with the pose. For any other m we return the feasible τ nearest to the middle of
// the limits, min ||τ - (τ_min + τ_max)/2||² (a dual active-set QP, Goldfarb & Idnani 1983),
// which exists and is found whenever any feasible τ exists. When no τ meets the limits (m = n + 2),
// the answer is the least-violating one: the smallest widening δ of every limit that makes the
// polygon non-empty (a linear program in (λ, δ), least_widening()), and the centroid of the
// sliver polygon there. Nothing here allocates on the heap.
#pragma once

#include "cablecell/compute/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace cablecell::compute {

enum class TensionStatus : std::uint8_t {
  Feasible,      // tension holds W τ = f within the limits
  Infeasible,    // no τ within the limits balances f; conflict_mask names the cables
  RankDeficient  // W has rank < 6: the cables cannot balance an arbitrary wrench here
};

const char* to_string(TensionStatus status);

// Limits are met when every τ_i is within this many newtons of [τ_min,i, τ_max,i], relative to
// the largest limit: 1e-9 · max |limit| (31 µN for the paper's 31 kN cables).
inline constexpr double kTensionTolerance = 1e-9;

// The polygon exists for m = n + 2 = 8 cables only, and the walk makes each of its 2m strip lines
// and 4 box lines an edge at most once.
inline constexpr int kMaxPolygonVertices = 2 * 8 + 4;

struct TensionDistribution {
  TensionStatus status = TensionStatus::Infeasible;
  // Feasible: the chosen τ. Infeasible: the least-violating τ (it maximises the smallest
  // distance to the limits, i.e. it misses them by `margin` at worst). RankDeficient: zeros.
  CableVector tension;
  // Polygon of feasible λ in the null space (m = n + 2 only), counter-clockwise: the first
  // vertex_count vertices (polygon()). Empty when Infeasible; one or two vertices when it
  // degenerates to a point or a segment (area 0). The rest are no part of the answer: zero in a
  // distribution solve() returns, left as they were by solve() of many wrenches.
  std::array<Vec2, kMaxPolygonVertices> vertices{};
  int vertex_count = 0;
  double area = 0;  // polygon area in λ-space, N² (0 at the border of the workspace)
  // Feasible: bit i set when a limit of cable i is an edge of the polygon (m = n + 2) or is
  // active at the chosen τ (other m).
  std::uint32_t binding_mask = 0;
  // Infeasible: bit i set when cable i's limits are violated by the least-violating τ; widening
  // the limits of exactly these cables by |margin| makes that τ feasible.
  std::uint32_t conflict_mask = 0;
  // Smallest distance of τ to its limits, min_i min(τ_i - τ_min,i, τ_max,i - τ_i) (N);
  // negative when Infeasible: the best τ misses its limits by -margin at worst.
  // -infinity when RankDeficient.
  double margin = 0;
  [[nodiscard]] bool feasible() const { return status == TensionStatus::Feasible; }
  [[nodiscard]] std::span<const Vec2> polygon() const {
    return {vertices.data(), static_cast<std::size_t>(vertex_count)};
  }
};

// What a feasibility sweep keeps of a distribution: no tensions, no polygon.
struct TensionSummary {
  TensionStatus status = TensionStatus::Infeasible;
  std::uint32_t conflict_mask = 0;  // as TensionDistribution::conflict_mask
  double margin = 0;                // as TensionDistribution::margin
  [[nodiscard]] bool feasible() const { return status == TensionStatus::Feasible; }
};

namespace detail {
struct HintAccess;
// The private state of PolygonHint (the remembered cycles) and of TensionSolver (the bound lines
// of the walk) is laid out in compute/src/tension/; callers keep both by value, off the heap.
inline constexpr std::size_t kPolygonHintBytes = 5984;
inline constexpr std::size_t kPolygonHintAlignment = 16;
inline constexpr std::size_t kBoundLinesBytes = 1344;
inline constexpr std::size_t kBoundLinesAlignment = 16;
}  // namespace detail

// Warm start for the m = n + 2 walk at one pose: the edge cycles of the last few polygons found,
// most recent first. The next wrench's polygon usually has one of them (on the paper cell's
// acceleration cases: the previous one 61 % of the time, one of the last four 92 %), and proving
// that takes one dot product per bound line instead of a walk. When none does, the walk first runs
// over the most recent cycle's edges and the lines that cut its polygon (three misses in four on
// the paper cell), and a cycle found that way is proven the same way. A cycle keeps what the proof needs
// of the pose's lines (normals, the reciprocals of their crossings), so it only holds for the
// factorisation it came from: given to another solver, or after factor(), the hint starts empty.
// The answer never depends on the hint: edges that do not form the polygon are rejected and the
// walk runs. Holds no pointers; any hint may be passed to any solver (one per thread).
class PolygonHint {
 public:
  static constexpr int kCycles = 4;
  PolygonHint() noexcept;  // empty
  void clear();
  [[nodiscard]] bool empty() const;
  // How many solves a remembered cycle decided (hits) and how many needed the walk (misses).
  [[nodiscard]] std::uint32_t hits() const;
  [[nodiscard]] std::uint32_t misses() const;
  // Of the misses, how many a shorter walk decided: over the most recent cycle's edges and the
  // lines that cut its polygon, instead of every line.
  [[nodiscard]] std::uint32_t repairs() const;

 private:
  friend struct detail::HintAccess;
  alignas(detail::kPolygonHintAlignment) std::byte state_[detail::kPolygonHintBytes];
};

// W factored once per pose, then solved for many wrenches (the 64 acceleration cases of a pose).
class TensionSolver {
 public:
  TensionSolver() noexcept;  // not factored: solve() reports RankDeficient
  // Returns false when W is rank deficient: fewer than 6 cables, a zero-length chord (a zero
  // force column), non-finite entries, or rank W < 6 (then solve() reports RankDeficient).
  bool factor(const WrenchMatrix& w);
  // std::invalid_argument when the wrench or the limits are not finite or have the wrong size.
  // With a `hint` (the previous wrenches at this pose) the walk is warm-started and the hint
  // updated for the next call; the answer is the same.
  [[nodiscard]] TensionDistribution solve(const Vec6& wrench, const CableVector& tension_min,
                                          const CableVector& tension_max, PolygonHint* hint = nullptr) const;
  // solve()'s status, margin and conflict mask, bit for bit, without filling the tensions and
  // the polygon (the full feasibility report solves 9216 cases per configuration).
  [[nodiscard]] TensionSummary summarise(const Vec6& wrench, const CableVector& tension_min,
                                         const CableVector& tension_max, PolygonHint* hint = nullptr) const;
  // summarise() for many wrenches at this pose (the 64 acceleration cases): out[k] is
  // summarise(wrenches[k], ...)'s answer, bit for bit. Four wrenches at a time share each
  // remembered polygon's proof, in the lanes of one vector; whatever they do not settle goes to
  // summarise() in order, with the hint (a local one when `hint` is null). std::invalid_argument
  // as summarise() (out is then partly filled), or when out.size() != wrenches.size().
  void summarise(std::span<const Vec6> wrenches, const CableVector& tension_min,
                 const CableVector& tension_max, std::span<TensionSummary> out,
                 PolygonHint* hint = nullptr) const;
  // solve() for many wrenches the same way: out[k] is solve(wrenches[k], ...)'s distribution, bit
  // for bit, but for the vertices past its vertex_count (not written).
  void solve(std::span<const Vec6> wrenches, const CableVector& tension_min, const CableVector& tension_max,
             std::span<TensionDistribution> out, PolygonHint* hint = nullptr) const;
  // Only whether a feasible τ exists (faster: no centroid). Same answer as solve().feasible().
  [[nodiscard]] bool feasible(const Vec6& wrench, const CableVector& tension_min,
                              const CableVector& tension_max) const;
  [[nodiscard]] int cable_count() const { return cable_count_; }
  [[nodiscard]] bool full_rank() const { return full_rank_; }
  // W⁺ (m x 6): τ_p = W⁺ f.
  [[nodiscard]] const Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxCables, 6>& pseudo_inverse() const {
    return pseudo_inverse_;
  }
  // Orthonormal basis of ker W (m x (m - 6)).
  [[nodiscard]] const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxCables>&
  null_basis() const {
    return null_basis_;
  }

 private:
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxCables, 6> pseudo_inverse_;  // W⁺ (m x 6)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxCables> null_basis_;
  // m = n + 2: the bound lines in angular order, fixed per pose so that each wrench costs one
  // linear walk.
  alignas(detail::kBoundLinesAlignment) std::byte lines_[detail::kBoundLinesBytes];
  int cable_count_ = 0;
  int null_dimension_ = 0;
  bool full_rank_ = false;
  std::uint64_t id_ = 0;  // unique per factor() call: a PolygonHint's cycles hold for one only

  // The two span overloads above (Out = TensionSummary or TensionDistribution).
  template <class Out>
  void many(std::span<const Vec6> wrenches, const CableVector& tension_min, const CableVector& tension_max,
            std::span<Out> out, PolygonHint* hint) const;
};

// One call. For 8 cables a path of its own for a single wrench (one elimination of [W | f], the
// polygon by clipping: nothing is kept for other wrenches); the answer is TensionSolver::solve()'s
// to rounding, and whatever is degenerate, empty or rank deficient is left to the solver itself.
TensionDistribution distribute_tensions(const WrenchMatrix& w, const Vec6& wrench,
                                        const CableVector& tension_min, const CableVector& tension_max);

}  // namespace cablecell::compute
