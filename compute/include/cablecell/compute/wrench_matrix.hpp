// SPDX-License-Identifier: GPL-3.0-or-later
// The wrench matrix W (paper eq. 1): column i is [u_i ; (R b_i) × u_i].
#pragma once

#include "cablecell/compute/cell_geometry.hpp"
#include "cablecell/compute/types.hpp"

namespace cablecell::compute {

WrenchMatrix wrench_matrix(const CableChords& chords);

}  // namespace cablecell::compute
