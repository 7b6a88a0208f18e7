// SPDX-License-Identifier: GPL-3.0-or-later
// TensionSolver: W factored once per pose, then solved for many wrenches; the entry points pick
// the warm start, the walk, the vector lanes or the general method.
#include "common.hpp"
#include "hint.hpp"
#include "paths.hpp"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace cablecell::compute {

using namespace detail;  // the parts of the solver, compute/src/tension/*.hpp

const char* to_string(TensionStatus status) {
  switch (status) {
    case TensionStatus::Feasible:
      return "feasible";
    case TensionStatus::Infeasible:
      return "infeasible";
    case TensionStatus::RankDeficient:
      return "rank-deficient";
  }
  return "unknown";
}

namespace detail {

[[noreturn]] void reject_inputs(int m, const Vec6& wrench, const CableVector& tmin, const CableVector& tmax) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("tension distribution: " + what); };
  if (tmin.size() != m || tmax.size() != m) {
    fail("the limits have " + std::to_string(tmin.size()) + " and " + std::to_string(tmax.size()) +
         " entries for " + std::to_string(m) + " cables");
  }
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(wrench[i])) fail("wrench[" + std::to_string(i) + "] = " + std::to_string(wrench[i]));
  }
  for (int i = 0; i < m; ++i) {
    if (!std::isfinite(tmin[i])) fail("tension_min[" + std::to_string(i) + "] = " + std::to_string(tmin[i]));
    if (!std::isfinite(tmax[i])) fail("tension_max[" + std::to_string(i) + "] = " + std::to_string(tmax[i]));
  }
  throw std::invalid_argument("tension distribution: inputs rejected");  // not reached
}

[[noreturn]] void reject_overflow(const CableVector& particular) {
  int i = 0;
  while (i + 1 < particular.size() && std::isfinite(particular[i])) ++i;
  throw std::invalid_argument("tension distribution: the wrench is too large: tension " + std::to_string(i) +
                              " of W⁺ f = " + std::to_string(particular[i]));
}

}  // namespace detail

TensionSolver::TensionSolver() noexcept { ::new (static_cast<void*>(lines_)) detail::BoundLines; }

bool TensionSolver::factor(const WrenchMatrix& w) {
  BoundLines& lines = bound_lines(lines_);
  // Relaxed: the value only has to differ from every other factor() call's.
  static std::atomic<std::uint64_t> factorisations{0};
  id_ = factorisations.fetch_add(1, std::memory_order_relaxed) + 1;
  const int m = static_cast<int>(w.cols());
  cable_count_ = m;
  null_dimension_ = m - 6;
  full_rank_ = false;
  lines.count = 0;
  if (m != 8 && !usable_wrench_matrix(w)) return false;
  pseudo_inverse_.resize(m, 6);
  null_basis_.resize(m, null_dimension_);
  std::array<Vec2, kMaxCables> rows;
  const bool ok = m == 8 ? factor_eight_cables(w, pseudo_inverse_.data(), null_basis_.data(), rows)
                         : factor_wrench_matrix(w, pseudo_inverse_.data(), null_basis_.data(), rows);
  if (!ok) return false;
  if (null_dimension_ == 2) build_lines(rows.data(), m, lines);
  full_rank_ = true;
  return true;
}

TensionDistribution TensionSolver::solve(const Vec6& wrench, const CableVector& tension_min,
                                         const CableVector& tension_max, PolygonHint* hint) const {
  const BoundLines& lines = bound_lines(lines_);
  // m = 8 (the only cable count with a 2-D null space) from a remembered polygon or the walk; it
  // checks the inputs itself and leaves anything it does not decide to the code below (with the
  // hint only if it did not use it: the answer is the same without).
  PolygonHint* walk_hint = hint;
  if (null_dimension_ == 2 && full_rank_ && hint != nullptr) {
    HintedAnswer answer;
    if (hinted_eight_cables(lines, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
                            tension_max, *hint, answer))
      return feasible_distribution(answer);
    if (answer.tried) walk_hint = nullptr;
  }
  check_inputs(cable_count_, wrench, tension_min, tension_max);
  if (!full_rank_) {
    TensionDistribution result;
    result.status = TensionStatus::RankDeficient;
    result.tension = CableVector::Zero(cable_count_);
    result.margin = -std::numeric_limits<double>::infinity();
    return result;
  }
  if (null_dimension_ == 2) {
    return walked_eight_cables(lines, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
                               tension_max, walk_hint);
  }
  CableVector particular(cable_count_);
  particular_solution<0>(pseudo_inverse_.data(), cable_count_, wrench, particular.data());
  return detail::nearest_distribution(particular, null_basis_, tension_min, tension_max);
}

