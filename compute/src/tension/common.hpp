// SPDX-License-Identifier: GPL-3.0-or-later
// What the tension distribution's files share: two-lane vectors, the input checks, the bound
// lines of the polygon walk and the walk's results. Private to compute/src/tension/ (and the
// tests that check these parts).
#pragma once

#include "cablecell/compute/tension_distribution.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>

namespace cablecell::compute::detail {

using NullBasis = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxCables>;
using PlaneBasis = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxCables, 2>;
using VecK = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCables, 1>;

inline constexpr int kMaxLines = 2 * kMaxCables + 4;
// A row of N shorter than this leaves its cable's tension at τ_p,i whatever λ.
inline constexpr double kNegligibleRow = 1e-12;
// Pivots below this fraction of the largest |W_ij| mean rank W < 6.
inline constexpr double kRankThreshold = 1e-10;
// Two unit normals closer than this (|sin|) are parallel for the walk.
inline constexpr double kParallel = 1e-13;
// Offsets τ_lim,i - τ_p,i larger than this (N; a wrench some 90 orders of magnitude beyond any
// cable) are solved scaled down by a power of two: the walk and the centroid multiply offsets
// together, which would overflow at full size. (x · kOverflowProbe) · 0 is NaN for those
// x (and for x not finite), 0 otherwise: the fast paths test it with their finiteness probe.
inline constexpr double kLargestOffset = 1e100;
inline constexpr double kOverflowProbe = std::numeric_limits<double>::max() / kLargestOffset;

// Two-lane generic vectors (GCC and Clang; SSE2 on x86-64, NEON on arm64) for the 8-cable
// factor and the line sort: the auto-vectoriser leaves them scalar (aliasing, selects).
using Lanes = double __attribute__((vector_size(16)));
using LaneMask = std::int64_t __attribute__((vector_size(16)));

inline Lanes lane_abs(Lanes x) {
  return std::bit_cast<Lanes>(std::bit_cast<LaneMask>(x) & LaneMask{INT64_MAX, INT64_MAX});
}

inline Lanes load_lanes(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline Lanes load_lanes(const Vec2& p) { return load_lanes(p.data()); }
inline void store_lanes(Lanes v, double* p) { std::memcpy(p, &v, sizeof v); }
inline void store_lanes(Lanes v, Vec2& p) { store_lanes(v, p.data()); }
inline double lane_sum(Lanes v) { return v[0] + v[1]; }

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline std::uint32_t bit(int i) { return std::uint32_t{1} << static_cast<unsigned>(i); }

// ------------------------------------------------------------------------------------ inputs

inline double limit_scale(const CableVector& tmin, const CableVector& tmax) {
  Lanes scale{1.0, 1.0};  // two cables at a time (max is exact: the same value in any order)
  Eigen::Index i = 0;
  for (; i + 1 < tmin.size(); i += 2) {
    const Lanes lo = lane_abs(load_lanes(&tmin[i])), hi = lane_abs(load_lanes(&tmax[i]));
    scale = scale < lo ? lo : scale;
    scale = scale < hi ? hi : scale;
  }
  for (; i < tmin.size(); ++i) scale[0] = std::max({scale[0], std::abs(tmin[i]), std::abs(tmax[i])});
  return std::max(scale[0], scale[1]);
}

// std::invalid_argument naming the first entry that is not finite, or the sizes that do not match.
[[noreturn]] void reject_inputs(int m, const Vec6& wrench, const CableVector& tmin, const CableVector& tmax);
// std::invalid_argument for a finite wrench whose τ_p = W⁺ f is not (beyond the range of doubles).
[[noreturn]] void reject_overflow(const CableVector& particular);

// W can be factored: finite, and every force column u_i a unit vector (a zero one is a
// zero-length chord). x * 0 is 0 for finite x and NaN otherwise: one test for all the entries.
// For 8 cables the elimination checks the same on W as it loads it (usable_as_loaded()).
inline bool usable_wrench_matrix(const WrenchMatrix& w) {
  return w.cols() >= 6 && (w.array() * 0.0).sum() == 0 &&
         w.topRows<3>().colwise().squaredNorm().minCoeff() > 0.25;
}

// The sizes match m and every entry is finite. x * 0 is 0 for every finite x and NaN for ±inf
// and NaN: one branch for all the entries.
inline bool usable_inputs(int m, const Vec6& wrench, const CableVector& tmin, const CableVector& tmax) {
  if (tmin.size() != m || tmax.size() != m) return false;
  Lanes probe{0.0, 0.0};
  for (int i = 0; i < 6; i += 2) probe += load_lanes(&wrench[i]) * 0.0;
  int i = 0;
  for (; i + 1 < m; i += 2) probe += load_lanes(&tmin[i]) * 0.0 + load_lanes(&tmax[i]) * 0.0;
  for (; i < m; ++i) probe[0] += tmin[i] * 0.0 + tmax[i] * 0.0;
  return probe[0] + probe[1] == 0;
}

inline void check_inputs(int m, const Vec6& wrench, const CableVector& tmin, const CableVector& tmax) {
  if (!usable_inputs(m, wrench, tmin, tmax)) reject_inputs(m, wrench, tmin, tmax);
}

// Smallest distance of τ to its limits, and the cables that miss them by more than `tol`.
inline double tension_margin(const CableVector& tau, const CableVector& tmin, const CableVector& tmax,
                             double tol, std::uint32_t& violated) {
  double margin = std::numeric_limits<double>::infinity();
  violated = 0;
  for (int i = 0; i < tau.size(); ++i) {
    const double slack = std::min(tau[i] - tmin[i], tmax[i] - tau[i]);
    margin = std::min(margin, slack);
    if (slack < -tol) violated |= bit(i);
  }
  return margin;
}

// τ_p = W⁺ f, W⁺ column-major with leading dimension m. Through a fixed-size Eigen map for
// m = 8 (the solver's hot path): Eigen's vector kernels, no aliasing checks.
template <int M>
void particular_solution(const double* pinv, int runtime_m, const Vec6& f, double* out) {
  if constexpr (M > 0) {
    Eigen::Map<Eigen::Matrix<double, M, 1>>(out).noalias() =
        Eigen::Map<const Eigen::Matrix<double, M, 6>>(pinv) * f;
  } else {
    const int m = runtime_m;
    for (int i = 0; i < m; ++i) out[i] = pinv[i] * f[0];
    for (int c = 1; c < 6; ++c) {
      for (int i = 0; i < m; ++i) out[i] += pinv[i + c * m] * f[c];
    }
  }
}

// The plane part of the null basis, column-major with leading dimension m: what both the
// solver's orthonormal N and an arbitrary basis given to polygon_distribution provide.
struct PlaneView {
  const double* data;
  int m;
  [[nodiscard]] double operator()(int i, int c) const { return data[i + c * m]; }
};

// ----------------------------------------------------------------- bound lines and the walk

// One bound line of the polygon walk: normal · λ <= offset, the normal of unit length.
// Plain members, no initialisers: a solver is built per pose and only `count` lines are used.
struct BoundLine {
  Vec2 normal;
  std::int8_t cable;   // -1 for the four lines of the bounding box
  std::int8_t source;  // offset from slot `source` of [upper + δ (m), δ - lower (m), box]
  bool upper;          // τ_i <= τ_max,i (else τ_i >= τ_min,i)
};

// The 2m bound lines of the strips lower_i <= n_i · λ <= upper_i and 4 box lines, in increasing
// angle of their outward normals. Depends on the rows n_i of N only (the pose).
struct BoundLines {
  std::array<BoundLine, kMaxLines> lines;  // the first `count` are set
  int count = 0;
  std::uint32_t constant = 0;  // cables whose row of N vanishes: τ_i = τ_p,i whatever λ
  // The two most independent rows: their parallelogram bounds the polygon (sets the box).
  int box_a = -1, box_b = -1;
  double box_gain = 0;                     // || [n_a; n_b]⁻¹ ||_∞
  std::array<double, 4> box_inverse{};     // [n_a; n_b]⁻¹, row-major
  std::array<double, kMaxCables> scale{};  // 1 / |n_i| of each cable (0 when constant)
  std::uint64_t cable_lines = 0;           // bit k: line k bounds a cable's tension (not the box)
};
// TensionSolver keeps its lines in storage of this size (its header does not show the layout).
static_assert(sizeof(BoundLines) == kBoundLinesBytes && alignof(BoundLines) <= kBoundLinesAlignment,
              "kBoundLinesBytes and kBoundLinesAlignment in tension_distribution.hpp must fit BoundLines");

// The lines a TensionSolver keeps (built by factor()).
inline BoundLines& bound_lines(std::byte* storage) {
  return *std::launder(reinterpret_cast<BoundLines*>(storage));
}
inline const BoundLines& bound_lines(const std::byte* storage) {
  return *std::launder(reinterpret_cast<const BoundLines*>(storage));
}

// A convex polygon in λ-space (counter-clockwise) with the cables whose lines are its edges.
struct Polygon {
  std::array<Vec2, kMaxLines> vertices;  // the first vertex_count are set
  int vertex_count = 0;
  std::uint32_t binding_mask = 0;
};

// The two most independent rows (the largest |n_a x n_b|, the first such pair in loop order),
// skipping the cables in `constant`: their parallelogram bounds the polygon. a = -1 when every
// pair is parallel.
struct BoxPair {
  int a = -1, b = -1;
  double gain = 0;                  // || [n_a; n_b]⁻¹ ||_∞
  std::array<double, 4> inverse{};  // [n_a; n_b]⁻¹, row-major
};
inline BoxPair most_independent_rows(const Vec2* rows, int m, std::uint32_t constant) {
  BoxPair pair;
  double widest = 0;
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      const bool skip =
          ((constant >> static_cast<unsigned>(i)) | (constant >> static_cast<unsigned>(j))) & 1u;
      const double c = skip ? 0.0 : std::abs(cross2(rows[i], rows[j]));
      const bool wider = c > widest;
      widest = wider ? c : widest;
      pair.a = wider ? i : pair.a;
      pair.b = wider ? j : pair.b;
    }
  }
  if (pair.a >= 0) {
    const Vec2& a = rows[pair.a];
    const Vec2& b = rows[pair.b];
    const double det = cross2(a, b);
    // Inverse of [a; b] is [b.y -a.y; -b.x a.x] / det.
    pair.gain =
        std::max(std::abs(b.y()) + std::abs(a.y()), std::abs(b.x()) + std::abs(a.x())) / std::abs(det);
    pair.inverse = {b.y() / det, -a.y() / det, -b.x() / det, a.x() / det};
  }
  return pair;
}

