// SPDX-License-Identifier: GPL-3.0-or-later
// The m = n + 2 distribution without a hint: the centroid of the walk's polygon and, when the
// polygon is empty, the least violation (the smallest widening of the limits, by the simplex
// method, confirmed or found by bisection).
#include "common.hpp"
#include "hint.hpp"
#include "paths.hpp"

#include <Eigen/LU>  // 3x3 inverse
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace cablecell::compute::detail {
namespace {

template <int M>
TensionDistribution rescaled_polygon_solve(const BoundLines& set, const CableVector& particular,
                                           PlaneView basis, const CableVector& tmin, const CableVector& tmax);

// The m = n + 2 distribution once the lines are known (the solver caches them per pose).
// M > 0 fixes the cable count at compile time (the solver's 8-cable path); 0 reads it from τ_p.
template <int M>
TensionDistribution polygon_solve(const BoundLines& set, const CableVector& particular, PlaneView basis,
                                  const CableVector& tmin, const CableVector& tmax,
                                  PolygonHint* hint = nullptr, std::uint64_t solver = 0) {
  const int m = M > 0 ? M : static_cast<int>(particular.size());
  const double tol = kTensionTolerance * limit_scale(tmin, tmax);
  std::array<double, kMaxCables> lower, upper;
  bool modest = true;  // every offset within kLargestOffset (false for one not finite)
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tmin[i] - particular[i];
    upper[static_cast<std::size_t>(i)] = tmax[i] - particular[i];
    modest = modest && std::abs(lower[static_cast<std::size_t>(i)]) <= kLargestOffset &&
             std::abs(upper[static_cast<std::size_t>(i)]) <= kLargestOffset;
  }
  if (!modest) return rescaled_polygon_solve<M>(set, particular, basis, tmin, tmax);
  std::array<double, kMaxLines> offset;
  Extent extent;
  WalkResult w;
  Polygon polygon;
  TensionDistribution result;
  result.tension.resize(m);
  auto tension_at = [&](const Vec2& lambda) {
    for (int i = 0; i < m; ++i)
      result.tension[i] = particular[i] + (basis(i, 0) * lambda.x() + basis(i, 1) * lambda.y());
  };

  std::array<double, 2 * kMaxCables + 1> slot;
  if (fill_slots(set, lower.data(), upper.data(), m, 0.0, slot.data(), extent, hint == nullptr) &&
      hinted_walk(set, solver, lower.data(), upper.data(), slot.data(), extent, hint, w)) {
    double area = 0;
    const Vec2 c = area_centroid(w.vertex.data(), w.count, area);
    tension_at(c);
    std::uint32_t violated = 0;
    result.margin = tension_margin(result.tension, tmin, tmax, tol, violated);
    if (violated == 0) {
      result.status = TensionStatus::Feasible;
      result.vertex_count = std::min<int>(w.count, static_cast<int>(result.vertices.size()));
      std::copy_n(w.vertex.begin(), result.vertex_count, result.vertices.begin());
      result.area = area;
      result.binding_mask = w.binding_mask;
      return result;
    }
  }
  // Empty (or numerically empty) polygon: widen every limit by δ and find the smallest δ that
  // makes it non-empty; the centroid of that sliver is the least-violating λ.
  auto nonempty = [&](double relax) {
    return line_offsets(set, lower.data(), upper.data(), m, relax, offset.data(), extent) &&
           walk(set, offset.data(), extent, w);
  };
  Vec2 best = Vec2::Zero();
  auto keep = [&]() {
    walk_polygon(set, w, polygon);
    double area = 0;
    best = area_centroid(polygon.vertices.data(), polygon.vertex_count, area);
  };
  if (nonempty(tol)) {
    // Degenerate polygon (a point or a segment) within the tolerance.
    keep();
    tension_at(best);
    std::uint32_t violated = 0;
    result.margin = tension_margin(result.tension, tmin, tmax, tol, violated);
    result.status = TensionStatus::Feasible;
    result.vertices[0] = best;
    result.vertex_count = 1;
    result.area = 0;
    result.binding_mask = polygon.binding_mask;
    return result;
  }
  double hi = 0;
  for (int i = 0; i < m; ++i) {
    hi = std::max({hi, lower[static_cast<std::size_t>(i)], -upper[static_cast<std::size_t>(i)]});
  }
  hi = hi * (1 + 1e-12) + tol;  // λ = 0 meets every limit widened by this much
  double lo = tol;
  // The linear program gives the smallest widening directly; two walks just above and below it
  // confirm it (the bisection's bracket, 0.25 tol wide), and the bisection only runs when they
  // do not (a widening off by rounding).
  bool kept = false;
  double least = 0;
  std::array<Vec2, kMaxCables> rows;  // constant cables' rows as zero: no λ moves them
  for (int i = 0; i < m; ++i) {
    rows[static_cast<std::size_t>(i)] =
        (set.constant & bit(i)) != 0 ? Vec2(0, 0) : Vec2(basis(i, 0), basis(i, 1));
  }
  if (least_widening(rows.data(), lower.data(), upper.data(), m, least)) {
    const double above = least + 0.124 * tol, below = least - 0.124 * tol;
    if (above < hi && nonempty(above)) {
      hi = above;
      keep();
      kept = true;
      if (below > lo) {
        if (nonempty(below)) {
          hi = below;
          keep();
        } else {
          lo = below;
        }
      }
    }
  }
  if (!kept && nonempty(hi)) keep();
  // A midpoint that is not strictly inside the bracket ends the bisection: far from the limits
  // (a wrench no cable can hold) adjacent doubles near the widening lie farther apart than
  // 0.25 tol, and the bracket cannot narrow further. Each step halves the bracket until then, so
  // it ends within the exponent range and 53 bits of steps (tol >= 1e-9 N).
  while (hi - lo > 0.25 * tol) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    if (nonempty(mid)) {
      hi = mid;
      keep();
    } else {
      lo = mid;
    }
  }
  tension_at(best);
  result.status = TensionStatus::Infeasible;
  result.margin = tension_margin(result.tension, tmin, tmax, tol, result.conflict_mask);
  return result;
}

