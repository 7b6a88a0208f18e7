// SPDX-License-Identifier: GPL-3.0-or-later
// Many wrenches at one 8-cable pose, four at a time: each lane of a vector does the warm start's
// arithmetic for its wrench, so one vector operation proves a remembered cycle for four. The
// kernels are built for AVX2 and for the x86-64 baseline.
#include "hint.hpp"
#include "paths.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>

// Quads never cross a call between the two builds below (the helpers are inlined, the kernels
// take pointers), so GCC's note that AVX changes how they would be passed does not apply. GCC
// gives it when the file ends, so it is off for the whole file.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace cablecell::compute::detail {
namespace {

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
constexpr std::size_t kCorners = std::tuple_size_v<decltype(HintAccess::Cycle::corner)>;
constexpr std::size_t kChecks = std::tuple_size_v<decltype(HintAccess::Cycle::check)>;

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
  const HintAccess::Cycle* source = nullptr;  // the hint's cycle it was made from
  std::uint32_t serial = 0;                   // and that cycle's build
};

[[gnu::always_inline]] inline void quad_expand(const HintAccess::Cycle& cycle, QuadCycle& out) {
  out.count = cycle.count;
  int checks = 0;
  for (int j = 0; j < cycle.count; ++j) {
    const HintAccess::Corner& k = cycle.corner[static_cast<std::size_t>(j)];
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
    const HintAccess::Check& k = cycle.check[static_cast<std::size_t>(c)];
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
  std::array<const HintAccess::Cycle*, kQuad> by;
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
  // The four wrenches transposed in registers (built lane by lane, the compiler goes through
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
    // NaN unless τ_p and the limits are finite and the offsets within kLargestOffset
    probe += (lo * kOverflowProbe) * 0.0 + (up * kOverflowProbe) * 0.0;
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

[[gnu::always_inline]] inline void quad_job(const double* pinv, const double* basis, const BoundLines& set,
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
  void (*job)(const double*, const double*, const BoundLines&, const double*, const double*, QuadJob&);
  void (*expand)(const HintAccess::Cycle&, QuadCycle&);
  void (*prepare)(const QuadJob&, const double* const*, int, QuadLanes&);
  // One cycle on the open lanes, and each cycle in turn until no lane is open; [1] keeps the
  // whole distribution of the lanes it decides.
  std::array<void (*)(const QuadJob&, const QuadCycle&, QuadLanes&), 2> attempt;
  std::array<void (*)(const QuadJob&, const QuadCycle* const*, int, QuadLanes&), 2> attempts;
};
#if defined(__x86_64__)
[[gnu::target("avx2")]] void quad_job_avx2(const double* pinv, const double* basis, const BoundLines& set,
                                           const double* tmin, const double* tmax, QuadJob& job) {
  quad_job(pinv, basis, set, tmin, tmax, job);
}
[[gnu::target("avx2")]] void quad_expand_avx2(const HintAccess::Cycle& cycle, QuadCycle& out) {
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
void quad_job_baseline(const double* pinv, const double* basis, const BoundLines& set, const double* tmin,
                       const double* tmax, QuadJob& job) {
  quad_job(pinv, basis, set, tmin, tmax, job);
}
void quad_expand_baseline(const HintAccess::Cycle& cycle, QuadCycle& out) { quad_expand(cycle, out); }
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

}  // namespace

template <class Out>
void many_eight_cables(const TensionSolver& solver, const BoundLines& lines, std::uint64_t id,
                       const double* pinv, const double* basis, std::span<const Vec6> wrenches,
                       const CableVector& tension_min, const CableVector& tension_max, std::span<Out> out,
                       PolygonHint& h) {
  constexpr bool whole = std::is_same_v<Out, TensionDistribution>;
  constexpr int m = 8;
  const std::size_t n = wrenches.size();
  HintState& state = HintAccess::state(h);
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
  std::array<QuadCycle, HintState::kCycles> made;
  std::array<const HintAccess::Cycle*, HintState::kCycles> cycle{};
  auto lanes_of = [&](const HintAccess::Cycle* c) -> const QuadCycle& {
    QuadCycle& q = made[static_cast<std::size_t>(HintAccess::slot(state, c))];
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
      HintAccess::credit(state, g.by[at]);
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
    int cycles = HintAccess::cycles(state, id, cycle);
    std::array<const QuadCycle*, HintState::kCycles> quads;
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
          const HintAccess::Cycle* front = cycles > 0 ? cycle[0] : nullptr;
          const std::uint32_t serial = front != nullptr ? front->serial : 0;
          out[k] = after_miss(wrenches[k], l);
          cycles = HintAccess::cycles(state, id, cycle);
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

template void many_eight_cables<TensionSummary>(const TensionSolver&, const BoundLines&, std::uint64_t,
                                                const double*, const double*, std::span<const Vec6>,
                                                const CableVector&, const CableVector&,
                                                std::span<TensionSummary>, PolygonHint&);
template void many_eight_cables<TensionDistribution>(const TensionSolver&, const BoundLines&, std::uint64_t,
                                                     const double*, const double*, std::span<const Vec6>,
                                                     const CableVector&, const CableVector&,
                                                     std::span<TensionDistribution>, PolygonHint&);

void use_baseline_vector_kernels(bool baseline) {
  force_baseline_kernels.store(baseline, std::memory_order_relaxed);
}

bool avx2_vector_kernels() { return quad_kernels().prepare != quad_prepare_baseline; }

}  // namespace cablecell::compute::detail
