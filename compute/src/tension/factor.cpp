// SPDX-License-Identifier: GPL-3.0-or-later
// W factored once per pose: W⁺, an orthonormal basis N of ker W, and for 8 cables the rows of N
// for the walk's bound lines.
#include "elimination.hpp"
#include "paths.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace cablecell::compute::detail {

// Gauss-Jordan with complete pivoting: E W P = [I C], so W1⁻¹ = E for the 6 pivot columns and
// the null space is P [-C; I]. Then an orthonormal N (Gram-Schmidt) and W⁺ = (I - N Nᵀ) E.
// Hand-written rather than Eigen's FullPivLU + CompleteOrthogonalDecomposition: on a 6 x 8 block
// those cost several times the arithmetic (dynamic blocks, heap-free but generic); the tests
// compare N and W⁺ with Eigen's. Any m; 8 cables take factor_eight_cables() below.
bool factor_wrench_matrix(const WrenchMatrix& w, double* pinv, double* null,
                          std::array<Vec2, kMaxCables>& rows) {
  constexpr int kCap = kMaxCables;
  const int m = static_cast<int>(w.cols());
  const int nk = m - 6;
  double a[6][static_cast<std::size_t>(kCap)];
  double e[6][6] = {};
  double largest = 0;
  for (int r = 0; r < 6; ++r) {
    e[r][r] = 1;
    for (int c = 0; c < m; ++c) {
      a[r][c] = w(r, c);
      largest = std::max(largest, std::abs(a[r][c]));
    }
  }
  std::array<int, static_cast<std::size_t>(kCap)> perm{};
  for (int i = 0; i < m; ++i) perm[static_cast<std::size_t>(i)] = i;
  for (int k = 0; k < 6; ++k) {
    // The largest |a_rc| first (branch-free), then its first position in row-major order.
    double pivot = 0;
    for (int r = k; r < 6; ++r) {
      for (int c = k; c < m; ++c) pivot = std::max(pivot, std::abs(a[r][c]));
    }
    if (!(pivot > kRankThreshold * largest)) return false;
    int row = k, col = k;
    for (int r = k, found = 0; r < 6 && !found; ++r) {
      for (int c = k; c < m; ++c) {
        if (std::abs(a[r][c]) == pivot) {
          row = r, col = c, found = 1;
          break;
        }
      }
    }
    if (row != k) {
      for (int c = 0; c < m; ++c) std::swap(a[k][c], a[row][c]);
      for (int c = 0; c < 6; ++c) std::swap(e[k][c], e[row][c]);
    }
    if (col != k) {
      for (int r = 0; r < 6; ++r) std::swap(a[r][k], a[r][col]);
      std::swap(perm[static_cast<std::size_t>(k)], perm[static_cast<std::size_t>(col)]);
    }
    const double inv = 1.0 / a[k][k];
    for (int c = k; c < m; ++c) a[k][c] *= inv;
    for (int c = 0; c < 6; ++c) e[k][c] *= inv;
    for (int i = 0; i < 6; ++i) {
      if (i == k) continue;
      const double factor = a[i][k];
      for (int c = k; c < m; ++c) a[i][c] -= factor * a[k][c];
      for (int c = 0; c < 6; ++c) e[i][c] -= factor * e[k][c];
    }
  }
  // Column-major, leading dimension m (the layout of the solver's Eigen matrices).
  for (int j = 0; j < 6; ++j) {
    for (int c = 0; c < 6; ++c) pinv[perm[static_cast<std::size_t>(j)] + c * m] = e[j][c];
  }
  for (int j = 6; j < m; ++j) {
    for (int c = 0; c < 6; ++c) pinv[perm[static_cast<std::size_t>(j)] + c * m] = 0.0;
  }
  for (int c = 0; c < nk; ++c) {
    double* col = null + c * m;
    for (int j = 0; j < 6; ++j) col[perm[static_cast<std::size_t>(j)]] = -a[j][6 + c];
    for (int j = 6; j < m; ++j) col[perm[static_cast<std::size_t>(j)]] = j == 6 + c ? 1.0 : 0.0;
  }
  // Orthonormalise (Gram-Schmidt, twice is enough): the centroid does not depend on the basis,
  // but the walk's conditioning and the QP's identity Hessian do.
  for (int c = 0; c < nk; ++c) {
    double* col = null + c * m;
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < c; ++j) {
        const double* other = null + j * m;
        double dot = 0;
        for (int i = 0; i < m; ++i) dot += other[i] * col[i];
        for (int i = 0; i < m; ++i) col[i] -= dot * other[i];
      }
    }
    double norm2 = 0;
    for (int i = 0; i < m; ++i) norm2 += col[i] * col[i];
    const double scale = 1.0 / std::sqrt(norm2);
    for (int i = 0; i < m; ++i) col[i] *= scale;
  }
  // W⁺ = (I - N Nᵀ) G for any right inverse G: the minimum-norm solution.
  for (int c = 0; c < nk; ++c) {
    const double* col = null + c * m;
    double projection[6] = {};
    for (int j = 0; j < 6; ++j) {
      for (int i = 0; i < m; ++i) projection[j] += col[i] * pinv[i + j * m];
    }
    for (int j = 0; j < 6; ++j) {
      for (int i = 0; i < m; ++i) pinv[i + j * m] -= col[i] * projection[j];
    }
  }
  if (nk == 2) {
    for (int i = 0; i < m; ++i) rows[static_cast<std::size_t>(i)] = Vec2(null[i], null[i + m]);
  }
  return true;
}

