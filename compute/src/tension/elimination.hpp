// SPDX-License-Identifier: GPL-3.0-or-later
// Gauss-Jordan elimination of the 8-cable W in vector lanes, shared by the solver's factor and
// the one-wrench path of distribute_tensions().
#pragma once

#include "common.hpp"

#include <bit>
#include <cmath>

namespace cablecell::compute::detail {

// u · v for 8 entries in four lane pairs, summed as a tree.
inline double dot_of_eight(const Lanes* u, const Lanes* v) {
  return lane_sum((u[0] * v[0] + u[1] * v[1]) + (u[2] * v[2] + u[3] * v[3]));
}

// Gram-Schmidt of an 8-entry column b1 against b0 (four lane pairs each), twice: b1 = orthogonal +
// along · b0 with orthogonal ⊥ b0.
struct SecondColumn {
  double squared_b0 = 0;  // |b0|²
  double along = 0;
  Lanes orthogonal[4];
};
inline SecondColumn orthogonalise(const Lanes* b0, const Lanes* b1) {
  SecondColumn out;
  out.squared_b0 = dot_of_eight(b0, b0);
  const double inverse = 1.0 / out.squared_b0;
  for (int j = 0; j < 4; ++j) out.orthogonal[j] = b1[j];
  for (int pass = 0; pass < 2; ++pass) {
    const double d = dot_of_eight(b0, out.orthogonal) * inverse;
    out.along += d;
    for (int j = 0; j < 4; ++j) out.orthogonal[j] -= Lanes{d, d} * b0[j];
  }
  return out;
}

// Gauss-Jordan over the first 8 columns (W) of six rows of P lane pairs, partial pivoting first
// and complete pivoting when that does not do; the columns after W (E, or a wrench) are carried
// along. The pivots are recorded instead of swapped, so nothing moves in memory (the single-wrench
// forward steps, which run six fixed steps, move the pivot row instead); the W part comes out the
// same whatever is carried. eliminate() returns false when rank W < 6; else pivot k is at
// (row[k], column[k]) and `free` holds the two other columns.
template <int P>
struct EightCableElimination {
  Lanes a[6][static_cast<std::size_t>(P)];  // entry (r, c) is a[r][c / 2][c % 2]
  int row[6], column[6], free[2];

  [[nodiscard]] double entry(int r, int c) const { return a[r][c / 2][c % 2]; }

  // max |W_ij| over the first 8 columns, as loaded.
  [[nodiscard]] double largest_in_w() const {
    Lanes top = {0, 0};
    for (int r = 0; r < 6; ++r) {
      for (int j = 0; j < 4; ++j) top = top > lane_abs(a[r][j]) ? top : lane_abs(a[r][j]);
    }
    return std::max(top[0], top[1]);
  }

  // Whether W as loaded (the 8 columns in lanes) can be factored, without reading W again:
  // every entry finite (x * 0 is NaN otherwise) and every force column of unit length (a zero
  // one is a zero-length chord); usable_wrench_matrix() states the rule for other cable counts.
  [[nodiscard]] bool usable_as_loaded() const {
    Lanes probe = {0, 0}, shortest = {1.0, 1.0};
    for (int j = 0; j < 4; ++j) {
      for (int r = 0; r < 6; ++r) probe += a[r][j] * 0.0;
      const Lanes squared = a[0][j] * a[0][j] + a[1][j] * a[1][j] + a[2][j] * a[2][j];
      shortest = squared < shortest ? squared : shortest;
    }
    return lane_sum(probe) == 0 && std::min(shortest[0], shortest[1]) > 0.25;
  }

  // `load` fills the rows (unless the caller has: `loaded`); the elimination tries partial
  // pivoting first and reloads for the complete pivoting when that does not do.
  template <typename Load>
  bool eliminate(Load&& load, bool loaded = false) {
    if (!loaded) load(*this);
    if (run_partial()) return true;
    load(*this);
    return run_complete();
  }