// The bound lines of the rows n_i (i < m) of N in angular order, for the walk at every wrench.
void build_lines(const Vec2* rows, int m, BoundLines& set);

// Half-width of the square the walk starts from, which sets its tolerance (1e-12 of it).
inline double walk_box(double gain, double reach) { return 2.0 * gain * reach + 1.0; }

// The size of the problem in λ: `box`, the half-width of the square the walk starts from (it
// sets the walk's tolerance), and `radius`, the largest |λ| in the parallelogram of the two most
// independent strips. The polygon lies inside that parallelogram, so a line farther than
// `radius` from λ = 0 cannot cut it.
struct Extent {
  double box = 0;
  double radius = std::numeric_limits<double>::infinity();
};

// The largest |λ| in the parallelogram of the two most independent strips widened by `relax`.
inline double parallelogram_radius(const BoundLines& set, const double* lower, const double* upper,
                                   double relax) {
  if (set.box_a < 0) return std::numeric_limits<double>::infinity();
  const auto& inv = set.box_inverse;
  double r2 = 0;
  for (const double oa : {lower[set.box_a] - relax, upper[set.box_a] + relax}) {
    for (const double ob : {lower[set.box_b] - relax, upper[set.box_b] + relax}) {
      const double x = inv[0] * oa + inv[1] * ob, y = inv[2] * oa + inv[3] * ob;
      r2 = std::max(r2, x * x + y * y);
    }
  }
  return std::sqrt(r2);
}