// The 8-cable factor, the one the performance set and the trajectories call millions of times:
// the same Gauss-Jordan with complete pivoting as factor_wrench_matrix on rows [W_r | e_r], then
// N and W⁺. The tests compare N and W⁺ with Eigen's decompositions, as for the generic code.
bool factor_eight_cables(const WrenchMatrix& w, double* pinv, double* null,
                         std::array<Vec2, kMaxCables>& rows) {
  constexpr int m = 8;
  EightCableElimination<7> e;  // columns 0-7 hold W, 8-13 E
  auto load = [&](EightCableElimination<7>& target) {
    load_wrench_matrix(w, target);
    for (int r = 0; r < 6; ++r) {
      for (int j = 4; j < 7; ++j)
        target.a[r][j] = Lanes{2 * (j - 4) == r ? 1.0 : 0.0, 2 * (j - 4) + 1 == r ? 1.0 : 0.0};
    }
  };
  load(e);
  // W is checked as loaded, as the single-wrench path checks it.
  if (!e.usable_as_loaded() || !e.eliminate(load, true)) return false;
  // Right inverse G (row column[k] = row row[k] of E, the others 0), column-major, leading
  // dimension 8.
  for (int i = 0; i < 6 * m; ++i) pinv[i] = 0.0;
  for (int k = 0; k < 6; ++k) {
    for (int c = 0; c < 6; ++c) pinv[e.column[k] + c * m] = e.entry(e.row[k], m + c);
  }
  double* n0 = null;
  double* n1 = null + m;
  e.null_basis(n0, n1);
  // W⁺ = (I - N Nᵀ) G: the minimum-norm right inverse.
  Lanes u0[4], u1[4];
  for (int j = 0; j < 4; ++j)
    u0[j] = Lanes{n0[2 * j], n0[2 * j + 1]}, u1[j] = Lanes{n1[2 * j], n1[2 * j + 1]};
  for (int c = 0; c < 6; ++c) {
    double* g = pinv + c * m;
    Lanes col[4];
    Lanes d0 = {0, 0}, d1 = {0, 0};
    for (int j = 0; j < 4; ++j) {
      col[j] = Lanes{g[2 * j], g[2 * j + 1]};
      d0 += u0[j] * col[j], d1 += u1[j] * col[j];
    }
    const double p0 = d0[0] + d0[1], p1 = d1[0] + d1[1];
    for (int j = 0; j < 4; ++j) {
      const Lanes projected = col[j] - (u0[j] * p0 + u1[j] * p1);
      g[2 * j] = projected[0], g[2 * j + 1] = projected[1];
    }
  }
  for (int i = 0; i < m; ++i) rows[static_cast<std::size_t>(i)] = Vec2(n0[i], n1[i]);
  return true;
}

}  // namespace cablecell::compute::detail