  // eliminate() for the single-wrench path (P = 5: W and f), which reads only the free columns
  // 6 and 7 and f (column 8). When no column is skipped (the usual case) the rows are cleared
  // below the pivots only and those columns back substituted: 122 lane updates instead of
  // Gauss-Jordan's 210, with run_partial()'s pivot values, so the same skip decisions. Otherwise
  // it reloads and runs eliminate().
  template <typename Load>
  bool eliminate_one_wrench(Load&& load, bool loaded = false) {
    static_assert(P == 5);
    if (!loaded) load(*this);
    const double threshold = 0.1 * largest_in_w();
    if (forward_step<0>(threshold) && forward_step<1>(threshold) && forward_step<2>(threshold) &&
        forward_step<3>(threshold) && forward_step<4>(threshold) && forward_step<5>(threshold)) {
      for (int q = 4; q >= 0; --q) {  // unit diagonal: pivot row q minus the later ones it holds
        const int p = row[q];
        // Row q + 1, the one finished last, goes last: the chain through the rows is five steps
        // long instead of fifteen.
        for (int later = 5; later > q; --later) {
          const Lanes factor = {entry(p, later), entry(p, later)};
          a[p][3] -= factor * a[row[later]][3];
          a[p][4] -= factor * a[row[later]][4];
        }
      }
      free[0] = 6, free[1] = 7;
      return true;
    }
    return eliminate(load);
  }

  // Pivot step K of the above on column K: the largest |a_rK| of the rows not yet pivots
  // (positions K to 5; false when it is below `threshold`, where run_partial() would skip the
  // column), moved to position K, then the rows below it cleared from lane pair K / 2 on (the
  // pairs before it hold cleared columns only). Rows are equations, so their order does not change
  // the solution; moving the pivot row gives every later access a fixed index, so the steps do
  // not wait on one another through computed addresses (indexing the rows through a list of the
  // rows left costs more than the arithmetic).
  template <int K>
  bool forward_step(double threshold) {
    constexpr int from = K / 2;
    int best = K;
    double pivot = entry(K, K);
    double top = std::abs(pivot);
    for (int r = K + 1; r < 6; ++r) {
      const double value = entry(r, K);
      const bool larger = std::abs(value) > top;
      best = larger ? r : best;
      top = larger ? std::abs(value) : top;
      pivot = larger ? value : pivot;
    }
    if (!(top >= threshold)) return false;
    // The division starts from the search's own value, beside the move of the pivot row, which is
    // scaled as it moves. No branch: when best == K the second store writes row K.
    const Lanes inverse = Lanes{1.0, 1.0} / pivot;
    for (int j = from; j < P; ++j) {
      const Lanes moved = a[best][j], here = a[K][j];
      a[best][j] = here;
      a[K][j] = moved * inverse;
    }
    row[K] = K, column[K] = K;
    for (int r = K + 1; r < 6; ++r) {
      const Lanes factor = {entry(r, K), entry(r, K)};
      for (int j = from; j < P; ++j) a[r][j] -= factor * a[K][j];
    }
    return true;
  }

  // Partial pivoting down the columns in order, a column skipped when its best free entry is
  // below a tenth of the largest |W_ij| (it nearly depends on the columns before it): six values
  // and a short tree per step instead of a search of the whole free block, so each pivot step
  // waits less for the one before. False when a third column would be skipped.
  bool run_partial() {
    constexpr int m = 8;
    const double threshold = 0.1 * largest_in_w();
    double row_free[6] = {1, 1, 1, 1, 1, 1};
    int k = 0, skipped = 0, c = 0;
    for (; c < m && k < 6; ++c) {
      double value[6];
      int at[6];
      for (int r = 0; r < 6; ++r) value[r] = std::abs(entry(r, c)) * row_free[r], at[r] = r;
      for (int r = 0; r < 3; ++r) {  // 6 -> 3
        const bool second = value[r + 3] > value[r];
        value[r] = second ? value[r + 3] : value[r];
        at[r] = second ? at[r + 3] : at[r];
      }
      const bool second = value[1] > value[0];  // 3 -> 1
      double pivot = second ? value[1] : value[0];
      int p = second ? at[1] : at[0];
      p = value[2] > pivot ? at[2] : p;
      pivot = std::max(pivot, value[2]);
      if (!(pivot >= threshold)) {
        if (skipped == 2) return false;
        free[skipped++] = c;
        continue;
      }
      row[k] = p, column[k] = c, ++k;
      row_free[p] = 0;
      pivot_step(p, c);
    }
    for (; c < m && skipped < 2; ++c) free[skipped++] = c;
    return k == 6 && skipped == 2 && c == m;
  }

  // Row p divided by its pivot a_pc, then subtracted from the others to clear column c.
  void pivot_step(int p, int c) {
    const double inverse = 1.0 / entry(p, c);
    Lanes pivot_line[static_cast<std::size_t>(P)];
    for (int j = 0; j < P; ++j) pivot_line[j] = a[p][j] * inverse;
    double factor[6];
    for (int r = 0; r < 6; ++r) factor[r] = entry(r, c);
    factor[p] = 0;
    for (int r = 0; r < 6; ++r) {
      for (int j = 0; j < P; ++j) a[r][j] -= factor[r] * pivot_line[j];
    }
    for (int j = 0; j < P; ++j) a[p][j] = pivot_line[j];
  }

