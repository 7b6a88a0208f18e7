// SPDX-License-Identifier: GPL-3.0-or-later
// distribute_tensions(): one wrench at a time, with an 8-cable path of its own that keeps
// nothing for other wrenches.
#include "elimination.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace cablecell::compute {
namespace detail {
namespace {

// One wrench at 8 cables with W not kept (distribute_tensions): Gauss-Jordan on [W | f] gives a
// basis B = P [-C; I] of ker W and a basic solution x at once (no E, no W⁺), and the polygon comes
// from clipping the parallelogram of the two most independent strips by the other six (sorting
// the lines for the walk pays off only over many wrenches). The polygon is found in B's own
// coordinates μ (τ = x + B μ): the area centroid moves with any linear change of coordinates, so
// τ is the solver's (orthonormal N, τ_p) to rounding, and nothing waits for Gram-Schmidt, its
// square roots or τ_p, which run beside the clipping and only turn the polygon into N's λ at the
// end. Distances to the lines are tensions in either coordinates; the tolerance comes from B's rows
// as the solver's from N's, which moves only what rounding decides, and the sliver test is made in
// λ. Returns false unless the polygon is plainly not degenerate and its centroid meets the limits:
// the solver then decides, so the status is always solve()'s.
bool one_wrench_eight_cables(const WrenchMatrix& w, const Vec6& f, const CableVector& tmin,
                             const CableVector& tmax, TensionDistribution& out) {
  constexpr int m = 8;
  EightCableElimination<5> e;  // columns 0-7 hold W, 8 the wrench
  auto load = [&](EightCableElimination<5>& target) {
    load_wrench_matrix(w, target);
    for (int r = 0; r < 6; ++r) target.a[r][4] = Lanes{f[r], 0.0};
  };
  load(e);
  if (!e.usable_as_loaded() || !e.eliminate_one_wrench(load, true)) return false;
  alignas(16) double b0[m], b1[m], x[m] = {};  // B's columns, a basic solution
  e.raw_null_basis(b0, b1);
  for (int k = 0; k < 6; ++k) x[e.column[k]] = e.entry(e.row[k], m);
  Lanes c0[4], c1[4];
  for (int j = 0; j < 4; ++j) c0[j] = load_lanes(&b0[2 * j]), c1[j] = load_lanes(&b1[2 * j]);
  alignas(16) double lower[m], upper[m];
  Lanes shortest{1.0, 1.0}, probe{0.0, 0.0};
  for (int j = 0; j < 4; ++j) {
    const Lanes p = load_lanes(&x[2 * j]);
    const Lanes lo = load_lanes(&tmin[2 * j]) - p, up = load_lanes(&tmax[2 * j]) - p;
    store_lanes(lo, &lower[2 * j]);
    store_lanes(up, &upper[2 * j]);
    probe += (lo * kOverflowProbe) * 0.0 + (up * kOverflowProbe) * 0.0;
    const Lanes squared = c0[j] * c0[j] + c1[j] * c1[j];
    shortest = squared < shortest ? squared : shortest;
  }
  // Offsets beyond kLargestOffset (or not finite) are the solver's case.
  if (!(lane_sum(probe) == 0)) return false;
  // A constant cable (a zero row of B, as of N) is the solver's case.
  if (!(std::min(shortest[0], shortest[1]) > kNegligibleRow * kNegligibleRow)) return false;
  // N = B R⁻¹ with R upper triangular (Gram-Schmidt, twice for the second column, as the solver's
  // null basis) and τ_p = x - N Nᵀ x, so x + B μ = τ_p + N λ with λ = R μ + Nᵀ x.
  const SecondColumn second = orthogonalise(c0, c1);
  // r00, r11 >= 1: each column of B has a 1 where the other has a 0.
  const double r00 = std::sqrt(second.squared_b0), r01 = second.along * r00;
  const double r11 = std::sqrt(dot_of_eight(second.orthogonal, second.orthogonal));
  const Lanes cx[4] = {load_lanes(&x[0]), load_lanes(&x[2]), load_lanes(&x[4]), load_lanes(&x[6])};
  const Vec2 shift(dot_of_eight(c0, cx) / r00, dot_of_eight(second.orthogonal, cx) / r11);  // Nᵀ x
  Vec2 rows[m];
  for (int i = 0; i < m; ++i) rows[i] = Vec2(b0[i], b1[i]);
  // The pair build_lines() takes for the box, and the walk's tolerance.
  const BoxPair box = most_independent_rows(rows, m, 0);
  if (box.a < 0) return false;  // all rows parallel: the solver's case
  const int box_a = box.a, box_b = box.b;
  const Vec2 ra = rows[box_a], rb = rows[box_b];
  const double det = cross2(ra, rb);
  const double reach = std::max(
      {std::abs(lower[box_a]), std::abs(upper[box_a]), std::abs(lower[box_b]), std::abs(upper[box_b])});
  const double eps = 1e-12 * walk_box(box.gain, reach);
  // The parallelogram lower_a <= n_a·λ <= upper_a, lower_b <= n_b·λ <= upper_b, counter-clockwise,
  // edge k (vertex k to k + 1) on cable edge[k]'s line.
  constexpr int kMost = 4 + 2 * 6;
  std::array<Vec2, kMost + 1> buffer[2];
  std::array<int, kMost + 1> edge_buffer[2];
  Vec2* vertex = buffer[0].data();  // clipped in turn from one buffer into the other
  int* edge = edge_buffer[0].data();
  const double inverse_det = 1.0 / det;  // one division for the four corners
  auto corner = [&](double oa, double ob) {
    return Vec2((oa * rb.y() - ob * ra.y()) * inverse_det, (ra.x() * ob - rb.x() * oa) * inverse_det);
  };
  vertex[0] = corner(lower[box_a], lower[box_b]), edge[0] = box_b;
  vertex[1] = corner(upper[box_a], lower[box_b]), edge[1] = box_a;
  vertex[2] = corner(upper[box_a], upper[box_b]), edge[2] = box_b;
  vertex[3] = corner(lower[box_a], upper[box_b]), edge[3] = box_a;
  if (det < 0) {  // clockwise: reverse, each edge keeps its line
    std::swap(vertex[1], vertex[3]);
    edge[0] = edge[2] = box_a, edge[1] = edge[3] = box_b;
  }
  int count = 4;
  int current = 0;
  // Clips by the half-plane whose signed distances (> eps: outside) are given per vertex; false
  // when fewer than three vertices are left.
  std::array<double, kMost + 1> distance;
  auto clip = [&](int i) {
    Vec2* next = buffer[1 - current].data();
    int* next_edge = edge_buffer[1 - current].data();
    int kept = 0;
    for (int j = 0; j < count; ++j) {
      const int after = j + 1 < count ? j + 1 : 0;
      const Vec2& a = vertex[j];
      const Vec2& b = vertex[after];
      const double da = distance[static_cast<std::size_t>(j)], db = distance[static_cast<std::size_t>(after)];
      const bool a_in = da <= eps, b_in = db <= eps;
      if (a_in) next[kept] = a, next_edge[kept++] = edge[j];
      if (a_in != b_in && kept < kMost) {
        next[kept] = a + (da / (da - db)) * (b - a);
        // Leaving: the new edge runs along this line; entering: the rest of edge j.
        next_edge[kept++] = a_in ? i : edge[j];
      }
    }
    count = kept;
    current = 1 - current;
    vertex = next, edge = next_edge;
    return kept >= 3;
  };
  for (int i = 0; i < m; ++i) {
    if (i == box_a || i == box_b) continue;
    // Both lines of the strip from one dot product per vertex: (-n_i)·v - (-lower_i) is
    // lower_i - n_i·v to the bit. Most half-planes hold at every vertex and copy nothing.
    std::array<double, kMost + 1> along;
    auto project = [&] {
      for (int j = 0; j < count; ++j) along[static_cast<std::size_t>(j)] = rows[i].dot(vertex[j]);
    };
    project();
    bool cuts = false;
    for (int j = 0; j < count; ++j) {
      distance[static_cast<std::size_t>(j)] = along[static_cast<std::size_t>(j)] - upper[i];
      cuts |= distance[static_cast<std::size_t>(j)] > eps;
    }
    if (cuts) {
      if (!clip(i)) return false;
      project();
    }
    cuts = false;
    for (int j = 0; j < count; ++j) {
      distance[static_cast<std::size_t>(j)] = lower[i] - along[static_cast<std::size_t>(j)];
      cuts |= distance[static_cast<std::size_t>(j)] > eps;
    }
    if (cuts && !clip(i)) return false;
  }
  double area = 0;
  const Vec2 c = area_centroid(vertex, count, area);
  // The polygon in N's coordinates λ, where the solver would judge it: a sliver there is left to
  // the solver's tolerance.
  for (int j = 0; j < count; ++j) {
    const Vec2& mu = vertex[j];
    out.vertices[static_cast<std::size_t>(j)] = Vec2(r00 * mu.x() + r01 * mu.y(), r11 * mu.y()) + shift;
  }
  area *= r00 * r11;  // det R
  double l1_perimeter = 0;
  for (int j = 0; j < count; ++j) {
    const Vec2 d = out.vertices[static_cast<std::size_t>(j + 1 < count ? j + 1 : 0)] -
                   out.vertices[static_cast<std::size_t>(j)];
    l1_perimeter += std::abs(d.x()) + std::abs(d.y());
  }
  if (!(area > 1e-6 * l1_perimeter * l1_perimeter)) return false;
  out.tension.resize(m);
  for (int i = 0; i < m; ++i) out.tension[i] = x[i] + (b0[i] * c.x() + b1[i] * c.y());
  std::uint32_t violated = 0;
  out.margin = tension_margin(out.tension, tmin, tmax, kTensionTolerance * limit_scale(tmin, tmax), violated);
  if (violated != 0) return false;
  out.status = TensionStatus::Feasible;
  out.area = area;
  out.vertex_count = count;
  out.binding_mask = 0;
  for (int j = 0; j < count; ++j) out.binding_mask |= bit(edge[j]);
  return true;
}

}  // namespace

bool single_wrench_eight_cables(const WrenchMatrix& w, const Vec6& wrench, const CableVector& tension_min,
                                const CableVector& tension_max, TensionDistribution& out) {
  if (w.cols() != 8) return false;
  check_inputs(8, wrench, tension_min, tension_max);
  return one_wrench_eight_cables(w, wrench, tension_min, tension_max, out);
}

}  // namespace detail

TensionDistribution distribute_tensions(const WrenchMatrix& w, const Vec6& wrench,
                                        const CableVector& tension_min, const CableVector& tension_max) {
  TensionDistribution result;  // the only object returned: built in the caller's place
  if (detail::single_wrench_eight_cables(w, wrench, tension_min, tension_max, result)) return result;
  TensionSolver solver;
  solver.factor(w);
  result = solver.solve(wrench, tension_min, tension_max);
  return result;
}

}  // namespace cablecell::compute
