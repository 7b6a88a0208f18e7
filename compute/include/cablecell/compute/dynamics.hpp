// SPDX-License-Identifier: GPL-3.0-or-later
// Platform dynamics (paper eq. 3-6): the wrench the cables must apply, W·τ = f.
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/types.hpp"

namespace cablecell::compute {

// f = [F; M_p] + [m g e_z; d × m g e_z] - external wrench, with d = R·O_pC,
// F = m (a + α × d + ω × (ω × d)), M_p = m d × a + I_p α + ω × (I_p ω),
// I_p = R I_c Rᵀ + m ((dᵀd) 1 - d dᵀ). Moments about O_p, world axes.
Vec6 required_wrench(const PlatformInertia& platform, const Mat3& rotation, const Motion& motion,
                     double gravity = model::kGravity);

}  // namespace cablecell::compute