// The offsets of the lines by slot, [upper_i + δ, δ - lower_i (i < m), box], each already in
// λ-distance (times 1 / |n_i|, the scale of both lines of cable i): line k's offset is
// slot[line.source]. Returns false when a constant cable misses its limits by more than `relax`.
// `with_radius` false leaves extent.radius infinite: a hinted solve needs only the box.
inline bool fill_slots(const BoundLines& set, const double* lower, const double* upper, int m, double relax,
                       double* slot, Extent& extent, bool with_radius = true) {
  if (set.constant != 0) {
    for (int i = 0; i < m; ++i) {
      if ((set.constant & bit(i)) && (lower[i] > relax || upper[i] < -relax)) return false;
    }
  }
  double reach = 0;
  if (set.box_a >= 0) {
    for (const int i : {set.box_a, set.box_b}) {
      reach = std::max({reach, std::abs(lower[i] - relax), std::abs(upper[i] + relax)});
    }
  }
  extent.radius =
      with_radius ? parallelogram_radius(set, lower, upper, relax) : std::numeric_limits<double>::infinity();
  extent.box = walk_box(set.box_gain, reach);
  for (int i = 0; i < m; ++i) {
    const double scale = set.scale[static_cast<std::size_t>(i)];
    slot[i] = (upper[i] + relax) * scale;
    slot[i + m] = (relax - lower[i]) * scale;
  }
  slot[2 * m] = extent.box;
  return true;
}

