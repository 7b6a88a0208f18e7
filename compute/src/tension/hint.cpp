// SPDX-License-Identifier: GPL-3.0-or-later
// The polygon hint: remembering the edge cycles of the last polygons at a pose, and the warm
// start of one 8-cable wrench from them.
#include "hint.hpp"

#include "paths.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <new>

namespace cablecell::compute {

PolygonHint::PolygonHint() noexcept { ::new (static_cast<void*>(state_)) detail::HintState{}; }
void PolygonHint::clear() { detail::HintAccess::state(*this).cycles_ = 0; }
bool PolygonHint::empty() const { return detail::HintAccess::state(*this).cycles_ == 0; }
std::uint32_t PolygonHint::hits() const { return detail::HintAccess::state(*this).hits_; }
std::uint32_t PolygonHint::misses() const { return detail::HintAccess::state(*this).misses_; }
std::uint32_t PolygonHint::repairs() const { return detail::HintAccess::state(*this).repairs_; }

namespace detail {

bool HintAccess::repair(HintState& hint, std::uint64_t solver, const BoundLines& set, const double* slot,
                        const double* offset, double eps, WalkResult& out) {
  if (hint.solver_ != solver || hint.cycles_ == 0) return false;
  const Cycle& recent = hint.cycle_[static_cast<std::size_t>(hint.order_[0])];
  std::uint32_t lines = recent.edges;
  const Check* check = recent.check.data();
  for (int j = 0; j < recent.count; ++j) {
    const Corner& k = recent.corner[static_cast<std::size_t>(j)];
    const Lanes v = vertex(k, slot);
    for (const Check* const end = check + k.checks; check != end; ++check) {
      if (!holds(*check, v, slot, eps)) lines |= bit(check->line);
    }
  }
  std::array<int, kMaxLines> near;
  int near_count = 0;
  for (; lines != 0; lines &= lines - 1) near[static_cast<std::size_t>(near_count++)] = __builtin_ctz(lines);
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

void HintAccess::keep(HintState& hint, std::uint64_t solver, const BoundLines& set, const WalkResult& w) {
  adopt(hint, solver);
  // Only the 8-cable walk (20 lines) is remembered.
  if (set.count > HintState::kLines) return;
  if (build(set, w.edge.data(), w.count, spare(hint))) {
    install(hint);
  } else {
    drop_spare(hint);
  }
}

bool HintAccess::build(const BoundLines& set, const int* edge, int count, Cycle& cycle) {
  auto line = [&](int k) -> const BoundLine& { return set.lines[static_cast<std::size_t>(k)]; };
  if (count < 3 || count > HintState::kLines || set.count > HintState::kLines) return false;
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
    cycle.corner[static_cast<std::size_t>(j)] = Corner{
        {b.normal.y(), -b.normal.x()}, {-a.normal.y(), a.normal.x()}, 1.0 / crossing, a.source, b.source, 0};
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
      cycle.check[static_cast<std::size_t>(checks++)] =
          Check{{line(k).normal.x(), line(k).normal.y()}, line(k).source, static_cast<std::int8_t>(k)};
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

bool hinted_walk(const BoundLines& set, std::uint64_t solver, const double* lower, const double* upper,
                 const double* slot, Extent& extent, PolygonHint* hint, WalkResult& w, bool tried) {
  std::array<double, kMaxLines> offset;  // gathered before any use
  if (hint != nullptr) {
    const double eps = 1e-12 * extent.box;  // walk()'s tolerance
    if (!tried && HintAccess::polygon(HintAccess::state(*hint), solver, slot, eps, w)) return true;
    gather_offsets(set, slot, offset.data());
    if (HintAccess::repair(HintAccess::state(*hint), solver, set, slot, offset.data(), eps, w)) return true;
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
  if (hint != nullptr) HintAccess::keep(HintAccess::state(*hint), solver, set, w);
  return true;
}

bool hinted_eight_cables(const BoundLines& set, std::uint64_t solver, const double* pinv, const double* basis,
                         const Vec6& f, const CableVector& tmin, const CableVector& tmax, PolygonHint& hint,
                         HintedAnswer& out, bool missed) {
  constexpr int m = 8;
  if (set.constant != 0 || set.box_a < 0 || tmin.size() != m || tmax.size() != m) return false;
  alignas(16) std::array<double, m> particular;
  particular_solution<m>(pinv, m, f, particular.data());
  alignas(16) std::array<double, 2 * m + 1> slot;
  alignas(16) std::array<double, m> lower, upper;
  const Lanes zero{0.0, 0.0};
  // usable_inputs() and limit_scale() folded into the one pass over the limits: lo * 0 is NaN
  // unless tmin and τ_p are finite, and every column of W⁺ is non-zero (W W⁺ = I), so a wrench
  // entry that is not finite makes some τ_p,i not finite. The probe also leaves offsets beyond
  // kLargestOffset to polygon_solve().
  Lanes probe = zero, largest{1.0, 1.0};
  for (int j = 0; j < m; j += 2) {
    const Lanes p = load_lanes(&particular[static_cast<std::size_t>(j)]);
    const Lanes tl = load_lanes(&tmin[j]), th = load_lanes(&tmax[j]);
    const Lanes lo = tl - p, up = th - p;
    probe += (lo * kOverflowProbe) * 0.0 + (up * kOverflowProbe) * 0.0;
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
bool hinted_polygon(const BoundLines& set, std::uint64_t solver, const double* basis,
                    const double* particular, const double* lower, const double* upper, const double* slot,
                    double tolerance, const CableVector& tmin, const CableVector& tmax, PolygonHint& hint,
                    HintedAnswer& out, bool missed) {
  constexpr int m = 8;
  const double box = slot[2 * m];
  out.tried = true;
  const double eps = 1e-12 * box;  // walk()'s tolerance
  if (missed) HintAccess::miss(HintAccess::state(hint), solver);
  if (missed || !HintAccess::polygon(HintAccess::state(hint), solver, slot, eps, out.w)) {
    Extent extent;  // the radius is computed by hinted_walk() if the whole walk runs
    extent.box = box;
    if (!hinted_walk(set, solver, lower, upper, slot, extent, &hint, out.w, true)) return false;
  }
  const Vec2 c = area_centroid(out.w.vertex.data(), out.w.count, out.area);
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

}  // namespace detail
}  // namespace cablecell::compute
