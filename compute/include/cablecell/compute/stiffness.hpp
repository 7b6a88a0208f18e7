// SPDX-License-Identifier: GPL-3.0-or-later
// The platform's stiffness at a pose (docs/method.md, "Stiffness"): how the wrench the cables
// apply to the platform changes when the platform moves a little, the winches holding every
// cable's unstrained length L0 fixed.
//
// Coordinates: δx = (δp, δφ), δp the displacement of O_p and δφ a small rotation vector in world
// axes (R → (1 + [δφ]×) R); wrenches are moments about O_p in world axes, as in W. K is the
// wrench an external load must add to hold the platform displaced by δx: δw_ext = K δx, i.e. the
// cables' wrench changes by -K δx. Per cable, with G_i = -∂F_i/∂B_i (3 x 3, F_i the force of
// cable i on the platform at B_i, r_i = R b_i) and J_i = [1, -[r_i]×] (δB_i = J_i δx):
//     K_cables = Σ_i J_iᵀ G_i J_i − Σ_i [0 0; 0 [F_i]×[r_i]×].
// Straight cable: G = k u uᵀ + (τ/l)(1 − u uᵀ), k = E A0 / L0 (Behzadipour & Khajepour 2006).
// Hefty cable: its own τ(l, cos θ) at fixed L0, sag compliance included, and the half weight
// w l/2 that moves with l. Catenary: Irvine's exact in-plane flexibility, inverted, and F_x / x
// out of the plane. `elastic` is Σ k_i w_i w_iᵀ with k_i = u_iᵀ G_i u_i (the stiffness along the
// chord), `geometric` the rest of K_cables. `load` is the platform weight's term (a centre of
// mass off O_p turns with the platform); an external wrench at O_p fixed in the world adds none.
#pragma once

#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/types.hpp"
#include "cablecell/model/cell.hpp"

#include <array>
#include <cstdint>
#include <span>

namespace cablecell::compute {

struct PlatformStiffness {
  Mat6 matrix = Mat6::Zero();     // K = elastic + geometric + load; blocks N/m, N, N, N m (per rad)
  Mat6 elastic = Mat6::Zero();    // Σ k_i w_i w_iᵀ
  Mat6 geometric = Mat6::Zero();  // the tensions' part: directions and anchor vectors turning
  Mat6 load = Mat6::Zero();       // the platform weight about a centre of mass off O_p
  CableVector axial_stiffness;    // k_i (N/m): E A0 / L0, softened by the sag where modelled
  std::uint32_t slack_mask = 0;   // bit i: cable i has no tension and adds nothing
  bool converged = true;          // every catenary solve converged (always true otherwise)
  [[nodiscard]] bool all_taut() const { return slack_mask == 0; }
};

// The cables' part (load zero). `cables` has one entry per chord; `catenary`, with
// CableModel::Catenary, gives the solutions cable_state() found for these tensions (the same
// fx = τ cos θ), so they are not solved again; null solves them here. A cable whose catenary is
// not converged, or whose chord is vertical (no cable plane), falls back to the hefty model and
// clears `converged` for the former. Throws std::invalid_argument when the sizes do not match.
// Allocates nothing on the heap.
PlatformStiffness platform_stiffness(const CableChords& chords, std::span<const CableProperties> cables,
                                     const CableVector& tension, CableModel model,
                                     const std::array<CatenarySolution, kMaxCables>* catenary = nullptr);
// The whole platform: the cables of `geometry` and the platform weight's term at `pose`.
PlatformStiffness platform_stiffness(const CellGeometry& geometry, const CableChords& chords,
                                     const Pose& pose, const CableVector& tension, CableModel model,
                                     const std::array<CatenarySolution, kMaxCables>* catenary = nullptr,
                                     double gravity = model::kGravity);

// The platform weight's term, −[0 0; 0 [F_g]×[d]×] with F_g = −m g e_z and d = R · O_pC.
Mat6 weight_stiffness(const PlatformInertia& platform, const Mat3& rotation,
                      double gravity = model::kGravity);

// The length that turns a rotation into a displacement for the scaled metric: the largest
// distance of an anchor from O_p (a rotation δφ moves no anchor farther than L_c |δφ|). 1 m when
// every anchor is on O_p.
double characteristic_length(const CablePoints& anchors_platform);

// What the indices measure the platform against: a force of `force` newtons in any direction
// and a moment of `moment` newton metres about any axis.
struct ReferenceWrench {
  double force = 1000.0;   // N
  double moment = 1000.0;  // N m
};
// The magnitudes of an external wrench's force and moment, each replaced by the default above
// when it is zero.
ReferenceWrench reference_wrench(const Vec6& external_wrench);

struct StiffnessIndices {
  // Eigenvalues of the symmetric part of S⁻¹ K S⁻¹, S = diag(1, 1, 1, L_c, L_c, L_c): the
  // stiffness in the direction where the platform is softest and hardest, rotations counted as
  // L_c |δφ| (N/m).
  double min_eigenvalue = 0;
  double max_eigenvalue = 0;
  Vec6 softest_direction = Vec6::Zero();  // unit, scaled coordinates (δp, L_c δφ)
  // Largest |δp| under a force of ReferenceWrench::force in any direction (no moment), and largest
  // |δφ| under a moment of ReferenceWrench::moment about any axis (no force), from K⁻¹; +infinity
  // when the platform is not stable.
  double displacement = 0;  // m
  double rotation = 0;      // rad
  bool stable = false;      // min_eigenvalue > 0
};
// Throws std::invalid_argument for a characteristic length that is not finite and > 0, or a
// negative or non-finite reference. Allocates nothing on the heap.
StiffnessIndices stiffness_indices(const Mat6& stiffness, double characteristic_length,
                                   const ReferenceWrench& reference = {});

}  // namespace cablecell::compute
