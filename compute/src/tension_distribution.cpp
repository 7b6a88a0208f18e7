#include "cablecell/compute/tension_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline std::uint32_t bit(int i) { return std::uint32_t{1} << static_cast<unsigned>(i); }

// Normals in [0, π) come first, in increasing angle; their opposites follow in the same order.
inline bool upper_half(const Vec2& v) { return v.y() > 0 || (v.y() == 0 && v.x() > 0); }

double limit_scale(const CableVector& tmin, const CableVector& tmax) {
  return std::max({1.0, tmin.cwiseAbs().maxCoeff(), tmax.cwiseAbs().maxCoeff()});
}

void check_inputs(int m, const Vec6& wrench, const CableVector& tmin, const CableVector& tmax) {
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
}

// ------------------------------------------------------------------------------ polygon walk

void build_lines(const Vec2* rows, int m, LineSet& set) {
  struct Item {
    Vec2 direction;
    double scale;
    int cable;
    bool upper;  // the line with outward normal `direction` bounds τ_i from above
  };
  std::array<Item, kMaxCables + 2> items;
  int n = 0;
  set.constant = 0;
  double best = 0;
  set.box_a = set.box_b = -1;
  for (int i = 0; i < m; ++i) {
    const double length = rows[i].norm();
    if (!(length > kNegligibleRow)) {
      set.constant |= bit(i);
      continue;
    }
    const Vec2 unit = rows[i] / length;
    items[static_cast<std::size_t>(n++)] =
        upper_half(unit) ? Item{unit, 1.0 / length, i, true} : Item{-unit, 1.0 / length, i, false};
  }
  for (int i = 0; i < m; ++i) {
    if (set.constant & bit(i)) continue;
    for (int j = i + 1; j < m; ++j) {
      if (set.constant & bit(j)) continue;
      const double c = std::abs(cross2(rows[i], rows[j]));
      if (c > best) best = c, set.box_a = i, set.box_b = j;
    }
  }
  if (set.box_a >= 0) {
    const Vec2& a = rows[set.box_a];
    const Vec2& b = rows[set.box_b];
    const double det = cross2(a, b);
    // Inverse of [a; b] is [b.y -a.y; -b.x a.x] / det.
    set.box_gain =
        std::max(std::abs(b.y()) + std::abs(a.y()), std::abs(b.x()) + std::abs(a.x())) / std::abs(det);
  }
  items[static_cast<std::size_t>(n++)] = Item{Vec2(1, 0), 1.0, -1, true};
  items[static_cast<std::size_t>(n++)] = Item{Vec2(0, 1), 1.0, -1, true};
  // Insertion sort: at most 18 items, and it keeps parallel lines adjacent.
  for (int i = 1; i < n; ++i) {
    const Item key = items[static_cast<std::size_t>(i)];
    int j = i - 1;
    while (j >= 0 && cross2(key.direction, items[static_cast<std::size_t>(j)].direction) > 0) {
      items[static_cast<std::size_t>(j + 1)] = items[static_cast<std::size_t>(j)];
      --j;
    }
    items[static_cast<std::size_t>(j + 1)] = key;
  }
  set.count = 2 * n;
  for (int k = 0; k < n; ++k) {
    const Item& it = items[static_cast<std::size_t>(k)];
    const auto cable = static_cast<std::int8_t>(it.cable);
    set.lines[static_cast<std::size_t>(k)] = BoundLine{it.direction, it.scale, cable, it.upper};
    set.lines[static_cast<std::size_t>(k + n)] = BoundLine{-it.direction, it.scale, cable, !it.upper};
  }
}