inline void gather_offsets(const BoundLines& set, const double* slot, double* offset) {
  for (int k = 0; k < set.count; ++k) offset[k] = slot[set.lines[static_cast<std::size_t>(k)].source];
}

// Offsets of the lines (normal · λ <= offset) for strip bounds widened by `relax` newtons.
// Returns false when a constant cable misses its limits by more than `relax`.
inline bool line_offsets(const BoundLines& set, const double* lower, const double* upper, int m, double relax,
                         double* offset, Extent& extent) {
  std::array<double, 2 * kMaxCables + 1> slot;
  if (!fill_slots(set, lower, upper, m, relax, slot.data(), extent)) return false;
  gather_offsets(set, slot.data(), offset);
  return true;
}

struct WalkResult {
  std::array<int, kMaxLines> edge;     // line index of each edge, counter-clockwise
  std::array<Vec2, kMaxLines> vertex;  // vertex k: where edge k meets edge k + 1
  int count = 0;
  std::uint32_t binding_mask = 0;  // cables whose lines are edges (set by hinted_walk())
};

inline Vec2 meet(const BoundLine& a, double ca, const BoundLine& b, double cb) {
  const double inverse = 1.0 / cross2(a.normal, b.normal);
  return Vec2((ca * b.normal.y() - cb * a.normal.y()) * inverse,
              (a.normal.x() * cb - b.normal.x() * ca) * inverse);
}

// The edge walk over the lines near[0 .. near_count) (increasing indices: angular order), within
// eps: each new line trims the chain of edges from both ends (half-plane intersection with
// presorted normals). O(number of lines) per wrench.
bool walk_lines(const BoundLines& set, const int* near, int near_count, const double* offset, double eps,
                WalkResult& out);
// The edge walk over every line that can cut the polygon.
inline bool walk(const BoundLines& set, const double* offset, const Extent& extent, WalkResult& out) {
  const double eps = 1e-12 * extent.box;
  // Only the lines that can cut the polygon (they keep their angular order); the two strips of
  // the parallelogram always stay, so what is left is still bounded.
  const double reach = extent.radius * (1 + 1e-9) + eps;
  std::array<int, kMaxLines> near;
  int near_count = 0;
  for (int k = 0; k < set.count; ++k) {
    near[static_cast<std::size_t>(near_count)] = k;
    near_count += static_cast<int>(offset[k] <= reach);
  }
  return walk_lines(set, near.data(), near_count, offset, eps, out);
}
// The walk's polygon as a Polygon (vertex k is where edge k meets edge k + 1).
void walk_polygon(const BoundLines& set, const WalkResult& w, Polygon& polygon);

// ------------------------------------------------------------- building blocks, also tested

