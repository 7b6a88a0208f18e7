// Cable models (../shared/guides/method-notes.md):
// - straight massless: the chord carries τ; length = chord;
// - hefty (simplified, Gouttefarde et al. 2012, Nguyen et al. 2013): the chord carries τ and
//   half the cable weight hangs at each end; the platform equilibrium stays linear in τ;
// - elastic catenary (Irvine): exact statics of a heavy elastic cable; reference for lengths.
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <array>
#include <vector>

namespace cablecell::compute {

using model::CableModel;

// What a cable model adds to the tension distribution at one pose: the wrench of the cables'
// own weight (to subtract from the required wrench) and the limits on the chord tension τ that
// make the end tensions respect τ_min at the platform and τ_max at the exit point.
struct CableLoading {
  Vec6 weight_wrench = Vec6::Zero();  // Σ [-(w l_i/2) e_z ; (R b_i) × (-(w l_i/2) e_z)] (hefty)
  CableVector chord_min;              // limits on τ_i, exact for the hefty end-force formulas
  CableVector chord_max;
};
CableLoading cable_loading(const CellGeometry& geometry, const CableChords& chords, CableModel model);

// End tensions and lengths of every cable once τ is known.
struct CableState {
  CableVector tension_platform;  // τ_B, at the anchor
  CableVector tension_exit;      // τ_A, at the exit point
  CableVector chord_length;      // |A - B|
  CableVector unstrained_length; // L0 to command (sag and stretch included where modelled)
  CableVector sag;               // largest vertical distance of the curve below the chord
  bool converged = true;         // catenary solve converged for every cable
};
CableState cable_state(const CellGeometry& geometry, const CableChords& chords,
                       const CableVector& tension, CableModel model);

// --------------------------------------------------------------- elastic catenary (one cable)
// In the cable's vertical plane: origin at A, x horizontal towards B, z up. (fx, fz) is the
// force on the cable at B (fx > 0), l0 the unstrained length, w the weight per unstrained length.
struct CatenaryEnd {
  double x = 0;
  double z = 0;
};
CatenaryEnd catenary_end(double fx, double fz, double l0, double w, double ea);
// Jacobian d(x, z)/d(fz, l0), analytic.
Eigen::Matrix2d catenary_jacobian(double fx, double fz, double l0, double w, double ea);

struct CatenarySolution {
  double fx = 0, fz = 0;       // force on the cable at B (in the cable's plane)
  double unstrained_length = 0;
  double tension_platform = 0;  // at B
  double tension_exit = 0;      // at A
  double sag = 0;
  int iterations = 0;
  bool converged = false;
};
// Given the horizontal force fx, finds (fz, L0) so that the cable from A ends at B = (x, z).
// `guess` warm-starts Newton (pass a previous solution); otherwise the inextensible closed form.
CatenarySolution solve_catenary(double x, double z, double fx, double w, double ea,
                                const CatenarySolution* guess = nullptr);
// Points along the curve from A to B in the cable's plane (for drawing), `count` >= 2.
std::vector<CatenaryEnd> catenary_points(const CatenarySolution& s, double w, double ea, int count);

}  // namespace cablecell::compute