// Offsets of the lines (normal · λ <= offset) for strip bounds widened by `relax` newtons.
// Returns false when a constant cable misses its limits by more than `relax`.
bool line_offsets(const LineSet& set, const double* lower, const double* upper, int m, double relax,
                  double* offset, double& box) {
  for (int i = 0; i < m; ++i) {
    if ((set.constant & bit(i)) && (lower[i] > relax || upper[i] < -relax)) return false;
  }
  double reach = 0;
  if (set.box_a >= 0) {
    for (const int i : {set.box_a, set.box_b}) {
      reach = std::max({reach, std::abs(lower[i] - relax), std::abs(upper[i] + relax)});
    }
  }
  box = 2.0 * set.box_gain * reach + 1.0;
  for (int k = 0; k < set.count; ++k) {
    const BoundLine& line = set.lines[static_cast<std::size_t>(k)];
    if (line.cable < 0) {
      offset[k] = box;
    } else {
      const auto i = static_cast<std::size_t>(line.cable);
      offset[k] = (line.upper ? upper[i] + relax : relax - lower[i]) * line.scale;
    }
  }
  return true;
}

struct WalkResult {
  std::array<int, kMaxLines> edge{};  // line index of each edge, counter-clockwise
  int count = 0;
};

inline Vec2 meet(const BoundLine& a, double ca, const BoundLine& b, double cb) {
  const double det = cross2(a.normal, b.normal);
  return Vec2((ca * b.normal.y() - cb * a.normal.y()) / det, (a.normal.x() * cb - b.normal.x() * ca) / det);
}

// The edge walk: lines in angular order, each new line trims the chain of edges from both ends
// (half-plane intersection with presorted normals). O(number of lines) per wrench.
bool walk(const LineSet& set, const double* offset, double box, WalkResult& out) {
  const double eps = 1e-12 * box;
  std::array<int, kMaxLines> dq;
  int head = 0, tail = 0;
  auto outside = [&](int line, const Vec2& p) {
    return set.lines[static_cast<std::size_t>(line)].normal.dot(p) > offset[line] + eps;
  };
  auto corner = [&](int a, int b) {
    return meet(set.lines[static_cast<std::size_t>(a)], offset[a], set.lines[static_cast<std::size_t>(b)],
                offset[b]);
  };
  for (int k = 0; k < set.count; ++k) {
    while (tail - head > 1 &&
           outside(k, corner(dq[static_cast<std::size_t>(tail - 2)], dq[static_cast<std::size_t>(tail - 1)])))
      --tail;
    while (tail - head > 1 &&
           outside(k, corner(dq[static_cast<std::size_t>(head)], dq[static_cast<std::size_t>(head + 1)])))
      ++head;
    if (tail - head > 0) {
      const int back = dq[static_cast<std::size_t>(tail - 1)];
      const Vec2& nb = set.lines[static_cast<std::size_t>(back)].normal;
      const Vec2& nk = set.lines[static_cast<std::size_t>(k)].normal;
      if (std::abs(cross2(nb, nk)) < kParallel) {
        if (nb.dot(nk) < 0) return false;  // opposite lines with nothing between: empty
        if (offset[k] < offset[back]) {
          --tail;  // the new line is the tighter of two parallel ones
        } else {
          continue;
        }
      }
    }
    dq[static_cast<std::size_t>(tail++)] = k;
  }
  while (tail - head > 2 &&
         outside(dq[static_cast<std::size_t>(head)],
                 corner(dq[static_cast<std::size_t>(tail - 2)], dq[static_cast<std::size_t>(tail - 1)])))
    --tail;
  while (tail - head > 2 &&
         outside(dq[static_cast<std::size_t>(tail - 1)],
                 corner(dq[static_cast<std::size_t>(head)], dq[static_cast<std::size_t>(head + 1)])))
    ++head;
  if (tail - head < 3) return false;
  out.count = tail - head;
  for (int k = 0; k < out.count; ++k)
    out.edge[static_cast<std::size_t>(k)] = dq[static_cast<std::size_t>(head + k)];
  return true;
}

