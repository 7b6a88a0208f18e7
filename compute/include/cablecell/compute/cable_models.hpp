// SPDX-License-Identifier: GPL-3.0-or-later
// Cable models (docs/method.md, "Cable models"):
// - straight massless (the paper's model): the chord carries τ; length = chord;
// - hefty (simplified, Gouttefarde et al. ICRA 2012, Nguyen et al. IROS 2013): the chord carries
//   τ and half the cable weight hangs at each end; the platform equilibrium stays linear in τ;
// - elastic catenary (Irvine 1981): exact statics of a heavy elastic cable; the reference for
//   the lengths sent to a controller. It is not linear in τ, so the tension distribution runs
//   with the hefty loading and the catenary is solved afterwards for the same horizontal force.
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace cablecell::compute {

using model::CableModel;

// What a cable model adds to the tension distribution at one pose.
//
// Sign convention (read this before using weight_wrench). required_wrench() (dynamics.hpp)
// returns f such that massless cables balance the platform with W τ = f. With the hefty model
// each cable also hangs half its weight, (w l_i / 2), on its platform anchor B_i, pulling the
// platform DOWN. weight_wrench is that load, the wrench the cables' weight applies to the
// platform at O_p (world axes):
//     weight_wrench = Σ_i [ -(w l_i/2) e_z ; (R b_i) × (-(w l_i/2) e_z) ]   (force z <= 0),
// so the chords must supply more lift, and the tension distribution solves
//     W τ = f - weight_wrench,   chord_min <= τ <= chord_max.
// For the straight model weight_wrench = 0; the catenary model returns the hefty loading
// (see above).
//
// chord_min / chord_max bound the chord tension τ_i so that the END tensions respect the cable's
// limits where they bind: τ_B = |τ u - (w l/2) e_z| >= τ_min at the platform and
// τ_A = |τ u + (w l/2) e_z| <= τ_max at the exit point (u the unit chord vector from B to A).
// They are the exact roots of those quadratics (τ_B(chord_min) = τ_min, τ_A(chord_max) = τ_max).
// τ_B has a minimum at τ = (w l/2) u_z for a rising cable; chord_min is taken on the branch
// above it, where τ_B grows with τ (the branch below is a cable hanging under its anchor, outside
// the small-sag model). When even the lightest admissible cable exceeds τ_max at its exit point
// (τ_max < (w l/2) cos θ) chord_max is negative, so the interval is empty and the distribution
// reports the cable infeasible.
struct CableLoading {
  Vec6 weight_wrench = Vec6::Zero();
  CableVector chord_min;
  CableVector chord_max;
};
// Throws std::invalid_argument when the chords do not have one column per cable of `geometry`.
CableLoading cable_loading(const CellGeometry& geometry, const CableChords& chords, CableModel model);

// End tensions and lengths of every cable once the chord tensions τ are known.
//  - Straight: τ_A = τ_B = τ, sag 0. The paper's straight cable is inextensible; a controller
//    still needs the unstrained length, so L0 = l / (1 + τ/(E A0)) (elastic stretch only).
//  - Hefty: the end-force formulas above; sagged length S = l (1 + (w l cos θ)² / (24 τ²))
//    (parabola, small sag), L0 = S / (1 + τ/(E A0)), sag = w l² cos θ / (8 τ).
//  - Catenary: solve_catenary_for_tension() per cable with the hefty model's horizontal force
//    (fx = τ cos θ); tensions, L0 and sag are the catenary's.
// θ is the chord's angle to the horizontal. A cable with τ <= 0, or a catenary that did not
// converge, is marked in slack_mask / converged; its numbers stay finite (L0 = l, sag 0).
struct CableState {
  CableVector tension_platform;   // τ_B, at the anchor (N)
  CableVector tension_exit;       // τ_A, at the exit point (N)
  CableVector chord_length;       // |A - B| (m)
  CableVector unstrained_length;  // L0 to command (sag and stretch included where modelled)
  CableVector sag;                // largest distance of the curve from the chord (m),
                                  // perpendicular to the chord in the cable's vertical plane
  std::uint32_t slack_mask = 0;   // bit i: cable i is slack (τ <= 0, or no taut catenary)
  bool converged = true;          // every catenary solve converged (always true otherwise)
};
// Throws std::invalid_argument when the sizes of chords and tension do not match the geometry.
CableState cable_state(const CellGeometry& geometry, const CableChords& chords, const CableVector& tension,
                       CableModel model);

struct CatenarySolution;
// The same, reusing per-cable catenary solutions: with CableModel::Catenary the converged
// entries of *catenary warm-start Newton (pass the previous pose's solutions along a trajectory)
// and every entry is overwritten with the new solution (for drawing with catenary_points).
// Other models leave *catenary untouched. `catenary` may be null.
CableState cable_state(const CellGeometry& geometry, const CableChords& chords, const CableVector& tension,
                       CableModel model, std::array<CatenarySolution, kMaxCables>* catenary);

// --------------------------------------------------------------- elastic catenary (one cable)
// In the cable's vertical plane: origin at A, x horizontal towards B, z up. (fx, fz) is the
// force applied ON the cable at B by the platform (fx > 0 for a taut cable; fz < 0 when the
// platform hangs below), l0 the unstrained length, w the weight per unstrained length (N/m),
// ea = E A0 (N). ea = +infinity gives the inextensible catenary. Irvine's closed form:
//   x_B = fx l0/ea + (fx/w) [asinh(fz/fx) - asinh((fz - w l0)/fx)]
//   z_B = fz l0/ea - w l0²/(2 ea) + (1/w) [sqrt(fx² + fz²) - sqrt(fx² + (fz - w l0)²)]
// evaluated in a form that stays accurate as w → 0 (w = 0 is the straight elastic cable).
struct CatenaryEnd {
  double x = 0;
  double z = 0;
};
// Requires fx > 0, l0 >= 0, w >= 0, ea > 0 (std::invalid_argument otherwise).
CatenaryEnd catenary_end(double fx, double fz, double l0, double w, double ea);
// Jacobian d(x_B, z_B)/d(fz, l0), analytic (same requirements).
Eigen::Matrix2d catenary_jacobian(double fx, double fz, double l0, double w, double ea);

struct CatenarySolution {
  double fx = 0, fz = 0;         // force on the cable at B (in the cable's plane)
  double unstrained_length = 0;  // L0
  double tension_platform = 0;   // at B: sqrt(fx² + fz²)
  double tension_exit = 0;       // at A: sqrt(fx² + (fz - w L0)²)
  double sag = 0;                // largest distance from the chord, perpendicular to it
  int iterations = 0;            // Newton iterations used
  bool converged = false;        // the curve ends at B (to ~1e-11 relative, docs/method.md)
  bool slack = false;            // no taut cable: fx <= 0, or w x/(2 fx) > 30 (a loop
                                 // thousands of times longer than its span)
};
// Given the horizontal force fx, finds (fz, L0) so that the cable from A ends at B = (x, z),
// x >= 0. Newton with the analytic Jacobian on (fz, L0), 2-5 iterations; `guess` warm-starts it
// (a previous converged solution, e.g. of the previous pose), otherwise it starts from the
// inextensible closed form L = sqrt(z² + (2H/w)² sinh²(w x / 2H)) shrunk by the stretch. On a
// vertical chord (x = 0) fx says nothing about the tension: the result is not converged; use
// solve_catenary_for_tension. Invalid numbers (NaN, x < 0, w < 0, ea <= 0) throw
// std::invalid_argument; slack and non-convergence are results, with finite fields.
CatenarySolution solve_catenary(double x, double z, double fx, double w, double ea,
                                const CatenarySolution* guess = nullptr);
// The same for the chord tension τ given by the tension distribution, at the hefty model's
// horizontal force fx = τ cos θ (cos θ = x / sqrt(x² + z²)). Well posed for every chord,
// including a vertical one, where it gives the exact limit cos θ → 0 (a straight vertical
// elastic cable under its own weight; the curve's plane is then arbitrary, points have x = 0).
CatenarySolution solve_catenary_for_tension(double x, double z, double chord_tension, double w, double ea,
                                            const CatenarySolution* guess = nullptr);
// `count` >= 2 points along the curve from A to B in the cable's plane, evenly spaced in
// unstrained arc length (for drawing). Throws std::invalid_argument for count < 2.
std::vector<CatenaryEnd> catenary_points(const CatenarySolution& s, double w, double ea, int count);

}  // namespace cablecell::compute
