// SPDX-License-Identifier: GPL-3.0-or-later
// The general method for any m >= 6: the feasible τ nearest to the middle of the limits (a dual
// active-set QP), and the least uniform widening of the limits when there is none.
#include "common.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace cablecell::compute::detail {
namespace {

// Projection of x0 onto {x : C_jᵀ x >= b_j} (identity Hessian) by the dual active-set method
// of Goldfarb & Idnani: it starts from the unconstrained minimum and adds violated constraints,
// so it proves infeasibility (a constraint implied violated by the active ones) without a
// phase 1. k <= 10 unknowns, at most 2m constraints.
struct DualActiveSet {
  int k = 0;
  int constraint_count = 0;
  std::array<VecK, 2 * kMaxCables> normal;
  std::array<double, 2 * kMaxCables> bound{};
  double tol = 0;

  VecK x;
  std::array<int, kMaxCables> active{};
  std::array<double, kMaxCables> multiplier{};
  int q = 0;
  NullBasis basis_q;  // k x q, orthonormal columns spanning the active normals
  NullBasis r;        // q x q upper triangular, active normals = basis_q · r

  void refactor() {
    basis_q.resize(k, q);
    r.setZero(q, q);
    for (int c = 0; c < q; ++c) {
      VecK v = normal[static_cast<std::size_t>(active[static_cast<std::size_t>(c)])];
      for (int pass = 0; pass < 2; ++pass) {
        for (int i = 0; i < c; ++i) {
          const double h = basis_q.col(i).dot(v);
          r(i, c) += h;
          v -= h * basis_q.col(i);
        }
      }
      r(c, c) = v.norm();
      basis_q.col(c) = v / r(c, c);
    }
  }

  void drop(int position) {
    for (int i = position; i + 1 < q; ++i) {
      active[static_cast<std::size_t>(i)] = active[static_cast<std::size_t>(i + 1)];
      multiplier[static_cast<std::size_t>(i)] = multiplier[static_cast<std::size_t>(i + 1)];
    }
    --q;
    refactor();
  }

  // Returns true when feasible (x then holds the projection); false with `certificate` the
  // constraints that cannot hold together.
  bool run(const VecK& x0, std::uint64_t& certificate) {
    x = x0;
    q = 0;
    refactor();
    const int max_iterations = 20 * (constraint_count + 1);
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      int p = -1;
      double sp = -tol;
      for (int j = 0; j < constraint_count; ++j) {
        const double s = normal[static_cast<std::size_t>(j)].dot(x) - bound[static_cast<std::size_t>(j)];
        if (s < sp) sp = s, p = j;
      }
      if (p < 0) return true;
      const VecK& np = normal[static_cast<std::size_t>(p)];
      double up = 0;
      for (int inner = 0; inner < max_iterations; ++inner) {
        VecK d1 = basis_q.transpose() * np;
        VecK z = np - basis_q * d1;
        const VecK d1b = basis_q.transpose() * z;
        z -= basis_q * d1b;
        d1 += d1b;
        VecK rr = r.topLeftCorner(q, q).triangularView<Eigen::Upper>().solve(d1);
        double t1 = std::numeric_limits<double>::infinity();
        int l = -1;
        for (int i = 0; i < q; ++i) {
          if (rr[i] > 1e-14) {
            const double t = multiplier[static_cast<std::size_t>(i)] / rr[i];
            if (t < t1) t1 = t, l = i;
          }
        }
        const double zz = z.dot(np);
        const double t2 = zz > 1e-20 * np.squaredNorm() ? -sp / zz : std::numeric_limits<double>::infinity();
        if (l < 0 && !std::isfinite(t2)) {
          certificate = std::uint64_t{1} << static_cast<unsigned>(p);
          for (int i = 0; i < q; ++i) {
            if (rr[i] < 0)
              certificate |= std::uint64_t{1} << static_cast<unsigned>(active[static_cast<std::size_t>(i)]);
          }
          return false;
        }
        if (!std::isfinite(t2)) {
          for (int i = 0; i < q; ++i) multiplier[static_cast<std::size_t>(i)] -= t1 * rr[i];
          up += t1;
          drop(l);
          continue;
        }
        const double t = std::min(t1, t2);
        x += t * z;
        for (int i = 0; i < q; ++i) multiplier[static_cast<std::size_t>(i)] -= t * rr[i];
        up += t;
        if (t2 <= t1) {
          active[static_cast<std::size_t>(q)] = p;
          multiplier[static_cast<std::size_t>(q)] = up;
          ++q;
          refactor();
          break;
        }
        drop(l);
        sp = np.dot(x) - bound[static_cast<std::size_t>(p)];
        if (sp >= -tol) break;
      }
    }
    // Not converged (never seen): accept x only if it meets every constraint.
    for (int j = 0; j < constraint_count; ++j) {
      if (normal[static_cast<std::size_t>(j)].dot(x) - bound[static_cast<std::size_t>(j)] < -tol) {
        certificate = 0;
        return false;
      }
    }
    return true;
  }
};

}  // namespace

