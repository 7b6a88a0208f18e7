// SPDX-License-Identifier: GPL-3.0-or-later
// The solver's paths for 8 cables that more than one file takes: the warm start of one wrench,
// the walk after it, the vector lanes of many wrenches, and the two factorisations.
#pragma once

#include "common.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <type_traits>

namespace cablecell::compute::detail {

// solve()'s first path for 8 cables with a hint: the polygon from a remembered cycle or, after a
// miss, from the walk (hinted_walk(), which keeps the new cycle), and a centroid that meets the
// limits. The same arithmetic as fill_slots() and polygon_solve(), two cables at a time, so the
// answer is theirs bit for bit. Returns false when the polygon is empty or its centroid misses
// the limits (`tried`: the hint has counted the miss), and before trying (`tried` false) when a
// cable is constant or an input is unusable: polygon_solve() then decides, without the hint.
// `missed`: the caller has tried the hint's cycles itself (the lanes of summarise() for many
// wrenches) and none formed the polygon, so the walk runs at once and the miss is counted here.
struct HintedAnswer {
  bool tried = false;  // the hint's cycles were tried (and counted)
  WalkResult w;
  alignas(16) std::array<double, 8> tension;
  double area = 0;
  double margin = 0;
};

bool hinted_eight_cables(const BoundLines& set, std::uint64_t solver, const double* pinv, const double* basis,
                         const Vec6& f, const CableVector& tmin, const CableVector& tmax, PolygonHint& hint,
                         HintedAnswer& out, bool missed = false);

// hinted_eight_cables() once τ_p, the offsets by slot (the box in the last) and the tolerance are known.
bool hinted_polygon(const BoundLines& set, std::uint64_t solver, const double* basis,
                    const double* particular, const double* lower, const double* upper, const double* slot,
                    double tolerance, const CableVector& tmin, const CableVector& tmax, PolygonHint& hint,
                    HintedAnswer& out, bool missed);

// Built in place in the caller's return value (a prvalue: no copy of the 700-byte result).
inline TensionDistribution feasible_distribution(const HintedAnswer& answer) {
  TensionDistribution result;
  result.status = TensionStatus::Feasible;
  result.tension = Eigen::Map<const Eigen::Matrix<double, 8, 1>>(answer.tension.data());
  result.margin = answer.margin;
  result.vertex_count = answer.w.count;
  std::copy_n(answer.w.vertex.begin(), answer.w.count, result.vertices.begin());
  result.area = answer.area;
  result.binding_mask = answer.w.binding_mask;
  return result;
}

// The 8-cable solve when the hinted path did not answer: τ_p, then the walk, and the least
// violation when the polygon is empty.
TensionDistribution walked_eight_cables(const BoundLines& set, std::uint64_t solver, const double* pinv,
                                        const double* basis, const Vec6& f, const CableVector& tmin,
                                        const CableVector& tmax, PolygonHint* hint);

// TensionSolver::solve() (Out = TensionDistribution) or summarise() (TensionSummary) of one wrench.
template <class Out>
Out one_wrench(const TensionSolver& solver, const Vec6& wrench, const CableVector& tension_min,
               const CableVector& tension_max, PolygonHint* hint) {
  if constexpr (std::is_same_v<Out, TensionDistribution>) {
    return solver.solve(wrench, tension_min, tension_max, hint);
  } else {
    return solver.summarise(wrench, tension_min, tension_max, hint);
  }
}

// TensionSolver::solve() (Out = TensionDistribution) or summarise() (TensionSummary) of many
// wrenches at one 8-cable pose, four at a time in the lanes; what the lanes leave goes one by one.
template <class Out>
void many_eight_cables(const TensionSolver& solver, const BoundLines& lines, std::uint64_t id,
                       const double* pinv, const double* basis, std::span<const Vec6> wrenches,
                       const CableVector& tension_min, const CableVector& tension_max, std::span<Out> out,
                       PolygonHint& h);

// Gauss-Jordan with complete pivoting for any m (W⁺ and N column-major, leading dimension m, and
// the rows of N when m = 8); factor_eight_cables() the same for 8 cables, in vector lanes. False
// when rank W < 6.
bool factor_wrench_matrix(const WrenchMatrix& w, double* pinv, double* null,
                          std::array<Vec2, kMaxCables>& rows);
bool factor_eight_cables(const WrenchMatrix& w, double* pinv, double* null,
                         std::array<Vec2, kMaxCables>& rows);

}  // namespace cablecell::compute::detail