  bool run_complete() {
    constexpr int m = 8;
    const double largest = largest_in_w();
    // Free rows and columns as 0/1 weights. The search takes the column maxima of the free rows
    // (four lane pairs at once), the column by a tree, then the row by a mask: the largest |a_rc|
    // of the free block (ties in a fixed order), with no branch.
    double row_free[6] = {1, 1, 1, 1, 1, 1};
    Lanes col_free[4] = {{1, 1}, {1, 1}, {1, 1}, {1, 1}};
    for (int k = 0; k < 6; ++k) {
      Lanes best[4];
      for (int j = 0; j < 4; ++j) best[j] = lane_abs(a[0][j]) * row_free[0];
      for (int r = 1; r < 6; ++r) {
        for (int j = 0; j < 4; ++j) {
          const Lanes v = lane_abs(a[r][j]) * row_free[r];
          best[j] = v > best[j] ? v : best[j];
        }
      }
      double value[m];
      int at[m];
      for (int c = 0; c < m; ++c) value[c] = best[c / 2][c % 2] * col_free[c / 2][c % 2], at[c] = c;
      for (int half = m / 2; half > 0; half /= 2) {
        for (int c = 0; c < half; ++c) {
          const bool right = value[c + half] > value[c];
          value[c] = right ? value[c + half] : value[c];
          at[c] = right ? at[c + half] : at[c];
        }
      }
      const double pivot = value[0];
      if (!(pivot > kRankThreshold * largest)) return false;
      const int q = at[0];
      unsigned rows_at_pivot = 0;
      for (int r = 0; r < 6; ++r) {
        rows_at_pivot |= static_cast<unsigned>(std::abs(entry(r, q)) * row_free[r] == pivot) << r;
      }
      const int p = std::countr_zero(rows_at_pivot);
      row[k] = p, column[k] = q;
      row_free[p] = 0, col_free[q / 2][q % 2] = 0;
      pivot_step(p, q);
    }
    int f = 0;
    for (int c = 0; c < m; ++c) {
      if (col_free[c / 2][c % 2] != 0) free[f++] = c;
    }
    return true;
  }

  // The null basis P [-C; I] as the elimination leaves it: not orthogonal, not normalised.
  void raw_null_basis(double* n0, double* n1) const {
    constexpr int m = 8;
    for (int i = 0; i < m; ++i) n0[i] = 0.0, n1[i] = 0.0;
    for (int k = 0; k < 6; ++k) {
      n0[column[k]] = -entry(row[k], free[0]);
      n1[column[k]] = -entry(row[k], free[1]);
    }
    n0[free[0]] = 1.0;
    n1[free[1]] = 1.0;
  }

  // The orthonormal null basis (columns n0, n1 of length 8) from P [-C; I]: Gram-Schmidt, twice for
  // the second column (the walk's conditioning needs orthonormal rows).
  void null_basis(double* n0, double* n1) const {
    raw_null_basis(n0, n1);
    // Four lane pairs per column and the sums as trees: the dot products, square roots and
    // divisions here are one chain, which eight additions in a row would lengthen. n1 is projected
    // against n0 before n0 is normalised, so the square root and the division of n0's length run
    // beside the projection instead of before it.
    Lanes c0[4], c1[4];
    for (int j = 0; j < 4; ++j) c0[j] = load_lanes(n0 + 2 * j), c1[j] = load_lanes(n1 + 2 * j);
    const SecondColumn second = orthogonalise(c0, c1);
    const double scale0 = 1.0 / std::sqrt(second.squared_b0);
    const double scale1 = 1.0 / std::sqrt(dot_of_eight(second.orthogonal, second.orthogonal));
    for (int j = 0; j < 4; ++j) {
      store_lanes(c0[j] * Lanes{scale0, scale0}, n0 + 2 * j);
      store_lanes(second.orthogonal[j] * Lanes{scale1, scale1}, n1 + 2 * j);
    }
  }
};

// Loads W into the first four lane pairs of each row.
template <int P>
void load_wrench_matrix(const WrenchMatrix& w, EightCableElimination<P>& e) {
  for (int r = 0; r < 6; ++r) {
    for (int j = 0; j < 4; ++j) e.a[r][j] = Lanes{w(r, 2 * j), w(r, 2 * j + 1)};
  }
}

}  // namespace cablecell::compute::detail