TensionDistribution nearest_distribution(const CableVector& particular, const NullBasis& basis,
                                         const CableVector& tmin, const CableVector& tmax) {
  const int m = static_cast<int>(particular.size());
  const int k = static_cast<int>(basis.cols());
  check_inputs(m, Vec6::Zero(), tmin, tmax);
  if (!particular.allFinite()) reject_overflow(particular);
  const double tol = kTensionTolerance * limit_scale(tmin, tmax);
  TensionDistribution result;

  std::array<double, kMaxCables> lower, upper;
  std::uint32_t constant = 0;
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tmin[i] - particular[i];
    upper[static_cast<std::size_t>(i)] = tmax[i] - particular[i];
    if (!(basis.row(i).norm() > kNegligibleRow)) constant |= bit(i);
  }
  DualActiveSet qp;
  qp.k = k;
  qp.tol = tol;
  std::array<int, 2 * kMaxCables> owner{};
  auto setup = [&](double relax) {
    qp.constraint_count = 0;
    for (int i = 0; i < m; ++i) {
      if (constant & bit(i)) continue;
      const VecK row = basis.row(i).transpose();
      owner[static_cast<std::size_t>(qp.constraint_count)] = i;
      qp.normal[static_cast<std::size_t>(qp.constraint_count)] = row;  // n_i·λ >= lower_i - δ
      qp.bound[static_cast<std::size_t>(qp.constraint_count++)] = lower[static_cast<std::size_t>(i)] - relax;
      owner[static_cast<std::size_t>(qp.constraint_count)] = i;
      qp.normal[static_cast<std::size_t>(qp.constraint_count)] = -row;  // -n_i·λ >= -(upper_i + δ)
      qp.bound[static_cast<std::size_t>(qp.constraint_count++)] =
          -(upper[static_cast<std::size_t>(i)] + relax);
    }
  };
  double constant_miss = 0;
  for (int i = 0; i < m; ++i) {
    if (constant & bit(i)) {
      constant_miss =
          std::max({constant_miss, lower[static_cast<std::size_t>(i)], -upper[static_cast<std::size_t>(i)]});
    }
  }
  const VecK x0 = basis.transpose() * (0.5 * (tmin + tmax) - particular);
  std::uint64_t certificate = 0;
  auto tension_at = [&](const VecK& lambda) {
    result.tension = particular;
    if (k > 0) result.tension.noalias() += basis * lambda;
  };

  setup(0.0);
  if (constant_miss <= tol && qp.run(x0, certificate)) {
    tension_at(qp.x);
    std::uint32_t violated = 0;
    result.margin = tension_margin(result.tension, tmin, tmax, tol, violated);
    for (int i = 0; i < qp.q; ++i)
      result.binding_mask |= bit(owner[static_cast<std::size_t>(qp.active[static_cast<std::size_t>(i)])]);
    for (int i = 0; i < m; ++i) {
      const double slack = std::min(result.tension[i] - tmin[i], tmax[i] - result.tension[i]);
      if ((constant & bit(i)) && slack <= tol) result.binding_mask |= bit(i);
    }
    if (violated == 0) {
      result.status = TensionStatus::Feasible;
      return result;
    }
  }
  // Smallest uniform widening δ of the limits that admits a tension (bisection on δ).
  double hi = 0;
  for (int i = 0; i < m; ++i) {
    hi = std::max({hi, lower[static_cast<std::size_t>(i)], -upper[static_cast<std::size_t>(i)]});
  }
  hi = hi * (1 + 1e-12) + tol;
  double lo = std::max(tol, constant_miss - tol);
  VecK best = VecK::Zero(k);
  setup(hi);
  if (qp.run(x0, certificate)) best = qp.x;
  // As polygon_solve()'s bisection: it ends when the bracket reaches the spacing of the doubles
  // near the widening, which far from the limits is wider than 0.25 tol.
  while (hi - lo > 0.25 * tol) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    setup(mid);
    if (mid >= constant_miss && qp.run(x0, certificate)) {
      hi = mid;
      best = qp.x;
    } else {
      lo = mid;
    }
  }
  tension_at(best);
  result.binding_mask = 0;
  result.status = TensionStatus::Infeasible;
  result.margin = tension_margin(result.tension, tmin, tmax, tol, result.conflict_mask);
  return result;
}

}  // namespace cablecell::compute::detail
