// SPDX-License-Identifier: GPL-3.0-or-later
// Orientation conventions: R = Rz(θz)·Ry(θy)·Rx(θx) (docs/paper-cell.md, "Rotation").
#pragma once

#include "cablecell/compute/types.hpp"

namespace cablecell::compute {

Mat3 rotation_matrix(const Vec3& angles);
// E(θ) such that the world-frame angular velocity ω = E(θ)·θ̇ for R = Rz·Ry·Rx.
Mat3 euler_rate_matrix(const Vec3& angles);
// dE/dt for the angular acceleration α = E θ̈ + Ė θ̇.
Mat3 euler_rate_matrix_derivative(const Vec3& angles, const Vec3& rates);

}  // namespace cablecell::compute
