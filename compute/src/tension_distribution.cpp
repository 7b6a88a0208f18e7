#include "cablecell/compute/tension_distribution.hpp"

#include <Eigen/LU>  // 3x3 inverse
#include <Eigen/QR>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace cablecell::compute {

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

namespace {

using BoundLine = detail::BoundLine;
using LineSet = detail::BoundLines;
using NullBasis = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxCables>;
using PlaneBasis = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxCables, 2>;
using VecK = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCables, 1>;

constexpr int kMaxLines = 2 * kMaxCables + 4;
// A row of N shorter than this leaves its cable's tension at τ_p,i whatever λ.
constexpr double kNegligibleRow = 1e-12;
// Pivots below this fraction of the largest |W_ij| mean rank W < 6.
constexpr double kRankThreshold = 1e-10;
// Two unit normals closer than this (|sin|) are parallel for the walk.
constexpr double kParallel = 1e-13;

// Two-lane generic vectors (GCC and Clang; SSE2 on x86-64, NEON on arm64) for the 8-cable
// factor and the line sort: the auto-vectoriser left them scalar (aliasing, selects).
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

// The two most independent rows (the largest |n_a x n_b|, the first such pair in loop order),
// skipping the cables in `constant`: their parallelogram bounds the polygon. a = -1 when every
// pair is parallel.
struct BoxPair {
  int a = -1, b = -1;
  double gain = 0;                  // || [n_a; n_b]⁻¹ ||_∞
  std::array<double, 4> inverse{};  // [n_a; n_b]⁻¹, row-major
};

BoxPair most_independent_rows(const Vec2* rows, int m, std::uint32_t constant) {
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

// Half-width of the square the walk starts from, which sets its tolerance (1e-12 of it).
inline double walk_box(double gain, double reach) { return 2.0 * gain * reach + 1.0; }

// Normals in [0, π) come first, in increasing angle; their opposites follow in the same order.
inline bool upper_half(const Vec2& v) { return v.y() > 0 || (v.y() == 0 && v.x() > 0); }

double limit_scale(const CableVector& tmin, const CableVector& tmax) {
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

// W can be factored: finite, and every force column u_i a unit vector (a zero one is a
// zero-length chord). x * 0 is 0 for finite x and NaN otherwise: one test for all the entries.
// For 8 cables the elimination checks the same on W as it loads it (usable_as_loaded()).
bool usable_wrench_matrix(const WrenchMatrix& w) {
  return w.cols() >= 6 && (w.array() * 0.0).sum() == 0 &&
         w.topRows<3>().colwise().squaredNorm().minCoeff() > 0.25;
}

// The sizes match m and every entry is finite. x * 0 is 0 for every finite x and NaN for ±inf
// and NaN: one branch for all the entries.
bool usable_inputs(int m, const Vec6& wrench, const CableVector& tmin, const CableVector& tmax) {
  if (tmin.size() != m || tmax.size() != m) return false;
  Lanes probe{0.0, 0.0};
  for (int i = 0; i < 6; i += 2) probe += load_lanes(&wrench[i]) * 0.0;
  int i = 0;
  for (; i + 1 < m; i += 2) probe += load_lanes(&tmin[i]) * 0.0 + load_lanes(&tmax[i]) * 0.0;
  for (; i < m; ++i) probe[0] += tmin[i] * 0.0 + tmax[i] * 0.0;
  return probe[0] + probe[1] == 0;
}

void check_inputs(int m, const Vec6& wrench, const CableVector& tmin, const CableVector& tmax) {
  if (!usable_inputs(m, wrench, tmin, tmax)) reject_inputs(m, wrench, tmin, tmax);
}

// ------------------------------------------------------------------------------ polygon walk

// Monotone in the angle of a direction in the upper half-plane ([0, π) -> [0, 2)) without
// atan2: the "diamond angle", a total order that keeps parallel lines adjacent.
inline double angle_key(const Vec2& u) {
  const double p = u.y() / (std::abs(u.x()) + u.y());
  return u.x() >= 0 ? p : 2.0 - p;
}

void build_lines(const Vec2* rows, int m, LineSet& set) {
  struct Item {
    Vec2 direction;
    double key;
    int cable;
    bool upper;  // the line with outward normal `direction` bounds τ_i from above
  };
  std::array<Item, kMaxCables + 2> items;
  int n = 0;
  set.constant = 0;
  for (int i = 0; i < m; ++i) {
    const double length = rows[i].norm();
    if (!(length > kNegligibleRow)) {
      set.constant |= bit(i);
      set.scale[static_cast<std::size_t>(i)] = 0;
      continue;
    }
    const double inverse = 1.0 / length;
    set.scale[static_cast<std::size_t>(i)] = inverse;
    const Vec2 unit = rows[i] * inverse;
    const bool upper = upper_half(unit);
    const Vec2 direction = upper ? unit : Vec2(-unit);
    items[static_cast<std::size_t>(n++)] = Item{direction, angle_key(direction), i, upper};
  }
  const BoxPair box = most_independent_rows(rows, m, set.constant);
  set.box_a = box.a, set.box_b = box.b, set.box_gain = box.gain, set.box_inverse = box.inverse;
  items[static_cast<std::size_t>(n++)] = Item{Vec2(1, 0), 0.0, -1, true};
  items[static_cast<std::size_t>(n++)] = Item{Vec2(0, 1), 1.0, -1, true};
  // Stable sort by rank (ties in input order): no data-dependent branches, at most 18 items,
  // compared two at a time (+inf pads the last pair).
  std::array<Lanes, (kMaxCables + 3) / 2> keys, indices;
  for (int j = 0; 2 * j < n; ++j) {
    const int i0 = 2 * j, i1 = 2 * j + 1;
    keys[static_cast<std::size_t>(j)] =
        Lanes{items[static_cast<std::size_t>(i0)].key,
              i1 < n ? items[static_cast<std::size_t>(i1)].key : std::numeric_limits<double>::infinity()};
    indices[static_cast<std::size_t>(j)] = Lanes{static_cast<double>(i0), static_cast<double>(i1)};
  }
  std::array<int, kMaxCables + 2> order;
  for (int i = 0; i < n; ++i) {
    const double key = items[static_cast<std::size_t>(i)].key;
    const Lanes k = {key, key}, at = {static_cast<double>(i), static_cast<double>(i)};
    LaneMask before = {0, 0};  // -1 per item ranked before item i
    for (int j = 0; 2 * j < n; ++j) {
      const Lanes other = keys[static_cast<std::size_t>(j)];
      before += (other < k) | ((other == k) & (indices[static_cast<std::size_t>(j)] < at));
    }
    order[static_cast<std::size_t>(-(before[0] + before[1]))] = i;
  }
  set.count = 2 * n;
  set.cable_lines = 0;
  const auto box_slot = static_cast<std::int8_t>(2 * m);
  for (int k = 0; k < n; ++k) {
    const Item& it = items[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
    const auto cable = static_cast<std::int8_t>(it.cable);
    const auto above = static_cast<std::int8_t>(it.cable);      // slot of upper_i + δ
    const auto below = static_cast<std::int8_t>(it.cable + m);  // slot of δ - lower_i
    const std::int8_t first = it.cable < 0 ? box_slot : (it.upper ? above : below);
    const std::int8_t second = it.cable < 0 ? box_slot : (it.upper ? below : above);
    set.lines[static_cast<std::size_t>(k)] = BoundLine{it.direction, cable, first, it.upper};
    set.lines[static_cast<std::size_t>(k + n)] = BoundLine{-it.direction, cable, second, !it.upper};
    if (it.cable >= 0) set.cable_lines |= (std::uint64_t{1} << k) | (std::uint64_t{1} << (k + n));
  }
}

// Offsets of the lines (normal · λ <= offset) for strip bounds widened by `relax` newtons.
// Returns false when a constant cable misses its limits by more than `relax`.
// The size of the problem in λ: `box`, the half-width of the square the walk starts from (it
// sets the walk's tolerance), and `radius`, the largest |λ| in the parallelogram of the two most
// independent strips. The polygon lies inside that parallelogram, so a line farther than
// `radius` from λ = 0 cannot cut it.
struct Extent {
  double box = 0;
  double radius = std::numeric_limits<double>::infinity();
};

// Offsets of the lines (normal · λ <= offset) for strip bounds widened by `relax` newtons.
// Returns false when a constant cable misses its limits by more than `relax`.
// The largest |λ| in the parallelogram of the two most independent strips widened by `relax`.
double parallelogram_radius(const LineSet& set, const double* lower, const double* upper, double relax) {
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
bool fill_slots(const LineSet& set, const double* lower, const double* upper, int m, double relax,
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

void gather_offsets(const LineSet& set, const double* slot, double* offset) {
  for (int k = 0; k < set.count; ++k) offset[k] = slot[set.lines[static_cast<std::size_t>(k)].source];
}

bool line_offsets(const LineSet& set, const double* lower, const double* upper, int m, double relax,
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
bool walk_lines(const LineSet& set, const int* near, int near_count, const double* offset, double eps,
                WalkResult& out) {
  std::array<int, kMaxLines> dq;
  // corner[j]: where chain lines dq[j] and dq[j + 1] meet, computed once when dq[j + 1] is pushed
  // (each is tested against several later lines).
  std::array<Vec2, kMaxLines> corner;
  int head = 0, tail = 0;
  auto line = [&](int k) -> const BoundLine& { return set.lines[static_cast<std::size_t>(k)]; };
  auto outside = [&](int k, const Vec2& p) { return line(k).normal.dot(p) > offset[k] + eps; };
  auto at = [](auto& array, int j) -> auto& { return array[static_cast<std::size_t>(j)]; };
  for (int index = 0; index < near_count; ++index) {
    const int k = near[index];
    while (tail - head > 1 && outside(k, at(corner, tail - 2))) --tail;
    while (tail - head > 1 && outside(k, at(corner, head))) ++head;
    if (tail - head > 0) {
      const int back = at(dq, tail - 1);
      const Vec2& nb = line(back).normal;
      const Vec2& nk = line(k).normal;
      if (std::abs(cross2(nb, nk)) < kParallel) {
        if (nb.dot(nk) < 0) return false;  // opposite lines with nothing between: empty
        if (offset[k] < offset[back]) {
          --tail;  // the new line is the tighter of two parallel ones
        } else {
          continue;
        }
      }
    }
    if (tail - head > 0) {
      const int back = at(dq, tail - 1);
      at(corner, tail - 1) = meet(line(back), offset[back], line(k), offset[k]);
    }
    at(dq, tail++) = k;
  }
  while (tail - head > 2 && outside(at(dq, head), at(corner, tail - 2))) --tail;
  while (tail - head > 2 && outside(at(dq, tail - 1), at(corner, head))) ++head;
  if (tail - head < 3) return false;
  out.count = tail - head;
  for (int k = 0; k < out.count; ++k) {
    at(out.edge, k) = at(dq, head + k);
    if (k + 1 < out.count) at(out.vertex, k) = at(corner, head + k);
  }
  const int last = at(dq, tail - 1), first = at(dq, head);
  at(out.vertex, out.count - 1) = meet(line(last), offset[last], line(first), offset[first]);
  return true;
}

// The edge walk over every line that can cut the polygon.
bool walk(const LineSet& set, const double* offset, const Extent& extent, WalkResult& out) {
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

}  // namespace

namespace detail {
// PolygonHint's private state for the walk below.
struct HintAccess {
  using Cycle = PolygonHint::Cycle;
  using Corner = PolygonHint::Corner;
  using Check = PolygonHint::Check;
  // The polygon of a cycle's edges for these offsets (by slot), when it is the feasible polygon:
  // each edge has non-negative length and every cable line holds at the vertex farthest along
  // its normal (the vertex whose edges bracket it in angle), within the walk's tolerance. The
  // cycle came from a walk at this pose, so consecutive edges turn left by less than π and the
  // polygon is bounded; the edges' own lines hold by construction and the box lines lie outside
  // every strip. Then the polygon is the intersection of all the half-planes, which is what the
  // walk computes. Vertices are computed as meet() does, so a hit is bit for bit the walk's answer.
  // Vertex k of a cycle: meet()'s arithmetic, two lanes at a time.
  static Lanes vertex(const PolygonHint::Corner& k, const double* slot) {
    const double ca = slot[k.slot_a], cb = slot[k.slot_b];
    return (Lanes{ca, ca} * load_lanes(k.from_a) + Lanes{cb, cb} * load_lanes(k.from_b)) *
           Lanes{k.inverse, k.inverse};
  }
  // The check's line holds at vertex v within the walk's tolerance (false for NaN).
  static bool holds(const PolygonHint::Check& check, Lanes v, const double* slot, double eps) {
    return lane_sum(load_lanes(check.normal) * v) <= slot[check.slot] + eps;
  }
  static bool polygon(const Cycle& cycle, const double* slot, double eps, WalkResult& out) {
    const int c = cycle.count;
    // Vertex by vertex, each edge and check as soon as its vertices are known: a wrong cycle
    // usually fails early, and a right one takes the same branches every time.
    const PolygonHint::Check* check = cycle.check.data();
    Lanes previous{};
    for (int j = 0; j < c; ++j) {
      const PolygonHint::Corner& k = cycle.corner[static_cast<std::size_t>(j)];
      const Lanes v = vertex(k, slot);
      store_lanes(v, out.vertex[static_cast<std::size_t>(j)]);
      if (j > 0 && !(lane_sum(load_lanes(k.from_b) * (v - previous)) >= -eps)) return false;  // along edge j
      for (const PolygonHint::Check* const end = check + k.checks; check != end; ++check) {
        if (!holds(*check, v, slot, eps)) return false;
      }
      previous = v;
    }
    const Lanes first = load_lanes(out.vertex[0]);
    if (!(lane_sum(load_lanes(cycle.corner[0].from_b) * (first - previous)) >= -eps)) return false;  // edge 0
    out.count = c;
    out.binding_mask = cycle.binding_mask;
    return true;
  }
  // Tries the remembered cycles, most recent first; a hit moves to the front.
  static bool polygon(PolygonHint& hint, std::uint64_t solver, const double* slot, double eps,
                      WalkResult& out) {
    forget_other(hint, solver);
    for (int q = 0; q < hint.cycles_; ++q) {
      const int at = hint.order_[static_cast<std::size_t>(q)];
      if (polygon(hint.cycle_[static_cast<std::size_t>(at)], slot, eps, out)) {
        to_front(hint, q);
        ++hint.hits_;
        return true;
      }
    }
    ++hint.misses_;
    return false;
  }
  // After a miss, the walk over fewer lines: the most recent cycle's edges and the cable lines that
  // cut its polygon (those failing their check). Its polygon contains the feasible one, and is that
  // polygon when no other line cuts it; the cycle found is proven like a remembered one, so the
  // answer is still the walk's. A proven cycle becomes the most recent. False (and the full walk
  // decides) when there is no cycle to start from or the proof fails.
  static bool repair(PolygonHint& hint, std::uint64_t solver, const LineSet& set, const double* slot,
                     const double* offset, double eps, WalkResult& out) {
    if (hint.solver_ != solver || hint.cycles_ == 0) return false;
    const Cycle& recent = hint.cycle_[static_cast<std::size_t>(hint.order_[0])];
    std::uint32_t lines = recent.edges;
    const PolygonHint::Check* check = recent.check.data();
    for (int j = 0; j < recent.count; ++j) {
      const PolygonHint::Corner& k = recent.corner[static_cast<std::size_t>(j)];
      const Lanes v = vertex(k, slot);
      for (const PolygonHint::Check* const end = check + k.checks; check != end; ++check) {
        if (!holds(*check, v, slot, eps)) lines |= bit(check->line);
      }
    }
    std::array<int, kMaxLines> near;
    int near_count = 0;
    for (; lines != 0; lines &= lines - 1)
      near[static_cast<std::size_t>(near_count++)] = __builtin_ctz(lines);
    WalkResult walked;
    if (!walk_lines(set, near.data(), near_count, offset, eps, walked)) return false;
    if (!build(set, walked.edge.data(), walked.count, spare(hint)) || !polygon(spare(hint), slot, eps, out)) {
      drop_spare(hint);
      return false;
    }
    install(hint);
    ++hint.repairs_;
    return true;
  }
  // The remembered cycles for this factorisation, most recent first (for many wrenches at once).
  static int cycles(PolygonHint& hint, std::uint64_t solver,
                    std::array<const Cycle*, PolygonHint::kCycles>& out) {
    forget_other(hint, solver);
    for (int q = 0; q < hint.cycles_; ++q)
      out[static_cast<std::size_t>(q)] =
          &hint.cycle_[static_cast<std::size_t>(hint.order_[static_cast<std::size_t>(q)])];
    return hint.cycles_;
  }
  // Where a remembered cycle is kept (0 .. kCycles - 1).
  static int slot(const PolygonHint& hint, const Cycle* cycle) {
    return static_cast<int>(cycle - hint.cycle_.data());
  }
  // One wrench none of the remembered cycles decided (tried elsewhere): a miss.
  static void miss(PolygonHint& hint, std::uint64_t solver) {
    forget_other(hint, solver);
    ++hint.misses_;
  }
  // One wrench decided by this remembered cycle elsewhere: a hit, and the cycle becomes the most recent.
  static void credit(PolygonHint& hint, const Cycle* cycle) {
    const auto at = static_cast<std::int8_t>(cycle - hint.cycle_.data());
    int q = 0;
    while (q + 1 < hint.cycles_ && hint.order_[static_cast<std::size_t>(q)] != at) ++q;
    to_front(hint, q);
    ++hint.hits_;
  }
  // Remembers a walk's cycle as the most recent, in place of the least recent.
  static void keep(PolygonHint& hint, std::uint64_t solver, const LineSet& set, const WalkResult& w) {
    adopt(hint, solver);
    // Only the 8-cable walk (20 lines) is remembered.
    if (set.count > PolygonHint::kLines) return;
    if (build(set, w.edge.data(), w.count, spare(hint))) {
      install(hint);
    } else {
      drop_spare(hint);
    }
  }

 private:
  // A hint last used by another factorisation (another pose) has no cycle for this one.
  static void forget_other(PolygonHint& hint, std::uint64_t solver) {
    if (hint.solver_ != solver) hint.cycles_ = 0;
  }
  static void adopt(PolygonHint& hint, std::uint64_t solver) {
    forget_other(hint, solver);
    hint.solver_ = solver;
  }
  // The slot the next cycle is built in: a free one, else the least recent.
  static Cycle& spare(PolygonHint& hint) {
    const int at = hint.order_[static_cast<std::size_t>(std::min(hint.cycles_, PolygonHint::kCycles - 1))];
    Cycle& cycle = hint.cycle_[static_cast<std::size_t>(at)];
    cycle.serial = ++hint.builds_;
    return cycle;
  }
  // The spare holds no usable cycle: when it was the least recent one, it no longer counts.
  static void drop_spare(PolygonHint& hint) {
    hint.cycles_ = std::min(hint.cycles_, PolygonHint::kCycles - 1);
  }
  // The spare becomes the most recent cycle.
  static void install(PolygonHint& hint) {
    hint.cycles_ = std::min(hint.cycles_ + 1, PolygonHint::kCycles);
    to_front(hint, hint.cycles_ - 1);
  }
  // The cycle at place q of the recency order becomes the most recent.
  static void to_front(PolygonHint& hint, int q) {
    const std::int8_t at = hint.order_[static_cast<std::size_t>(q)];
    for (int r = q; r > 0; --r)
      hint.order_[static_cast<std::size_t>(r)] = hint.order_[static_cast<std::size_t>(r - 1)];
    hint.order_[0] = at;
  }
  // The cycle of these edges (line indices, increasing, as walk() lists them). False unless it is
  // one polygon's: only cable lines (a box edge's offset depends on the limits), each edge turning
  // left of the one before by less than π (a positive crossing), once around.
  static bool build(const LineSet& set, const int* edge, int count, Cycle& cycle) {
    auto line = [&](int k) -> const BoundLine& { return set.lines[static_cast<std::size_t>(k)]; };
    if (count < 3 || count > PolygonHint::kLines || set.count > PolygonHint::kLines) return false;
    cycle.binding_mask = 0;
    cycle.edges = 0;
    for (int j = 0; j < count; ++j) {
      const int a_line = edge[j], b_line = edge[j + 1 < count ? j + 1 : 0];
      if (j + 1 < count && !(a_line < b_line)) return false;
      const BoundLine& a = line(a_line);
      const BoundLine& b = line(b_line);
      const double crossing = cross2(a.normal, b.normal);
      if (a.cable < 0 || !(crossing > 0)) return false;
      cycle.binding_mask |= bit(a.cable);
      cycle.edges |= bit(a_line);
      cycle.corner[static_cast<std::size_t>(j)] = PolygonHint::Corner{{b.normal.y(), -b.normal.x()},
                                                                      {-a.normal.y(), a.normal.x()},
                                                                      1.0 / crossing,
                                                                      a.source,
                                                                      b.source,
                                                                      0};
    }
    cycle.count = static_cast<std::int8_t>(count);
    // Each cable line that is no edge is checked at the vertex whose edges bracket it in angle;
    // lines before the first edge or after the last are bracketed by the closing vertex. Listed by
    // vertex, the order the checks run in, the closing vertex's last.
    const auto others = static_cast<std::uint32_t>(set.cable_lines) & ~cycle.edges;
    int checks = 0;
    auto add = [&](std::uint32_t lines) {
      const int first = checks;
      for (; lines != 0; lines &= lines - 1) {
        const int k = __builtin_ctz(lines);
        cycle.check[static_cast<std::size_t>(checks++)] = PolygonHint::Check{
            {line(k).normal.x(), line(k).normal.y()}, line(k).source, static_cast<std::int8_t>(k)};
      }
      return static_cast<std::int8_t>(checks - first);
    };
    auto above = [](int k) { return ~((std::uint32_t{2} << k) - 1); };  // the lines after line k
    auto below = [](int k) { return (std::uint32_t{1} << k) - 1; };     // the lines before line k
    for (int j = 0; j + 1 < count; ++j)
      cycle.corner[static_cast<std::size_t>(j)].checks = add(others & above(edge[j]) & below(edge[j + 1]));
    const std::int8_t before_first = add(others & below(edge[0]));
    cycle.corner[static_cast<std::size_t>(count - 1)].checks =
        static_cast<std::int8_t>(before_first + add(others & above(edge[count - 1])));
    return true;
  }
};
}  // namespace detail

namespace {

// The walk's polygon for the offsets by slot (fill_slots()). With a hint: from one of its cycles
// when one still forms it (unless `tried`: the caller has tried them), else from the shorter walk
// of HintAccess::repair(), else from the whole walk, whose cycle the hint keeps. The radius is
// computed here when the whole walk is needed and fill_slots() left it out.
bool hinted_walk(const LineSet& set, std::uint64_t solver, const double* lower, const double* upper,
                 const double* slot, Extent& extent, PolygonHint* hint, WalkResult& w, bool tried = false) {
  std::array<double, kMaxLines> offset;  // gathered before any use
  if (hint != nullptr) {
    const double eps = 1e-12 * extent.box;  // walk()'s tolerance
    if (!tried && detail::HintAccess::polygon(*hint, solver, slot, eps, w)) return true;
    gather_offsets(set, slot, offset.data());
    if (detail::HintAccess::repair(*hint, solver, set, slot, offset.data(), eps, w)) return true;
    extent.radius = parallelogram_radius(set, lower, upper, 0.0);
  } else {
    gather_offsets(set, slot, offset.data());
  }
  const bool found = walk(set, offset.data(), extent, w);
  if (!found) return false;
  w.binding_mask = 0;
  for (int k = 0; k < w.count; ++k) {
    const int cable = set.lines[static_cast<std::size_t>(w.edge[static_cast<std::size_t>(k)])].cable;
    if (cable >= 0) w.binding_mask |= bit(cable);
  }
  if (hint != nullptr) detail::HintAccess::keep(*hint, solver, set, w);
  return true;
}

// Vertex k is where edge k meets edge k + 1.
void walk_polygon(const LineSet& set, const WalkResult& w, detail::Polygon& polygon) {
  polygon.vertex_count = w.count;
  polygon.binding_mask = 0;
  for (int k = 0; k < w.count; ++k) {
    polygon.vertices[static_cast<std::size_t>(k)] = w.vertex[static_cast<std::size_t>(k)];
    const int cable = set.lines[static_cast<std::size_t>(w.edge[static_cast<std::size_t>(k)])].cable;
    if (cable >= 0) polygon.binding_mask |= bit(cable);
  }
}

// Smallest distance of τ to its limits, and the cables that miss them by more than `tol`.
double tension_margin(const CableVector& tau, const CableVector& tmin, const CableVector& tmax, double tol,
                      std::uint32_t& violated) {
  double margin = std::numeric_limits<double>::infinity();
  violated = 0;
  for (int i = 0; i < tau.size(); ++i) {
    const double slack = std::min(tau[i] - tmin[i], tmax[i] - tau[i]);
    margin = std::min(margin, slack);
    if (slack < -tol) violated |= bit(i);
  }
  return margin;
}

// The plane part of the null basis, column-major with leading dimension m: what both the
// solver's orthonormal N and an arbitrary basis given to polygon_distribution provide.
struct PlaneView {
  const double* data;
  int m;
  [[nodiscard]] double operator()(int i, int c) const { return data[i + c * m]; }
};

// The m = n + 2 distribution once the lines are known (the solver caches them per pose).
// M > 0 fixes the cable count at compile time (the solver's 8-cable path); 0 reads it from τ_p.
template <int M>
TensionDistribution polygon_solve(const LineSet& set, const CableVector& particular, PlaneView basis,
                                  const CableVector& tmin, const CableVector& tmax,
                                  PolygonHint* hint = nullptr, std::uint64_t solver = 0) {
  const int m = M > 0 ? M : static_cast<int>(particular.size());
  const double tol = kTensionTolerance * limit_scale(tmin, tmax);
  std::array<double, kMaxCables> lower, upper;
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tmin[i] - particular[i];
    upper[static_cast<std::size_t>(i)] = tmax[i] - particular[i];
  }
  std::array<double, kMaxLines> offset;
  Extent extent;
  WalkResult w;
  detail::Polygon polygon;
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
    const Vec2 c = detail::area_centroid(w.vertex.data(), w.count, area);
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
    best = detail::area_centroid(polygon.vertices.data(), polygon.vertex_count, area);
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
  if (detail::least_widening(rows.data(), lower.data(), upper.data(), m, least)) {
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
  while (hi - lo > 0.25 * tol) {
    const double mid = 0.5 * (lo + hi);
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

bool hinted_polygon(const LineSet& set, std::uint64_t solver, const double* basis, const double* particular,
                    const double* lower, const double* upper, const double* slot, double tolerance,
                    const CableVector& tmin, const CableVector& tmax, PolygonHint& hint, HintedAnswer& out,
                    bool missed);

bool hinted_eight_cables(const LineSet& set, std::uint64_t solver, const double* pinv, const double* basis,
                         const Vec6& f, const CableVector& tmin, const CableVector& tmax, PolygonHint& hint,
                         HintedAnswer& out, bool missed = false) {
  constexpr int m = 8;
  if (set.constant != 0 || set.box_a < 0 || tmin.size() != m || tmax.size() != m) return false;
  alignas(16) std::array<double, m> particular;
  particular_solution<m>(pinv, m, f, particular.data());
  alignas(16) std::array<double, 2 * m + 1> slot;
  alignas(16) std::array<double, m> lower, upper;
  const Lanes zero{0.0, 0.0};
  // usable_inputs() and limit_scale() folded into the one pass over the limits: lo * 0 is NaN
  // unless tmin and τ_p are finite, and every column of W⁺ is non-zero (W W⁺ = I), so a wrench
  // entry that is not finite makes some τ_p,i not finite.
  Lanes probe = zero, largest{1.0, 1.0};
  for (int j = 0; j < m; j += 2) {
    const Lanes p = load_lanes(&particular[static_cast<std::size_t>(j)]);
    const Lanes tl = load_lanes(&tmin[j]), th = load_lanes(&tmax[j]);
    const Lanes lo = tl - p, up = th - p;
    probe += lo * 0.0 + up * 0.0;
    const Lanes al = lane_abs(tl), ah = lane_abs(th);
    largest = largest < al ? al : largest;
    largest = largest < ah ? ah : largest;
    const Lanes scale = load_lanes(&set.scale[static_cast<std::size_t>(j)]);
    store_lanes(lo, &lower[static_cast<std::size_t>(j)]);
    store_lanes(up, &upper[static_cast<std::size_t>(j)]);
    store_lanes((up + zero) * scale, &slot[static_cast<std::size_t>(j)]);
    store_lanes((zero - lo) * scale, &slot[static_cast<std::size_t>(j + m)]);
  }
  if (!(lane_sum(probe) == 0)) return false;
  const double tolerance = kTensionTolerance * std::max(largest[0], largest[1]);  // limit_scale()'s
  double reach = 0;
  for (const int i : {set.box_a, set.box_b}) {
    reach = std::max({reach, std::abs(lower[static_cast<std::size_t>(i)] - 0.0),
                      std::abs(upper[static_cast<std::size_t>(i)] + 0.0)});
  }
  slot[2 * m] = walk_box(set.box_gain, reach);
  return hinted_polygon(set, solver, basis, particular.data(), lower.data(), upper.data(), slot.data(),
                        tolerance, tmin, tmax, hint, out, missed);
}

// hinted_eight_cables() once τ_p, the offsets by slot (the box in the last) and the tolerance are known.
bool hinted_polygon(const LineSet& set, std::uint64_t solver, const double* basis, const double* particular,
                    const double* lower, const double* upper, const double* slot, double tolerance,
                    const CableVector& tmin, const CableVector& tmax, PolygonHint& hint, HintedAnswer& out,
                    bool missed) {
  constexpr int m = 8;
  const double box = slot[2 * m];
  out.tried = true;
  const double eps = 1e-12 * box;  // walk()'s tolerance
  if (missed) detail::HintAccess::miss(hint, solver);
  if (missed || !detail::HintAccess::polygon(hint, solver, slot, eps, out.w)) {
    Extent extent;  // the radius is computed by hinted_walk() if the whole walk runs
    extent.box = box;
    if (!hinted_walk(set, solver, lower, upper, slot, extent, &hint, out.w, true)) return false;
  }
  const Vec2 c = detail::area_centroid(out.w.vertex.data(), out.w.count, out.area);
  const Lanes cx{c.x(), c.x()}, cy{c.y(), c.y()};
  Lanes margin{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int j = 0; j < m; j += 2) {
    const Lanes lo = load_lanes(&tmin[j]), hi = load_lanes(&tmax[j]);
    const Lanes tau =
        load_lanes(particular + j) + (load_lanes(basis + j) * cx + load_lanes(basis + m + j) * cy);
    store_lanes(tau, &out.tension[static_cast<std::size_t>(j)]);
    const Lanes below = tau - lo, above = hi - tau;
    const Lanes slack = above < below ? above : below;  // std::min(below, above)
    margin = slack < margin ? slack : margin;
  }
  out.margin = std::min(margin[0], margin[1]);
  return !(out.margin < -tolerance);
}

// The 8-cable solve when the hinted path did not answer: τ_p, then the walk.
TensionDistribution walked_eight_cables(const LineSet& set, std::uint64_t solver, const double* pinv,
                                        const double* basis, const Vec6& f, const CableVector& tmin,
                                        const CableVector& tmax, PolygonHint* hint) {
  CableVector particular(8);
  particular_solution<8>(pinv, 8, f, particular.data());
  return polygon_solve<8>(set, particular, PlaneView{basis, 8}, tmin, tmax, hint, solver);
}

// Built in place in the caller's return value (a prvalue: no copy of the 700-byte result).
TensionDistribution feasible_distribution(const HintedAnswer& answer) {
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

// ------------------------------------------------- many wrenches at one pose, four at a time

// Quads never cross a call between the two builds below (the helpers are inlined, the kernels
// take pointers), so GCC's note that AVX changes how they would be passed does not apply. GCC
// gives it when the file ends, so it is off for the whole file.
#pragma GCC diagnostic ignored "-Wpsabi"

// Four wrenches in the four lanes of one vector. Each lane does hinted_eight_cables()'s
// arithmetic for its wrench in the same order (τ_p as Eigen's product sums it, column by column),
// so each answer is that path's to the bit, and one vector operation does a step of a cycle's
// proof for four wrenches. The kernels are built twice, for AVX2 (one instruction per operation)
// and for the x86-64 baseline (two SSE2 instructions), and quad_kernels() picks one set at start.
using Quad = double __attribute__((vector_size(32)));
using QuadMask = std::int64_t __attribute__((vector_size(32)));
constexpr int kQuad = 4;
// Loads of a vector from any double (the vectors' own alignment is their size). typedef, not
// using: Clang 14 drops aligned() from an alias declaration, then loads with vmovaps/movaps, which
// fault on a double that is not 32 (16) bytes aligned.
// NOLINTBEGIN(modernize-use-using)
typedef double UnalignedQuad __attribute__((vector_size(32), aligned(8), may_alias));
typedef double UnalignedLanes __attribute__((vector_size(16), aligned(8), may_alias));
// NOLINTEND(modernize-use-using)
constexpr std::size_t kCorners = std::tuple_size_v<decltype(detail::HintAccess::Cycle::corner)>;
constexpr std::size_t kChecks = std::tuple_size_v<decltype(detail::HintAccess::Cycle::check)>;

inline Quad splat(double x) { return Quad{x, x, x, x}; }
// __builtin_bit_cast, not std::bit_cast: a call to a function built without AVX that takes or
// returns a Quad would change the ABI inside the AVX2 kernels (Clang refuses it).
inline Quad quad_abs(const Quad& x) {
  return __builtin_bit_cast(
      Quad, __builtin_bit_cast(QuadMask, x) & QuadMask{INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX});
}
// The lanes of a mask as bits 0-3, and a mask from such bits.
struct BaselineIsa {
  static int bits(const QuadMask& m) {
    return static_cast<int>((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
  }
};
#if defined(__x86_64__)
struct Avx2Isa {
  [[gnu::target("avx2")]] static int bits(const QuadMask& m) {
    return __builtin_ia32_movmskpd256(__builtin_bit_cast(Quad, m));
  }
};
#endif
// clang-format off
const std::array<QuadMask, 16> kLaneMasks{
    QuadMask{0, 0, 0, 0},
    QuadMask{-1, 0, 0, 0},
    QuadMask{0, -1, 0, 0},
    QuadMask{-1, -1, 0, 0},
    QuadMask{0, 0, -1, 0},
    QuadMask{-1, 0, -1, 0},
    QuadMask{0, -1, -1, 0},
    QuadMask{-1, -1, -1, 0},
    QuadMask{0, 0, 0, -1},
    QuadMask{-1, 0, 0, -1},
    QuadMask{0, -1, 0, -1},
    QuadMask{-1, -1, 0, -1},
    QuadMask{0, 0, -1, -1},
    QuadMask{-1, 0, -1, -1},
    QuadMask{0, -1, -1, -1},
    QuadMask{-1, -1, -1, -1},
};
// clang-format on

// A remembered cycle with its constants already in every lane (made once per batch, used by
// every group of four).
struct QuadCycle {
  struct Corner {
    Quad from_a[2], from_b[2], inverse;
    int slot_a, slot_b, checks;
  };
  struct Check {
    Quad normal[2];
    int slot;
  };
  std::array<Corner, kCorners> corner;
  std::array<Check, kChecks> check;
  int count = 0;
  std::uint32_t binding_mask = 0;
  const detail::HintAccess::Cycle* source = nullptr;  // the hint's cycle it was made from
  std::uint32_t serial = 0;                           // and that cycle's build
};

[[gnu::always_inline]] inline void quad_expand(const detail::HintAccess::Cycle& cycle, QuadCycle& out) {
  out.count = cycle.count;
  int checks = 0;
  for (int j = 0; j < cycle.count; ++j) {
    const detail::HintAccess::Corner& k = cycle.corner[static_cast<std::size_t>(j)];
    QuadCycle::Corner& q = out.corner[static_cast<std::size_t>(j)];
    q.from_a[0] = splat(k.from_a[0]);
    q.from_a[1] = splat(k.from_a[1]);
    q.from_b[0] = splat(k.from_b[0]);
    q.from_b[1] = splat(k.from_b[1]);
    q.inverse = splat(k.inverse);
    q.slot_a = k.slot_a;
    q.slot_b = k.slot_b;
    q.checks = k.checks;
    checks += k.checks;
  }
  for (int c = 0; c < checks; ++c) {
    const detail::HintAccess::Check& k = cycle.check[static_cast<std::size_t>(c)];
    QuadCycle::Check& q = out.check[static_cast<std::size_t>(c)];
    q.normal[0] = splat(k.normal[0]);
    q.normal[1] = splat(k.normal[1]);
    q.slot = k.slot;
  }
  out.binding_mask = cycle.binding_mask;
  out.source = &cycle;
  out.serial = cycle.serial;
}

// What every group of a batch shares: the pose's W⁺, N, limits and scales in every lane.
struct QuadJob {
  std::array<Quad, 8 * 6> pinv;  // column-major, as W⁺
  std::array<Quad, 8 * 2> basis;
  std::array<Quad, 8> tmin, tmax, scale;
  Quad two_gain;  // 2 box_gain, as walk_box() multiplies
  double tolerance = 0;
  int box_a = -1, box_b = -1;
};

// How a lane stands after the vector work.
enum class Lane : std::uint8_t {
  Open,     // no cycle tried so far forms its polygon
  Decided,  // margin holds the answer; `by` formed the polygon
  Cold,     // `by` formed the polygon but its centroid misses the limits: the walk without hint
  Scalar,   // left to summarise() with the hint (a degenerate polygon, an input not finite)
  Unused    // past the end of the batch
};

// One group of four wrenches.
struct QuadLanes {
  std::array<Quad, 8> particular;
  std::array<Quad, 2 * 8 + 1> slot;  // fill_slots()'s layout
  Quad eps;
  int open = 0;  // bit l: lane l is still Open
  std::array<Lane, kQuad> state;
  Quad margin;  // of the Decided lanes
  // The cycle that formed a Decided or Cold lane's polygon: valid until a miss rebuilds a slot, so
  // it is credited at once; the binding mask is kept apart.
  std::array<const detail::HintAccess::Cycle*, kQuad> by;
  std::array<std::uint32_t, kQuad> binding;
  int credited = 0;  // bit l: lane l's hit is counted
  // The whole distribution of the Decided lanes (solve()'s; not kept for summarise()).
  std::array<Quad, 8> tension;
  Quad area;
  std::array<Quad, kCorners> vx, vy;  // a lane's first count[l] vertices
  std::array<int, kQuad> count;
};

// hinted_eight_cables() up to the proof, for four lanes.
template <class Isa>
[[gnu::always_inline]] inline void quad_prepare(const QuadJob& job, const double* const* wrench, int lanes,
                                                QuadLanes& g) {
  constexpr int m = 8;
  // The four wrenches transposed in registers (built lane by lane, the compiler went through
  // memory, and a 32-byte load of two 16-byte stores stalls).
  std::array<Quad, kQuad> head;   // components 0-3 of each wrench
  std::array<Lanes, kQuad> tail;  // components 4-5
  for (int l = 0; l < kQuad; ++l) {
    head[static_cast<std::size_t>(l)] = *reinterpret_cast<const UnalignedQuad*>(wrench[l]);
    tail[static_cast<std::size_t>(l)] = *reinterpret_cast<const UnalignedLanes*>(wrench[l] + 4);
  }
  const Quad even01 = __builtin_shufflevector(head[0], head[1], 0, 4, 2, 6);
  const Quad odd01 = __builtin_shufflevector(head[0], head[1], 1, 5, 3, 7);
  const Quad even23 = __builtin_shufflevector(head[2], head[3], 0, 4, 2, 6);
  const Quad odd23 = __builtin_shufflevector(head[2], head[3], 1, 5, 3, 7);
  const Lanes low01 = __builtin_shufflevector(tail[0], tail[1], 0, 2);
  const Lanes high01 = __builtin_shufflevector(tail[0], tail[1], 1, 3);
  const Lanes low23 = __builtin_shufflevector(tail[2], tail[3], 0, 2);
  const Lanes high23 = __builtin_shufflevector(tail[2], tail[3], 1, 3);
  const std::array<Quad, 6> f{__builtin_shufflevector(even01, even23, 0, 1, 4, 5),
                              __builtin_shufflevector(odd01, odd23, 0, 1, 4, 5),
                              __builtin_shufflevector(even01, even23, 2, 3, 6, 7),
                              __builtin_shufflevector(odd01, odd23, 2, 3, 6, 7),
                              __builtin_shufflevector(low01, low23, 0, 1, 2, 3),
                              __builtin_shufflevector(high01, high23, 0, 1, 2, 3)};
  Quad probe{}, reach{};
  for (int i = 0; i < m; ++i) {
    const auto at = static_cast<std::size_t>(i);
    Quad p = f[0] * job.pinv[at];
    for (int c = 1; c < 6; ++c)
      p = p + f[static_cast<std::size_t>(c)] * job.pinv[at + static_cast<std::size_t>(c * m)];
    g.particular[at] = p;
    const Quad lo = job.tmin[at] - p, up = job.tmax[at] - p;
    probe += lo * 0.0 + up * 0.0;  // NaN unless τ_p and the limits are finite
    g.slot[at] = (up + 0.0) * job.scale[at];
    g.slot[at + m] = (0.0 - lo) * job.scale[at];
    if (i == job.box_a || i == job.box_b) {
      const Quad a = quad_abs(lo - 0.0), b = quad_abs(up + 0.0);
      reach = reach < a ? a : reach;
      reach = reach < b ? b : reach;
    }
  }
  const Quad box = job.two_gain * reach + 1.0;  // walk_box()
  g.slot[2 * m] = box;
  g.eps = 1e-12 * box;
  g.open = Isa::bits(probe == 0.0) & ((1 << lanes) - 1);
  for (int l = 0; l < kQuad; ++l) {
    const auto at = static_cast<std::size_t>(l);
    g.state[at] = l >= lanes ? Lane::Unused : ((g.open >> l) & 1) != 0 ? Lane::Open : Lane::Scalar;
    g.by[at] = nullptr;
  }
  g.credited = 0;
}

// HintAccess::polygon() and the rest of hinted_eight_cables() for the open lanes of a group.
template <class Isa, bool Whole>
[[gnu::always_inline]] inline void quad_attempt(const QuadJob& job, const QuadCycle& cycle, QuadLanes& g) {
  constexpr int m = 8;
  std::array<Quad, kCorners> vx, vy;
  const Quad eps = g.eps, below = -eps;
  QuadMask ok = kLaneMasks[static_cast<std::size_t>(g.open)];
  const QuadCycle::Check* check = cycle.check.data();
  Quad px{}, py{};
  for (int j = 0; j < cycle.count; ++j) {
    const QuadCycle::Corner& k = cycle.corner[static_cast<std::size_t>(j)];
    const Quad ca = g.slot[static_cast<std::size_t>(k.slot_a)],
               cb = g.slot[static_cast<std::size_t>(k.slot_b)];
    const Quad x = (ca * k.from_a[0] + cb * k.from_b[0]) * k.inverse;
    const Quad y = (ca * k.from_a[1] + cb * k.from_b[1]) * k.inverse;
    vx[static_cast<std::size_t>(j)] = x;
    vy[static_cast<std::size_t>(j)] = y;
    if (j > 0) ok &= k.from_b[0] * (x - px) + k.from_b[1] * (y - py) >= below;  // edge j
    for (const QuadCycle::Check* const end = check + k.checks; check != end; ++check)
      ok &=
          check->normal[0] * x + check->normal[1] * y <= g.slot[static_cast<std::size_t>(check->slot)] + eps;
    if (Isa::bits(ok) == 0) return;
    px = x;
    py = y;
  }
  const QuadCycle::Corner& first = cycle.corner[0];
  ok &= first.from_b[0] * (vx[0] - px) + first.from_b[1] * (vy[0] - py) >= below;  // edge 0
  const int proven = Isa::bits(ok);
  if (proven == 0) return;
  g.open &= ~proven;
  // detail::area_centroid(), its first case: a polygon plainly not degenerate.
  const int count = cycle.count;
  const Quad ox = vx[0], oy = vy[0];
  Quad twice{}, mx{}, my{}, lx{}, ly{};
  Quad fx = ox - ox, fy = oy - oy;
  for (int k = 0; k < count; ++k) {
    const auto next = static_cast<std::size_t>(k + 1 < count ? k + 1 : 0);
    const Quad tx = vx[next] - ox, ty = vy[next] - oy;
    const Quad c = fx * ty - fy * tx;
    twice += c;
    mx += c * (fx + tx);
    my += c * (fy + ty);
    lx += quad_abs(tx - fx);
    ly += quad_abs(ty - fy);
    fx = tx;
    fy = ty;
  }
  const Quad l1 = lx + ly;
  const QuadMask plain = (twice > 1e-13 * l1 * l1) & (twice > 0.0);
  const Quad cx = ox + mx / (3.0 * twice), cy = oy + my / (3.0 * twice);
  // The margin with hinted_eight_cables()'s two accumulators (even and odd cables).
  constexpr double inf = std::numeric_limits<double>::infinity();
  Quad even = splat(inf), odd = splat(inf);
  for (int i = 0; i < m; ++i) {
    const auto at = static_cast<std::size_t>(i);
    const Quad tau = g.particular[at] + (job.basis[at] * cx + job.basis[at + m] * cy);
    if constexpr (Whole) g.tension[at] = ok != 0 ? tau : g.tension[at];
    const Quad low = tau - job.tmin[at], high = job.tmax[at] - tau;
    const Quad slack = high < low ? high : low;
    Quad& margin = (i % 2 == 0) ? even : odd;
    margin = slack < margin ? slack : margin;
  }
  const Quad margin = odd < even ? odd : even;  // std::min(even, odd)
  const int flat = ~Isa::bits(plain), outside = Isa::bits(margin < -job.tolerance);
  g.margin = ok != 0 ? margin : g.margin;
  if constexpr (Whole) {
    g.area = ok != 0 ? 0.5 * twice : g.area;
    for (int j = 0; j < count; ++j) {
      const auto at = static_cast<std::size_t>(j);
      g.vx[at] = ok != 0 ? vx[at] : g.vx[at];
      g.vy[at] = ok != 0 ? vy[at] : g.vy[at];
    }
  }
  for (int l = 0; l < kQuad; ++l) {
    if (((proven >> l) & 1) == 0) continue;
    const auto at = static_cast<std::size_t>(l);
    g.by[at] = cycle.source;
    g.binding[at] = cycle.binding_mask;
    g.count[at] = count;
    g.state[at] = ((flat >> l) & 1) != 0      ? Lane::Scalar
                  : ((outside >> l) & 1) != 0 ? Lane::Cold
                                              : Lane::Decided;
  }
}

[[gnu::always_inline]] inline void quad_job(const double* pinv, const double* basis, const LineSet& set,
                                            const double* tmin, const double* tmax, QuadJob& job) {
  constexpr int m = 8;
  for (int k = 0; k < 6 * m; ++k) job.pinv[static_cast<std::size_t>(k)] = splat(pinv[k]);
  for (int k = 0; k < 2 * m; ++k) job.basis[static_cast<std::size_t>(k)] = splat(basis[k]);
  for (int i = 0; i < m; ++i) {
    const auto at = static_cast<std::size_t>(i);
    job.tmin[at] = splat(tmin[i]);
    job.tmax[at] = splat(tmax[i]);
    job.scale[at] = splat(set.scale[at]);
  }
  job.two_gain = splat(2.0 * set.box_gain);
  job.box_a = set.box_a;
  job.box_b = set.box_b;
}

// Each cycle in turn on the lanes still open.
template <class Isa, bool Whole>
[[gnu::always_inline]] inline void quad_attempts(const QuadJob& job, const QuadCycle* const* cycle, int count,
                                                 QuadLanes& g) {
  for (int q = 0; q < count && g.open != 0; ++q) quad_attempt<Isa, Whole>(job, *cycle[q], g);
}

// Every function that writes or reads the vectors is built for one instruction set: a 32-byte
// load of what two 16-byte stores wrote stalls.
struct QuadKernels {
  void (*job)(const double*, const double*, const LineSet&, const double*, const double*, QuadJob&);
  void (*expand)(const detail::HintAccess::Cycle&, QuadCycle&);
  void (*prepare)(const QuadJob&, const double* const*, int, QuadLanes&);
  // One cycle on the open lanes, and each cycle in turn until no lane is open; [1] keeps the
  // whole distribution of the lanes it decides.
  std::array<void (*)(const QuadJob&, const QuadCycle&, QuadLanes&), 2> attempt;
  std::array<void (*)(const QuadJob&, const QuadCycle* const*, int, QuadLanes&), 2> attempts;
};
#if defined(__x86_64__)
[[gnu::target("avx2")]] void quad_job_avx2(const double* pinv, const double* basis, const LineSet& set,
                                           const double* tmin, const double* tmax, QuadJob& job) {
  quad_job(pinv, basis, set, tmin, tmax, job);
}
[[gnu::target("avx2")]] void quad_expand_avx2(const detail::HintAccess::Cycle& cycle, QuadCycle& out) {
  quad_expand(cycle, out);
}
[[gnu::target("avx2")]] void quad_prepare_avx2(const QuadJob& job, const double* const* wrench, int lanes,
                                               QuadLanes& g) {
  quad_prepare<Avx2Isa>(job, wrench, lanes, g);
}
template <bool Whole>
[[gnu::target("avx2")]] void quad_attempt_avx2(const QuadJob& job, const QuadCycle& cycle, QuadLanes& g) {
  quad_attempt<Avx2Isa, Whole>(job, cycle, g);
}
template <bool Whole>
[[gnu::target("avx2")]] void quad_attempts_avx2(const QuadJob& job, const QuadCycle* const* cycle, int count,
                                                QuadLanes& g) {
  quad_attempts<Avx2Isa, Whole>(job, cycle, count, g);
}
#endif
void quad_job_baseline(const double* pinv, const double* basis, const LineSet& set, const double* tmin,
                       const double* tmax, QuadJob& job) {
  quad_job(pinv, basis, set, tmin, tmax, job);
}
void quad_expand_baseline(const detail::HintAccess::Cycle& cycle, QuadCycle& out) { quad_expand(cycle, out); }
void quad_prepare_baseline(const QuadJob& job, const double* const* wrench, int lanes, QuadLanes& g) {
  quad_prepare<BaselineIsa>(job, wrench, lanes, g);
}
template <bool Whole>
void quad_attempt_baseline(const QuadJob& job, const QuadCycle& cycle, QuadLanes& g) {
  quad_attempt<BaselineIsa, Whole>(job, cycle, g);
}
template <bool Whole>
void quad_attempts_baseline(const QuadJob& job, const QuadCycle* const* cycle, int count, QuadLanes& g) {
  quad_attempts<BaselineIsa, Whole>(job, cycle, count, g);
}
std::atomic<bool> force_baseline_kernels{false};

const QuadKernels& quad_kernels() {
  static const QuadKernels baseline{quad_job_baseline,
                                    quad_expand_baseline,
                                    quad_prepare_baseline,
                                    {quad_attempt_baseline<false>, quad_attempt_baseline<true>},
                                    {quad_attempts_baseline<false>, quad_attempts_baseline<true>}};
  if (force_baseline_kernels.load(std::memory_order_relaxed)) return baseline;
#if defined(__x86_64__)
  static const QuadKernels chosen = __builtin_cpu_supports("avx2")
                                        ? QuadKernels{quad_job_avx2,
                                                      quad_expand_avx2,
                                                      quad_prepare_avx2,
                                                      {quad_attempt_avx2<false>, quad_attempt_avx2<true>},
                                                      {quad_attempts_avx2<false>, quad_attempts_avx2<true>}}
                                        : baseline;
  return chosen;
#else
  return baseline;
#endif
}

// ------------------------------------------------------------------------ general method (QP)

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

// ----------------------------------------------------------------------------------- detail

namespace detail {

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

Vec2 area_centroid(const Vec2* v, int count, double& area) {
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

bool feasible_polygon(const Vec2* rows, const double* lower, const double* upper, int m, Polygon& polygon) {
  LineSet set;
  build_lines(rows, m, set);
  std::array<double, kMaxLines> offset;
  Extent extent;
  WalkResult w;
  polygon.vertex_count = 0;
  polygon.binding_mask = 0;
  if (!line_offsets(set, lower, upper, m, 0.0, offset.data(), extent) || !walk(set, offset.data(), extent, w))
    return false;
  walk_polygon(set, w, polygon);
  return true;
}

bool clipped_polygon(const Vec2* rows, const double* lower, const double* upper, int m, Polygon& polygon) {
  LineSet set;
  build_lines(rows, m, set);
  std::array<double, kMaxLines> offset;
  Extent extent;
  polygon.vertex_count = 0;
  polygon.binding_mask = 0;
  if (!line_offsets(set, lower, upper, m, 0.0, offset.data(), extent)) return false;
  std::array<Vec2, 2 * kMaxLines + 8> current, next;
  std::array<int, 2 * kMaxLines + 8> current_edge, next_edge;  // line that made each edge (-1: box)
  int n = 4;
  const double box = extent.box;
  current[0] = Vec2(-box, -box), current[1] = Vec2(box, -box), current[2] = Vec2(box, box),
  current[3] = Vec2(-box, box);
  current_edge.fill(-1);
  for (int k = 0; k < set.count; ++k) {
    const BoundLine& line = set.lines[static_cast<std::size_t>(k)];
    if (line.cable < 0) continue;
    int out = 0;
    for (int j = 0; j < n; ++j) {
      const Vec2& a = current[static_cast<std::size_t>(j)];
      const Vec2& b = current[static_cast<std::size_t>((j + 1) % n)];
      const double da = line.normal.dot(a) - offset[static_cast<std::size_t>(k)];
      const double db = line.normal.dot(b) - offset[static_cast<std::size_t>(k)];
      if (da <= 0) {
        next[static_cast<std::size_t>(out)] = a;
        next_edge[static_cast<std::size_t>(out++)] = current_edge[static_cast<std::size_t>(j)];
      }
      if ((da <= 0) != (db <= 0)) {
        next[static_cast<std::size_t>(out)] = a + (da / (da - db)) * (b - a);
        // Entering: the rest of edge j stays; leaving: the new edge runs along line k.
        next_edge[static_cast<std::size_t>(out++)] = da <= 0 ? k : current_edge[static_cast<std::size_t>(j)];
      }
    }
    n = out;
    current = next;
    current_edge = next_edge;
    if (n < 3) return false;
  }
  polygon.vertex_count = n;
  for (int j = 0; j < n; ++j) {
    polygon.vertices[static_cast<std::size_t>(j)] = current[static_cast<std::size_t>(j)];
    const int line = current_edge[static_cast<std::size_t>(j)];
    if (line >= 0) polygon.binding_mask |= bit(set.lines[static_cast<std::size_t>(line)].cable);
  }
  double area = 0;
  area_centroid(polygon.vertices.data(), n, area);
  return area > 0;
}

TensionDistribution polygon_distribution(const CableVector& particular, const PlaneBasis& basis,
                                         const CableVector& tension_min, const CableVector& tension_max) {
  const int m = static_cast<int>(particular.size());
  check_inputs(m, Vec6::Zero(), tension_min, tension_max);
  std::array<Vec2, kMaxCables> rows;
  rows.fill(Vec2::Zero());  // Eigen leaves a Vec2 unset; GCC cannot see that m rows are filled
  for (int i = 0; i < m; ++i) rows[static_cast<std::size_t>(i)] = basis.row(i).transpose();
  LineSet set;
  build_lines(rows.data(), m, set);
  return polygon_solve<0>(set, particular, PlaneView{basis.data(), m}, tension_min, tension_max);
}

TensionDistribution nearest_distribution(const CableVector& particular, const NullBasis& basis,
                                         const CableVector& tmin, const CableVector& tmax) {
  const int m = static_cast<int>(particular.size());
  const int k = static_cast<int>(basis.cols());
  check_inputs(m, Vec6::Zero(), tmin, tmax);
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
  while (hi - lo > 0.25 * tol) {
    const double mid = 0.5 * (lo + hi);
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

}  // namespace detail

// ----------------------------------------------------------------------------------- solver

namespace {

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
  // the solution; moving the pivot row gives every later access a fixed index, so the steps no
  // longer wait on one another through computed addresses. With the division started from the
  // search's value, this took the whole call from about 420 to 350 ns (indexing the rows through
  // a list of the rows left, as before, cost more than the arithmetic).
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
    // divisions here are one chain, which eight additions in a row made longer. n1 is projected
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
  Lanes shortest{1.0, 1.0};
  for (int j = 0; j < 4; ++j) {
    const Lanes p = load_lanes(&x[2 * j]);
    store_lanes(load_lanes(&tmin[2 * j]) - p, &lower[2 * j]);
    store_lanes(load_lanes(&tmax[2 * j]) - p, &upper[2 * j]);
    const Lanes squared = c0[j] * c0[j] + c1[j] * c1[j];
    shortest = squared < shortest ? squared : shortest;
  }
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
  const Vec2 c = detail::area_centroid(vertex, count, area);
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

bool TensionSolver::factor(const WrenchMatrix& w) {
  // Relaxed: the value only has to differ from every other factor() call's.
  static std::atomic<std::uint64_t> factorisations{0};
  id_ = factorisations.fetch_add(1, std::memory_order_relaxed) + 1;
  const int m = static_cast<int>(w.cols());
  cable_count_ = m;
  null_dimension_ = m - 6;
  full_rank_ = false;
  lines_.count = 0;
  if (m != 8 && !usable_wrench_matrix(w)) return false;
  pseudo_inverse_.resize(m, 6);
  null_basis_.resize(m, null_dimension_);
  std::array<Vec2, kMaxCables> rows;
  const bool ok = m == 8 ? factor_eight_cables(w, pseudo_inverse_.data(), null_basis_.data(), rows)
                         : factor_wrench_matrix(w, pseudo_inverse_.data(), null_basis_.data(), rows);
  if (!ok) return false;
  if (null_dimension_ == 2) build_lines(rows.data(), m, lines_);
  full_rank_ = true;
  return true;
}

TensionDistribution TensionSolver::solve(const Vec6& wrench, const CableVector& tension_min,
                                         const CableVector& tension_max, PolygonHint* hint) const {
  // m = 8 (the only cable count with a 2-D null space) from a remembered polygon or the walk; it
  // checks the inputs itself and leaves anything it does not decide to the code below (with the
  // hint only if it did not use it: the answer is the same without).
  PolygonHint* walk_hint = hint;
  if (null_dimension_ == 2 && full_rank_ && hint != nullptr) {
    HintedAnswer answer;
    if (hinted_eight_cables(lines_, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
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
    return walked_eight_cables(lines_, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
                               tension_max, walk_hint);
  }
  CableVector particular(cable_count_);
  particular_solution<0>(pseudo_inverse_.data(), cable_count_, wrench, particular.data());
  return detail::nearest_distribution(particular, null_basis_, tension_min, tension_max);
}

TensionSummary TensionSolver::summarise(const Vec6& wrench, const CableVector& tension_min,
                                        const CableVector& tension_max, PolygonHint* hint) const {
  auto from_solve = [&] {
    const TensionDistribution d = solve(wrench, tension_min, tension_max, hint);
    return TensionSummary{d.status, d.conflict_mask, d.margin};
  };
  if (null_dimension_ != 2 || !full_rank_) return from_solve();
  if (hint != nullptr) {
    HintedAnswer answer;
    if (hinted_eight_cables(lines_, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
                            tension_max, *hint, answer))
      return TensionSummary{TensionStatus::Feasible, 0, answer.margin};
    check_inputs(cable_count_, wrench, tension_min, tension_max);
    const TensionDistribution d =
        walked_eight_cables(lines_, id_, pseudo_inverse_.data(), null_basis_.data(), wrench, tension_min,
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
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tension_min[i] - particular[static_cast<std::size_t>(i)];
    upper[static_cast<std::size_t>(i)] = tension_max[i] - particular[static_cast<std::size_t>(i)];
  }
  std::array<double, 2 * m + 1> slot;
  Extent extent;
  WalkResult w;
  if (!fill_slots(lines_, lower.data(), upper.data(), m, 0.0, slot.data(), extent) ||
      !hinted_walk(lines_, id_, lower.data(), upper.data(), slot.data(), extent, nullptr, w))
    return from_solve();
  double area = 0;
  const Vec2 c = detail::area_centroid(w.vertex.data(), w.count, area);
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

namespace {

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
void many_eight_cables(const TensionSolver& solver, const LineSet& lines, std::uint64_t id,
                       const double* pinv, const double* basis, std::span<const Vec6> wrenches,
                       const CableVector& tension_min, const CableVector& tension_max, std::span<Out> out,
                       PolygonHint& h) {
  constexpr bool whole = std::is_same_v<Out, TensionDistribution>;
  constexpr int m = 8;
  const std::size_t n = wrenches.size();
  auto from = [](TensionDistribution&& d) -> Out {
    if constexpr (whole) {
      return std::move(d);
    } else {
      return TensionSummary{d.status, d.conflict_mask, d.margin};
    }
  };
  const QuadKernels& kernels = quad_kernels();
  QuadJob job;
  kernels.job(pinv, basis, lines, tension_min.data(), tension_max.data(), job);
  job.tolerance = kTensionTolerance * limit_scale(tension_min, tension_max);  // NaN limits: each lane's probe
  // The hint's cycles in every lane, made when first tried and remade when their slot is rebuilt.
  std::array<QuadCycle, PolygonHint::kCycles> made;
  std::array<const detail::HintAccess::Cycle*, PolygonHint::kCycles> cycle{};
  auto lanes_of = [&](const detail::HintAccess::Cycle* c) -> const QuadCycle& {
    QuadCycle& q = made[static_cast<std::size_t>(detail::HintAccess::slot(h, c))];
    if (q.source != c || q.serial != c->serial) kernels.expand(*c, q);
    return q;
  };
  QuadLanes g;
  // One summarise() or solve() after a miss counted here, from lane l's τ_p and offsets: the walk
  // (repaired or whole) straight away.
  auto after_miss = [&](const Vec6& f, int l) -> Out {
    alignas(16) std::array<double, m> particular, lower, upper;
    alignas(16) std::array<double, std::tuple_size_v<decltype(g.slot)>> slot;
    for (int i = 0; i < m; ++i) {
      const auto at = static_cast<std::size_t>(i);
      particular[at] = g.particular[at][l];
      lower[at] = tension_min[i] - particular[at];
      upper[at] = tension_max[i] - particular[at];
    }
    for (std::size_t i = 0; i < slot.size(); ++i) slot[i] = g.slot[i][l];
    HintedAnswer answer;
    if (hinted_polygon(lines, id, basis, particular.data(), lower.data(), upper.data(), slot.data(),
                       job.tolerance, tension_min, tension_max, h, answer, true)) {
      if constexpr (whole) {
        return feasible_distribution(answer);
      } else {
        return TensionSummary{TensionStatus::Feasible, 0, answer.margin};
      }
    }
    check_inputs(m, f, tension_min, tension_max);
    return from(walked_eight_cables(lines, id, pinv, basis, f, tension_min, tension_max,
                                    answer.tried ? nullptr : &h));
  };
  // A lane its cycle decided, as hinted_eight_cables() and feasible_distribution() give it, written
  // in place: a distribution is 512 bytes, and its vertices past vertex_count are left as they were.
  auto decided = [&](int l, Out& d) {
    const auto at = static_cast<std::size_t>(l);
    if constexpr (whole) {
      d.status = TensionStatus::Feasible;
      d.tension.resize(m);
      for (int i = 0; i < m; ++i) d.tension[i] = g.tension[static_cast<std::size_t>(i)][l];
      d.vertex_count = g.count[at];
      for (int j = 0; j < d.vertex_count; ++j) {
        const auto v = static_cast<std::size_t>(j);
        d.vertices[v] = Vec2(g.vx[v][l], g.vy[v][l]);
      }
      d.area = g.area[l];
      d.binding_mask = g.binding[at];
      d.conflict_mask = 0;
      d.margin = g.margin[l];
    } else {
      d = TensionSummary{TensionStatus::Feasible, 0, g.margin[l]};
    }
  };
  // Hits counted in lane order as soon as the lanes are decided, while their cycles still stand.
  auto credit = [&](int lanes) {
    for (int l = 0; l < lanes; ++l) {
      const auto at = static_cast<std::size_t>(l);
      if (((g.credited >> l) & 1) != 0 || (g.state[at] != Lane::Decided && g.state[at] != Lane::Cold))
        continue;
      detail::HintAccess::credit(h, g.by[at]);
      g.credited |= 1 << l;
    }
  };
  for (std::size_t k0 = 0; k0 < n; k0 += kQuad) {
    const int lanes = static_cast<int>(std::min<std::size_t>(kQuad, n - k0));
    std::array<const double*, kQuad> wrench;
    for (int l = 0; l < kQuad; ++l)
      wrench[static_cast<std::size_t>(l)] =
          wrenches[k0 + static_cast<std::size_t>(std::min(l, lanes - 1))].data();
    kernels.prepare(job, wrench.data(), lanes, g);
    int cycles = detail::HintAccess::cycles(h, id, cycle);
    std::array<const QuadCycle*, PolygonHint::kCycles> quads;
    for (int q = 0; q < cycles; ++q)
      quads[static_cast<std::size_t>(q)] = &lanes_of(cycle[static_cast<std::size_t>(q)]);
    if (g.open != 0) kernels.attempts[whole](job, quads.data(), cycles, g);
    credit(lanes);
    // Lane by lane in order, as one call after another: a cycle a miss finds is tried at once on
    // the lanes after it.
    for (int l = 0; l < lanes; ++l) {
      const auto at = static_cast<std::size_t>(l);
      const std::size_t k = k0 + at;
      switch (g.state[at]) {
        case Lane::Decided:
          decided(l, out[k]);
          break;
        case Lane::Cold:  // hinted_eight_cables() would return false after the hit: the cold walk
          check_inputs(m, wrenches[k], tension_min, tension_max);
          out[k] = from(
              walked_eight_cables(lines, id, pinv, basis, wrenches[k], tension_min, tension_max, nullptr));
          break;
        case Lane::Scalar:
          out[k] = one_wrench<Out>(solver, wrenches[k], tension_min, tension_max, &h);
          break;
        case Lane::Open: {
          g.open &= ~(1 << l);
          const detail::HintAccess::Cycle* front = cycles > 0 ? cycle[0] : nullptr;
          const std::uint32_t serial = front != nullptr ? front->serial : 0;
          out[k] = after_miss(wrenches[k], l);
          cycles = detail::HintAccess::cycles(h, id, cycle);
          if (cycles > 0 && (cycle[0] != front || cycle[0]->serial != serial) && g.open != 0) {
            kernels.attempt[whole](job, lanes_of(cycle[0]), g);
            credit(lanes);
          }
          break;
        }
        case Lane::Unused:
          break;
      }
    }
  }
}

}  // namespace

template <class Out>
void TensionSolver::many(std::span<const Vec6> wrenches, const CableVector& tension_min,
                         const CableVector& tension_max, std::span<Out> out, PolygonHint* hint) const {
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
  if (null_dimension_ != 2 || !full_rank_ || lines_.constant != 0 || lines_.box_a < 0 ||
      tension_min.size() != m || tension_max.size() != m) {
    for (std::size_t k = 0; k < wrenches.size(); ++k)
      out[k] = one_wrench<Out>(*this, wrenches[k], tension_min, tension_max, hint);
    return;
  }
  many_eight_cables<Out>(*this, lines_, id_, pseudo_inverse_.data(), null_basis_.data(), wrenches,
                         tension_min, tension_max, out, *hint);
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
  return line_offsets(lines_, lower.data(), upper.data(), m, tol, offset.data(), extent) &&
         walk(lines_, offset.data(), extent, w);
}

void detail::use_baseline_vector_kernels(bool baseline) {
  force_baseline_kernels.store(baseline, std::memory_order_relaxed);
}

bool detail::avx2_vector_kernels() { return quad_kernels().prepare != quad_prepare_baseline; }

bool detail::single_wrench_eight_cables(const WrenchMatrix& w, const Vec6& wrench,
                                        const CableVector& tension_min, const CableVector& tension_max,
                                        TensionDistribution& out) {
  if (w.cols() != 8) return false;
  check_inputs(8, wrench, tension_min, tension_max);
  return one_wrench_eight_cables(w, wrench, tension_min, tension_max, out);
}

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