TensionSummary TensionSolver::summarise(const Vec6& wrench, const CableVector& tension_min,
                                        const CableVector& tension_max, PolygonHint* hint) const {
  const BoundLines& lines = bound_lines(lines_);
  auto from_solve = [&] {
    const TensionDistribution d = solve(wrench, tension_min, tension_max, hint);
    return TensionSummary{d.status, d.conflict_mask, d.margin};
  };
  if (null_dimension_ != 2 || !full_rank_) return from_solve();
  if (hint != nullptr) {
    HintedAnswer answer;
    if (hinted_eight_cables(lines, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
                            tension_max, *hint, answer))
      return TensionSummary{TensionStatus::Feasible, 0, answer.margin};
    check_inputs(cable_count_, wrench, tension_min, tension_max);
    const TensionDistribution d =
        walked_eight_cables(lines, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
                            tension_max, answer.tried ? nullptr : hint);
    return TensionSummary{d.status, d.conflict_mask, d.margin};
  }
  check_inputs(cable_count_, wrench, tension_min, tension_max);
  // polygon_solve<8>'s first path with the same arithmetic in the same order; everything else
  // (degenerate or empty polygons, a centroid outside the limits) is left to solve().
  constexpr int m = 8;
  std::array<double, m> particular;
  particular_solution<m>(pseudo_inverse_.data(), m, wrench, particular.data());
  std::array<double, kMaxCables> lower, upper;
  bool modest = true;  // offsets beyond kLargestOffset are polygon_solve()'s, through solve()
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tension_min[i] - particular[static_cast<std::size_t>(i)];
    upper[static_cast<std::size_t>(i)] = tension_max[i] - particular[static_cast<std::size_t>(i)];
    modest = modest && std::abs(lower[static_cast<std::size_t>(i)]) <= kLargestOffset &&
             std::abs(upper[static_cast<std::size_t>(i)]) <= kLargestOffset;
  }
  if (!modest) return from_solve();
  std::array<double, 2 * m + 1> slot;
  Extent extent;
  WalkResult w;
  if (!fill_slots(lines, lower.data(), upper.data(), m, 0.0, slot.data(), extent) ||
      !hinted_walk(lines, id_, lower.data(), upper.data(), slot.data(), extent, nullptr, w))
    return from_solve();
  double area = 0;
  const Vec2 c = area_centroid(w.vertex.data(), w.count, area);
  const PlaneView basis{null_basis_.data(), m};
  double margin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i) {
    const double tau = particular[static_cast<std::size_t>(i)] + (basis(i, 0) * c.x() + basis(i, 1) * c.y());
    margin = std::min(margin, std::min(tau - tension_min[i], tension_max[i] - tau));
  }
  // A slack below -tol (solve()'s violation test) needs margin < 0: the tolerance only then.
  if (margin < 0 && margin < -kTensionTolerance * limit_scale(tension_min, tension_max)) return from_solve();
  return TensionSummary{TensionStatus::Feasible, 0, margin};
}

template <class Out>
void TensionSolver::many(std::span<const Vec6> wrenches, const CableVector& tension_min,
                         const CableVector& tension_max, std::span<Out> out, PolygonHint* hint) const {
  const BoundLines& lines = bound_lines(lines_);
  if (out.size() != wrenches.size()) {
    throw std::invalid_argument(
        "tension " + std::string(std::is_same_v<Out, TensionSummary> ? "summaries" : "distributions") + ": " +
        std::to_string(out.size()) + " places for " + std::to_string(wrenches.size()) + " wrenches");
  }
  if (hint == nullptr) {
    PolygonHint local;
    many(wrenches, tension_min, tension_max, out, &local);
    return;
  }
  constexpr int m = 8;
  // Only what hinted_eight_cables() serves goes to the lanes; the rest one by one.
  if (null_dimension_ != 2 || !full_rank_ || lines.constant != 0 || lines.box_a < 0 ||
      tension_min.size() != m || tension_max.size() != m) {
    for (std::size_t k = 0; k < wrenches.size(); ++k)
      out[k] = one_wrench<Out>(*this, wrenches[k], tension_min, tension_max, hint);
    return;
  }
  many_eight_cables<Out>(*this, lines, id_, pseudo_inverse_.data(), null_basis_.data(), wrenches, tension_min,
                         tension_max, out, *hint);
}

void TensionSolver::summarise(std::span<const Vec6> wrenches, const CableVector& tension_min,
                              const CableVector& tension_max, std::span<TensionSummary> out,
                              PolygonHint* hint) const {
  many(wrenches, tension_min, tension_max, out, hint);
}

void TensionSolver::solve(std::span<const Vec6> wrenches, const CableVector& tension_min,
                          const CableVector& tension_max, std::span<TensionDistribution> out,
                          PolygonHint* hint) const {
  many(wrenches, tension_min, tension_max, out, hint);
}

bool TensionSolver::feasible(const Vec6& wrench, const CableVector& tension_min,
                             const CableVector& tension_max) const {
  const BoundLines& lines = bound_lines(lines_);
  if (null_dimension_ != 2 || !full_rank_) return solve(wrench, tension_min, tension_max).feasible();
  check_inputs(cable_count_, wrench, tension_min, tension_max);
  constexpr int m = 8;  // the only cable count with a 2-D null space
  const double tol = kTensionTolerance * limit_scale(tension_min, tension_max);
  std::array<double, m> particular;
  particular_solution<m>(pseudo_inverse_.data(), m, wrench, particular.data());
  std::array<double, kMaxCables> lower, upper;
  bool inside = true;  // τ_p itself within the limits: feasible without a walk
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tension_min[i] - particular[static_cast<std::size_t>(i)];
    upper[static_cast<std::size_t>(i)] = tension_max[i] - particular[static_cast<std::size_t>(i)];
    inside = inside && lower[static_cast<std::size_t>(i)] <= 0 && upper[static_cast<std::size_t>(i)] >= 0;
  }
  if (inside) return true;
  // solve() calls a polygon feasible when it is non-empty with the limits widened by the
  // tolerance; the same test here keeps the two answers identical.
  std::array<double, kMaxLines> offset;
  Extent extent;
  WalkResult w;
  return line_offsets(lines, lower.data(), upper.data(), m, tol, offset.data(), extent) &&
         walk(lines, offset.data(), extent, w);
}

}  // namespace cablecell::compute