// polygon_solve() of offsets beyond kLargestOffset: the same problem with every tension scaled
// down by a power of two (exactly), so that the largest offset is about 1 N, and the answer
// scaled back. The margin and the conflict mask are those of the tensions at full size.
template <int M>
TensionDistribution rescaled_polygon_solve(const BoundLines& set, const CableVector& particular,
                                           PlaneView basis, const CableVector& tmin,
                                           const CableVector& tmax) {
  double largest = 0;
  for (int i = 0; i < particular.size(); ++i) {
    largest = std::max({largest, std::abs(tmin[i] - particular[i]), std::abs(tmax[i] - particular[i])});
  }
  if (!std::isfinite(largest) || !particular.allFinite()) reject_overflow(particular);
  const double down = std::ldexp(1.0, -std::ilogb(largest));  // largest · down in [1, 2)
  const double up = 1.0 / down;
  const CableVector small_particular = particular * down, small_min = tmin * down, small_max = tmax * down;
  TensionDistribution result = polygon_solve<M>(set, small_particular, basis, small_min, small_max);
  result.tension *= up;
  for (int k = 0; k < result.vertex_count; ++k) result.vertices[static_cast<std::size_t>(k)] *= up;
  result.area *= up * up;
  std::uint32_t violated = 0;
  result.margin =
      tension_margin(result.tension, tmin, tmax, kTensionTolerance * limit_scale(tmin, tmax), violated);
  if (result.status == TensionStatus::Infeasible) result.conflict_mask = violated;
  return result;
}

}  // namespace

TensionDistribution walked_eight_cables(const BoundLines& set, std::uint64_t solver, const double* pinv,
                                        const double* basis, const Vec6& f, const CableVector& tmin,
                                        const CableVector& tmax, PolygonHint* hint) {
  CableVector particular(8);
  particular_solution<8>(pinv, 8, f, particular.data());
  return polygon_solve<8>(set, particular, PlaneView{basis, 8}, tmin, tmax, hint, solver);
}