// Vertex k is where edge k meets edge k + 1.
void walk_polygon(const LineSet& set, const double* offset, const WalkResult& w, detail::Polygon& polygon) {
  polygon.vertex_count = w.count;
  polygon.binding_mask = 0;
  for (int k = 0; k < w.count; ++k) {
    const int a = w.edge[static_cast<std::size_t>(k)];
    const int b = w.edge[static_cast<std::size_t>((k + 1) % w.count)];
    polygon.vertices[static_cast<std::size_t>(k)] = meet(set.lines[static_cast<std::size_t>(a)], offset[a],
                                                         set.lines[static_cast<std::size_t>(b)], offset[b]);
    const int cable = set.lines[static_cast<std::size_t>(a)].cable;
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

void set_polygon(TensionDistribution& result, const detail::Polygon& polygon, int count) {
  result.vertex_count = std::min<int>(count, static_cast<int>(result.vertices.size()));
  for (int k = 0; k < result.vertex_count; ++k) {
    result.vertices[static_cast<std::size_t>(k)] = polygon.vertices[static_cast<std::size_t>(k)];
  }
}

// The m = n + 2 distribution once the lines are known (the solver caches them per pose).
template <typename Basis>
TensionDistribution polygon_solve(const LineSet& set, const CableVector& particular, const Basis& basis,
                                  const CableVector& tmin, const CableVector& tmax) {
  const int m = static_cast<int>(particular.size());
  const double tol = kTensionTolerance * limit_scale(tmin, tmax);
  std::array<double, kMaxCables> lower, upper;
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tmin[i] - particular[i];
    upper[static_cast<std::size_t>(i)] = tmax[i] - particular[i];
  }
  std::array<double, kMaxLines> offset;
  double box = 0;
  WalkResult w;
  detail::Polygon polygon;
  TensionDistribution result;
  auto tension_at = [&](const Vec2& lambda) {
    result.tension = particular;
    result.tension.noalias() += basis * lambda;
  };

  if (line_offsets(set, lower.data(), upper.data(), m, 0.0, offset.data(), box) &&
      walk(set, offset.data(), box, w)) {
    walk_polygon(set, offset.data(), w, polygon);
    double area = 0;
    const Vec2 c = detail::area_centroid(polygon.vertices.data(), polygon.vertex_count, area);
    tension_at(c);
    std::uint32_t violated = 0;
    result.margin = tension_margin(result.tension, tmin, tmax, tol, violated);
    if (violated == 0) {
      result.status = TensionStatus::Feasible;
      set_polygon(result, polygon, polygon.vertex_count);
      result.area = area;
      result.binding_mask = polygon.binding_mask;
      return result;
    }
  }
  // Empty (or numerically empty) polygon: widen every limit by δ and find the smallest δ that
  // makes it non-empty; the centroid of that sliver is the least-violating λ.
  auto nonempty = [&](double relax) {
    return line_offsets(set, lower.data(), upper.data(), m, relax, offset.data(), box) &&
           walk(set, offset.data(), box, w);
  };
  Vec2 best = Vec2::Zero();
  auto keep = [&]() {
    walk_polygon(set, offset.data(), w, polygon);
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
  if (nonempty(hi)) {
    keep();
  }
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

Vec2 area_centroid(const Vec2* v, int count, double& area) {
  area = 0;
  if (count <= 0) return Vec2::Zero();
  const Vec2 origin = v[0];  // shoelace about a vertex: no cancellation far from λ = 0
  double twice_area = 0;
  Vec2 moment = Vec2::Zero();
  double perimeter = 0;
  Vec2 perimeter_moment = Vec2::Zero();
  for (int k = 0; k < count; ++k) {
    const Vec2 a = v[k] - origin;
    const Vec2 b = v[(k + 1) % count] - origin;
    const double c = cross2(a, b);
    twice_area += c;
    moment += c * (a + b);
    const double length = (b - a).norm();
    perimeter += length;
    perimeter_moment += length * 0.5 * (a + b);
  }
  if (twice_area > 1e-13 * perimeter * perimeter && twice_area > 0) {
    area = 0.5 * twice_area;
    return origin + moment / (3.0 * twice_area);
  }
  if (perimeter > 0) return origin + perimeter_moment / perimeter;
  return origin;
}

bool feasible_polygon(const Vec2* rows, const double* lower, const double* upper, int m, Polygon& polygon) {
  LineSet set;
  build_lines(rows, m, set);
  std::array<double, kMaxLines> offset;
  double box = 0;
  WalkResult w;
  polygon.vertex_count = 0;
  polygon.binding_mask = 0;
  if (!line_offsets(set, lower, upper, m, 0.0, offset.data(), box) || !walk(set, offset.data(), box, w))
    return false;
  walk_polygon(set, offset.data(), w, polygon);
  return true;
}

bool clipped_polygon(const Vec2* rows, const double* lower, const double* upper, int m, Polygon& polygon) {
  LineSet set;
  build_lines(rows, m, set);
  std::array<double, kMaxLines> offset;
  double box = 0;
  polygon.vertex_count = 0;
  polygon.binding_mask = 0;
  if (!line_offsets(set, lower, upper, m, 0.0, offset.data(), box)) return false;
  std::array<Vec2, 2 * kMaxLines + 8> current, next;
  std::array<int, 2 * kMaxLines + 8> current_edge, next_edge;  // line that made each edge (-1: box)
  int n = 4;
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
  for (int i = 0; i < m; ++i) rows[static_cast<std::size_t>(i)] = basis.row(i).transpose();
  LineSet set;
  build_lines(rows.data(), m, set);
  return polygon_solve(set, particular, basis, tension_min, tension_max);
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

bool TensionSolver::factor(const WrenchMatrix& w) {
  const int m = static_cast<int>(w.cols());
  cable_count_ = m;
  null_dimension_ = m - 6;
  full_rank_ = false;
  lines_.count = 0;
  if (m < 6 || !w.allFinite()) return false;
  for (int i = 0; i < m; ++i) {
    // u_i is a unit vector; a zero force column is a zero-length chord.
    if (!(w.block<3, 1>(0, i).squaredNorm() > 0.25)) return false;
  }
  // Gauss-Jordan with complete pivoting: E W P = [I C], so W1⁻¹ = E for the 6 pivot columns
  // and the null space is P [-C; I]. Closed form on a 6 x m block, no heap.
  // Plain arrays and loops: Eigen's dynamic-size blocks cost more than the arithmetic here.
  double a[6][kMaxCables];
  double e[6][6] = {};
  double largest = 0;
  for (int r = 0; r < 6; ++r) {
    e[r][r] = 1;
    for (int c = 0; c < m; ++c) {
      a[r][c] = w(r, c);
      largest = std::max(largest, std::abs(a[r][c]));
    }
  }
  std::array<int, kMaxCables> perm{};
  for (int i = 0; i < m; ++i) perm[static_cast<std::size_t>(i)] = i;
  for (int k = 0; k < 6; ++k) {
    int row = k, col = k;
    double pivot = -1;
    for (int r = k; r < 6; ++r) {
      for (int c = k; c < m; ++c) {
        if (std::abs(a[r][c]) > pivot) pivot = std::abs(a[r][c]), row = r, col = c;
      }
    }
    if (!(pivot > kRankThreshold * largest)) return false;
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
      if (factor == 0) continue;
      for (int c = k; c < m; ++c) a[i][c] -= factor * a[k][c];
      for (int c = 0; c < 6; ++c) e[i][c] -= factor * e[k][c];
    }
  }
  const int nk = null_dimension_;
  pseudo_inverse_.setZero(m, 6);
  null_basis_.setZero(m, nk);
  for (int j = 0; j < 6; ++j) {
    for (int c = 0; c < 6; ++c) pseudo_inverse_(perm[static_cast<std::size_t>(j)], c) = e[j][c];
  }
  for (int c = 0; c < nk; ++c) {
    for (int j = 0; j < 6; ++j) null_basis_(perm[static_cast<std::size_t>(j)], c) = -a[j][6 + c];
    null_basis_(perm[static_cast<std::size_t>(6 + c)], c) = 1.0;
  }
  // Orthonormalise (Gram-Schmidt, twice is enough): the centroid does not depend on the basis,
  // but the walk's conditioning and the QP's identity Hessian do.
  for (int c = 0; c < nk; ++c) {
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < c; ++j) {
        double dot = 0;
        for (int i = 0; i < m; ++i) dot += null_basis_(i, j) * null_basis_(i, c);
        for (int i = 0; i < m; ++i) null_basis_(i, c) -= dot * null_basis_(i, j);
      }
    }
    double norm2 = 0;
    for (int i = 0; i < m; ++i) norm2 += null_basis_(i, c) * null_basis_(i, c);
    const double scale = 1.0 / std::sqrt(norm2);
    for (int i = 0; i < m; ++i) null_basis_(i, c) *= scale;
  }
  // W⁺ = (I - N Nᵀ) G for any right inverse G: the minimum-norm solution.
  for (int c = 0; c < nk; ++c) {
    double projection[6] = {};
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < 6; ++j) projection[j] += null_basis_(i, c) * pseudo_inverse_(i, j);
    }
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < 6; ++j) pseudo_inverse_(i, j) -= null_basis_(i, c) * projection[j];
    }
  }
  if (nk == 2) {
    std::array<Vec2, kMaxCables> rows;
    for (int i = 0; i < m; ++i) rows[static_cast<std::size_t>(i)] = null_basis_.row(i).transpose();
    build_lines(rows.data(), m, lines_);
  }
  full_rank_ = true;
  return true;
}

