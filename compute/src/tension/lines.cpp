// SPDX-License-Identifier: GPL-3.0-or-later
// The bound lines of the m = n + 2 polygon in angular order (built once per pose) and the edge
// walk that intersects them for each wrench, with the clipping that cross-checks it.
#include "common.hpp"

#include <array>
#include <cstdint>
#include <limits>

namespace cablecell::compute::detail {
namespace {

// Normals in [0, π) come first, in increasing angle; their opposites follow in the same order.
bool upper_half(const Vec2& v) { return v.y() > 0 || (v.y() == 0 && v.x() > 0); }

// Monotone in the angle of a direction in the upper half-plane ([0, π) -> [0, 2)) without
// atan2: the "diamond angle", a total order that keeps parallel lines adjacent.
double angle_key(const Vec2& u) {
  const double p = u.y() / (std::abs(u.x()) + u.y());
  return u.x() >= 0 ? p : 2.0 - p;
}

}  // namespace

void build_lines(const Vec2* rows, int m, BoundLines& set) {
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

// ------------------------------------------------------------------------------ polygon walk

bool walk_lines(const BoundLines& set, const int* near, int near_count, const double* offset, double eps,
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

void walk_polygon(const BoundLines& set, const WalkResult& w, Polygon& polygon) {
  polygon.vertex_count = w.count;
  polygon.binding_mask = 0;
  for (int k = 0; k < w.count; ++k) {
    polygon.vertices[static_cast<std::size_t>(k)] = w.vertex[static_cast<std::size_t>(k)];
    const int cable = set.lines[static_cast<std::size_t>(w.edge[static_cast<std::size_t>(k)])].cable;
    if (cable >= 0) polygon.binding_mask |= bit(cable);
  }
}

bool feasible_polygon(const Vec2* rows, const double* lower, const double* upper, int m, Polygon& polygon) {
  BoundLines set;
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
  BoundLines set;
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

}  // namespace cablecell::compute::detail