bool least_widening(const Vec2* rows, const double* lower, const double* upper, int m, double& widening) {
  const int count = 2 * m;
  auto normal = [&](int k) {
    const double sign = k < m ? 1.0 : -1.0;
    const Vec2& n = rows[k < m ? k : k - m];
    return Vec3(sign * n.x(), sign * n.y(), -1.0);
  };
  auto bound = [&](int k) { return k < m ? upper[k] : -lower[k - m]; };
  // λ = 0 and δ the largest miss of τ_p: feasible, with that constraint active.
  Vec3 x(0, 0, -std::numeric_limits<double>::infinity());
  std::array<int, 3> active{};
  int active_count = 1;
  for (int k = 0; k < count; ++k) {
    if (-bound(k) > x.z()) x.z() = -bound(k), active[0] = k;
  }
  const Vec3 objective(0, 0, 1);
  auto optimal = [&] {
    widening = x.z();
    return std::isfinite(widening);
  };
  for (int iteration = 0; iteration < 8 * count; ++iteration) {
    Vec3 d = Vec3::Zero();
    if (active_count == 3) {
      Mat3 g;
      for (int r = 0; r < 3; ++r) g.row(r) = normal(active[static_cast<std::size_t>(r)]).transpose();
      const double determinant = g.determinant();
      const double size = g.cwiseAbs().maxCoeff();
      if (!(std::abs(determinant) > 1e-14 * size * size * size)) return false;
      const Mat3 inverse = g.inverse();
      const Vec3 mu = -inverse.transpose() * objective;  // objective = -Σ μ_k g_k
      // Bland: the lowest constraint index with a negative multiplier leaves.
      int leave = -1;
      for (int r = 0; r < 3; ++r) {
        if (mu[r] < -1e-12 &&
            (leave < 0 || active[static_cast<std::size_t>(r)] < active[static_cast<std::size_t>(leave)]))
          leave = r;
      }
      if (leave < 0) return optimal();
      d = -inverse.col(leave);  // keeps the other two active, leaves this one
      active[static_cast<std::size_t>(leave)] = active[2];
      active_count = 2;
    } else if (active_count == 2) {
      const Vec3 ga = normal(active[0]), gb = normal(active[1]);
      d = ga.cross(gb);
      const double along = objective.dot(d);
      if (std::abs(along) <= 1e-13 * d.norm()) {
        // The objective is in the span of the two normals: optimal unless a multiplier is negative.
        Eigen::Matrix<double, 3, 2> g2;
        g2 << ga, gb;
        const Eigen::Vector2d mu = -g2.colPivHouseholderQr().solve(objective);
        const int leave = mu[0] < -1e-12 ? 0 : (mu[1] < -1e-12 ? 1 : -1);
        if (leave < 0) return optimal();
        active[0] = active[static_cast<std::size_t>(1 - leave)];
        active_count = 1;
        continue;
      }
      if (along > 0) d = -d;
    } else {
      const Vec3 g = normal(active[0]);
      d = -(objective - (objective.dot(g) / g.squaredNorm()) * g);
      if (d.norm() <= 1e-13) return optimal();  // a constant cable's miss: nothing moves it
    }
    // Ratio test: the first constraint the step meets enters (Bland: the lowest index on ties).
    double step = std::numeric_limits<double>::infinity();
    int enter = -1;
    const double size = d.norm();
    for (int k = 0; k < count; ++k) {
      if (std::find(active.begin(), active.begin() + active_count, k) != active.begin() + active_count)
        continue;
      const Vec3 g = normal(k);
      const double rate = g.dot(d);
      if (!(rate > 1e-12 * g.norm() * size)) continue;
      const double t = std::max(0.0, (bound(k) - g.dot(x)) / rate);
      if (t < step) step = t, enter = k;
    }
    if (enter < 0) return false;  // unbounded: cannot happen for strips, bail out
    x += step * d;
    active[static_cast<std::size_t>(active_count++)] = enter;
  }
  return false;
}

TensionDistribution polygon_distribution(const CableVector& particular, const PlaneBasis& basis,
                                         const CableVector& tension_min, const CableVector& tension_max) {
  const int m = static_cast<int>(particular.size());
  check_inputs(m, Vec6::Zero(), tension_min, tension_max);
  std::array<Vec2, kMaxCables> rows;
  rows.fill(Vec2::Zero());  // Eigen leaves a Vec2 unset; GCC cannot see that m rows are filled
  for (int i = 0; i < m; ++i) rows[static_cast<std::size_t>(i)] = basis.row(i).transpose();
  BoundLines set;
  build_lines(rows.data(), m, set);
  return polygon_solve<0>(set, particular, PlaneView{basis.data(), m}, tension_min, tension_max);
}

}  // namespace cablecell::compute::detail
