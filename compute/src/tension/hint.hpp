// SPDX-License-Identifier: GPL-3.0-or-later
// The polygon hint's state (PolygonHint holds it as bytes) and what reads and changes it.
#pragma once

#include "common.hpp"

#include <array>
#include <cstdint>

namespace cablecell::compute::detail {

// The edge cycles a PolygonHint remembers for one factorisation, most recent first.
struct HintState {
  static constexpr int kCycles = PolygonHint::kCycles;
  static constexpr int kLines = 2 * 8 + 4;  // the walk's lines for 8 cables, the only m it serves
  // Vertex k, where edge k (line a) meets edge k + 1 (line b): λ = (c_a from_a + c_b from_b) / (a x b)
  // with from_a = (b_y, -b_x) and from_b = (-a_y, a_x), which is meet()'s arithmetic, two lanes at
  // a time. from_b also gives edge k's direction for the test that its length is not negative.
  struct Corner {
    alignas(16) double from_a[2];
    alignas(16) double from_b[2];
    double inverse;              // 1 / (a x b)
    std::int8_t slot_a, slot_b;  // the offset slots of lines a and b
    std::int8_t checks;          // entries of Cycle::check at this vertex (they follow the previous ones')
  };
  // A cable line that is not an edge, checked at the vertex farthest along its normal.
  struct Check {
    alignas(16) double normal[2];
    std::int8_t slot;
    std::int8_t line;  // its index in the pose's lines
  };
  struct Cycle {
    std::array<Corner, kLines> corner;
    std::array<Check, 2 * 8> check;  // by vertex: tested as soon as their vertex is known
    std::uint32_t binding_mask;      // the cables whose lines are edges
    std::uint32_t edges;             // bit k: line k is an edge
    std::int8_t count;               // edges (>= 3)
    std::uint32_t serial;            // which build of this slot (copies of a cycle can tell)
  };
  std::array<Cycle, kCycles> cycle_{};
  std::array<std::int8_t, kCycles> order_{0, 1, 2, 3};  // slots of cycle_, most recent first
  int cycles_ = 0;
  std::uint64_t solver_ = 0;  // TensionSolver::factor() call the cycles belong to
  std::uint32_t hits_ = 0;
  std::uint32_t misses_ = 0;
  std::uint32_t repairs_ = 0;
  std::uint32_t builds_ = 0;
};
static_assert(sizeof(HintState) == kPolygonHintBytes && alignof(HintState) <= kPolygonHintAlignment,
              "kPolygonHintBytes and kPolygonHintAlignment in tension_distribution.hpp must fit HintState");

// What the solver does with a hint's state.
struct HintAccess {
  using Cycle = HintState::Cycle;
  using Corner = HintState::Corner;
  using Check = HintState::Check;
  static HintState& state(PolygonHint& hint) {
    return *std::launder(reinterpret_cast<HintState*>(hint.state_));
  }
  static const HintState& state(const PolygonHint& hint) {
    return *std::launder(reinterpret_cast<const HintState*>(hint.state_));
  }
  // The polygon of a cycle's edges for these offsets (by slot), when it is the feasible polygon:
  // each edge has non-negative length and every cable line holds at the vertex farthest along
  // its normal (the vertex whose edges bracket it in angle), within the walk's tolerance. The
  // cycle came from a walk at this pose, so consecutive edges turn left by less than π and the
  // polygon is bounded; the edges' own lines hold by construction and the box lines lie outside
  // every strip. Then the polygon is the intersection of all the half-planes, which is what the
  // walk computes. Vertices are computed as meet() does, so a hit is bit for bit the walk's answer.
  // Vertex k of a cycle: meet()'s arithmetic, two lanes at a time.
  static Lanes vertex(const Corner& k, const double* slot) {
    const double ca = slot[k.slot_a], cb = slot[k.slot_b];
    return (Lanes{ca, ca} * load_lanes(k.from_a) + Lanes{cb, cb} * load_lanes(k.from_b)) *
           Lanes{k.inverse, k.inverse};
  }
  // The check's line holds at vertex v within the walk's tolerance (false for NaN).
  static bool holds(const Check& check, Lanes v, const double* slot, double eps) {
    return lane_sum(load_lanes(check.normal) * v) <= slot[check.slot] + eps;
  }
  static bool polygon(const Cycle& cycle, const double* slot, double eps, WalkResult& out) {
    const int c = cycle.count;
    // Vertex by vertex, each edge and check as soon as its vertices are known: a wrong cycle
    // usually fails early, and a right one takes the same branches every time.
    const Check* check = cycle.check.data();
    Lanes previous{};
    for (int j = 0; j < c; ++j) {
      const Corner& k = cycle.corner[static_cast<std::size_t>(j)];
      const Lanes v = vertex(k, slot);
      store_lanes(v, out.vertex[static_cast<std::size_t>(j)]);
      if (j > 0 && !(lane_sum(load_lanes(k.from_b) * (v - previous)) >= -eps)) return false;  // along edge j
      for (const Check* const end = check + k.checks; check != end; ++check) {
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
  static bool polygon(HintState& hint, std::uint64_t solver, const double* slot, double eps,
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
  static bool repair(HintState& hint, std::uint64_t solver, const BoundLines& set, const double* slot,
                     const double* offset, double eps, WalkResult& out);
  // The remembered cycles for this factorisation, most recent first (for many wrenches at once).
  static int cycles(HintState& hint, std::uint64_t solver,
                    std::array<const Cycle*, HintState::kCycles>& out) {
    forget_other(hint, solver);
    for (int q = 0; q < hint.cycles_; ++q)
      out[static_cast<std::size_t>(q)] =
          &hint.cycle_[static_cast<std::size_t>(hint.order_[static_cast<std::size_t>(q)])];
    return hint.cycles_;
  }
  // Where a remembered cycle is kept (0 .. kCycles - 1).
  static int slot(const HintState& hint, const Cycle* cycle) {
    return static_cast<int>(cycle - hint.cycle_.data());
  }
  // One wrench none of the remembered cycles decided (tried elsewhere): a miss.
  static void miss(HintState& hint, std::uint64_t solver) {
    forget_other(hint, solver);
    ++hint.misses_;
  }
  // One wrench decided by this remembered cycle elsewhere: a hit, and the cycle becomes the most recent.
  static void credit(HintState& hint, const Cycle* cycle) {
    const auto at = static_cast<std::int8_t>(cycle - hint.cycle_.data());
    int q = 0;
    while (q + 1 < hint.cycles_ && hint.order_[static_cast<std::size_t>(q)] != at) ++q;
    to_front(hint, q);
    ++hint.hits_;
  }
  // Remembers a walk's cycle as the most recent, in place of the least recent.
  static void keep(HintState& hint, std::uint64_t solver, const BoundLines& set, const WalkResult& w);

 private:
  // A hint last used by another factorisation (another pose) has no cycle for this one.
  static void forget_other(HintState& hint, std::uint64_t solver) {
    if (hint.solver_ != solver) hint.cycles_ = 0;
  }
  static void adopt(HintState& hint, std::uint64_t solver) {
    forget_other(hint, solver);
    hint.solver_ = solver;
  }
  // The slot the next cycle is built in: a free one, else the least recent.
  static Cycle& spare(HintState& hint) {
    const int at = hint.order_[static_cast<std::size_t>(std::min(hint.cycles_, HintState::kCycles - 1))];
    Cycle& cycle = hint.cycle_[static_cast<std::size_t>(at)];
    cycle.serial = ++hint.builds_;
    return cycle;
  }
  // The spare holds no usable cycle: when it was the least recent one, it no longer counts.
  static void drop_spare(HintState& hint) { hint.cycles_ = std::min(hint.cycles_, HintState::kCycles - 1); }
  // The spare becomes the most recent cycle.
  static void install(HintState& hint) {
    hint.cycles_ = std::min(hint.cycles_ + 1, HintState::kCycles);
    to_front(hint, hint.cycles_ - 1);
  }
  // The cycle at place q of the recency order becomes the most recent.
  static void to_front(HintState& hint, int q) {
    const std::int8_t at = hint.order_[static_cast<std::size_t>(q)];
    for (int r = q; r > 0; --r)
      hint.order_[static_cast<std::size_t>(r)] = hint.order_[static_cast<std::size_t>(r - 1)];
    hint.order_[0] = at;
  }
  // The cycle of these edges (line indices, increasing, as walk() lists them). False unless it is
  // one polygon's: only cable lines (a box edge's offset depends on the limits), each edge turning
  // left of the one before by less than π (a positive crossing), once around.
  static bool build(const BoundLines& set, const int* edge, int count, Cycle& cycle);
};

// The walk's polygon for the offsets by slot (fill_slots()). With a hint: from one of its cycles
// when one still forms it (unless `tried`: the caller has tried them), else from the shorter walk
// of HintAccess::repair(), else from the whole walk, whose cycle the hint keeps. The radius is
// computed here when the whole walk is needed and fill_slots() left it out.
bool hinted_walk(const BoundLines& set, std::uint64_t solver, const double* lower, const double* upper,
                 const double* slot, Extent& extent, PolygonHint* hint, WalkResult& w, bool tried = false);

}  // namespace cablecell::compute::detail