TensionDistribution TensionSolver::solve(const Vec6& wrench, const CableVector& tension_min,
                                         const CableVector& tension_max) const {
  check_inputs(cable_count_, wrench, tension_min, tension_max);
  if (!full_rank_) {
    TensionDistribution result;
    result.status = TensionStatus::RankDeficient;
    result.tension = CableVector::Zero(cable_count_);
    result.margin = -std::numeric_limits<double>::infinity();
    return result;
  }
  const CableVector particular = pseudo_inverse_ * wrench;
  if (null_dimension_ == 2) {
    return polygon_solve(lines_, particular, null_basis_.leftCols<2>(), tension_min, tension_max);
  }
  return detail::nearest_distribution(particular, null_basis_, tension_min, tension_max);
}

bool TensionSolver::feasible(const Vec6& wrench, const CableVector& tension_min,
                             const CableVector& tension_max) const {
  if (null_dimension_ != 2 || !full_rank_) return solve(wrench, tension_min, tension_max).feasible();
  check_inputs(cable_count_, wrench, tension_min, tension_max);
  const int m = cable_count_;
  const double tol = kTensionTolerance * limit_scale(tension_min, tension_max);
  const CableVector particular = pseudo_inverse_ * wrench;
  std::array<double, kMaxCables> lower, upper;
  bool inside = true;  // τ_p itself within the limits: feasible without a walk
  for (int i = 0; i < m; ++i) {
    lower[static_cast<std::size_t>(i)] = tension_min[i] - particular[i];
    upper[static_cast<std::size_t>(i)] = tension_max[i] - particular[i];
    inside = inside && lower[static_cast<std::size_t>(i)] <= 0 && upper[static_cast<std::size_t>(i)] >= 0;
  }
  if (inside) return true;
  // solve() calls a polygon feasible when it is non-empty with the limits widened by the
  // tolerance; the same test here keeps the two answers identical.
  std::array<double, kMaxLines> offset;
  double box = 0;
  WalkResult w;
  return line_offsets(lines_, lower.data(), upper.data(), m, tol, offset.data(), box) &&
         walk(lines_, offset.data(), box, w);
}

TensionDistribution distribute_tensions(const WrenchMatrix& w, const Vec6& wrench,
                                        const CableVector& tension_min, const CableVector& tension_max) {
  TensionSolver solver;
  solver.factor(w);
  return solver.solve(wrench, tension_min, tension_max);
}

}  // namespace cablecell::compute