// The polygon {λ : lower_i <= rows_i · λ <= upper_i, i < m} by the edge walk (rows of length
// > 0). Returns false when it is empty.
bool feasible_polygon(const Vec2* rows, const double* lower, const double* upper, int m, Polygon& polygon);
// The same polygon by clipping a large square with the 2m half-planes (Sutherland-Hodgman):
// slower, simpler, the cross-check for the edge walk.
bool clipped_polygon(const Vec2* rows, const double* lower, const double* upper, int m, Polygon& polygon);
// The smallest δ such that lower_i - δ <= rows_i · λ <= upper_i + δ (i < m) holds for some λ:
// every limit widened by δ makes the polygon non-empty, so the least-violating τ misses its
// limits by δ. The linear program in (λ, δ) by the simplex method (from λ = 0 along the edges of
// its feasible region, Bland's rule against cycling). A zero row is a cable no λ moves. Returns
// false when it does not settle (a singular vertex): the caller then bisects.
bool least_widening(const Vec2* rows, const double* lower, const double* upper, int m, double& widening);
// Area (shoelace, closing edge included) and area centroid of a polygon. When the area is zero
// (a point or a segment) the centroid is the centre of the perimeter (the midpoint of a segment).
inline Vec2 area_centroid(const Vec2* v, int count, double& area) {
  area = 0;
  if (count <= 0) return Vec2::Zero();
  const Vec2 origin = v[0];  // shoelace about a vertex: no cancellation far from λ = 0
  // Two lanes (x, y); the same products and sums as with Vec2, so every path gets the same bits.
  const Lanes o = load_lanes(origin);
  double twice_area = 0;
  Lanes moment{0.0, 0.0};
  Lanes l1{0.0, 0.0};  // >= the perimeter: decides the common case without square roots
  Lanes from = o - o;
  for (int k = 0; k < count; ++k) {
    const Lanes to = load_lanes(v[k + 1 < count ? k + 1 : 0]) - o;
    const Lanes products = from * Lanes{to[1], to[0]};  // from.x to.y, from.y to.x
    const double c = products[0] - products[1];
    twice_area += c;
    moment += Lanes{c, c} * (from + to);
    l1 += lane_abs(to - from);
    from = to;
  }
  const double l1_perimeter = l1[0] + l1[1];
  if (twice_area > 1e-13 * l1_perimeter * l1_perimeter && twice_area > 0) {
    area = 0.5 * twice_area;
    return origin + Vec2(moment[0], moment[1]) / (3.0 * twice_area);
  }
  double perimeter = 0;
  Vec2 perimeter_moment = Vec2::Zero();
  for (int k = 0; k < count; ++k) {
    const Vec2 a = v[k] - origin;
    const Vec2 b = v[(k + 1) % count] - origin;
    const double length = (b - a).norm();
    perimeter += length;
    perimeter_moment += length * 0.5 * (a + b);
  }
  if (twice_area > 1e-13 * perimeter * perimeter && twice_area > 0) {
    area = 0.5 * twice_area;
    return origin + Vec2(moment[0], moment[1]) / (3.0 * twice_area);
  }
  if (perimeter > 0) return origin + perimeter_moment / perimeter;
  return origin;
}

// The m = n + 2 distribution for a given particular solution τ_p and any basis N (m x 2) of
// ker W, orthonormal or not: the centroid (hence τ) does not depend on the basis.
TensionDistribution polygon_distribution(const CableVector& particular, const PlaneBasis& basis,
                                         const CableVector& tension_min, const CableVector& tension_max);
// The general method for any m >= 6 from τ_p and an orthonormal N (m x (m - 6)): the feasible
// τ nearest to the middle of the limits.
TensionDistribution nearest_distribution(const CableVector& particular, const NullBasis& basis,
                                         const CableVector& tension_min, const CableVector& tension_max);

// TensionSolver::summarise() and solve() of many wrenches run vector kernels built for AVX2 where
// the CPU has it, else for the x86-64 baseline. Both give the same bits; tests run the baseline
// ones on any CPU with this switch (it applies to later calls, in every thread).
void use_baseline_vector_kernels(bool baseline);
[[nodiscard]] bool avx2_vector_kernels();  // whether those calls run the AVX2 build now

// distribute_tensions()'s own path for one wrench at 8 cables: true when it answered (a polygon
// plainly not degenerate whose centroid meets the limits) and `out` holds the answer; false leaves
// the case to TensionSolver (out is then unspecified). std::invalid_argument as solve().
bool single_wrench_eight_cables(const WrenchMatrix& w, const Vec6& wrench, const CableVector& tension_min,
                                const CableVector& tension_max, TensionDistribution& out);

}  // namespace cablecell::compute::detail
