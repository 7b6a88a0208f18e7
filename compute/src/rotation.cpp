// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/rotation.hpp"

#include <cmath>

namespace cablecell::compute {

Mat3 rotation_matrix(const Vec3& a) {
  const double cx = std::cos(a.x()), sx = std::sin(a.x());
  const double cy = std::cos(a.y()), sy = std::sin(a.y());
  const double cz = std::cos(a.z()), sz = std::sin(a.z());
  Mat3 r;
  // Rz(θz)·Ry(θy)·Rx(θx), written out to avoid three matrix products on the hot path.
  r << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,  //
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,   //
      -sy, cy * sx, cy * cx;
  return r;
}

// ω = θ̇z e_z + θ̇y Rz e_y + θ̇x Rz Ry e_x.
Mat3 euler_rate_matrix(const Vec3& a) {
  const double cy = std::cos(a.y()), sy = std::sin(a.y());
  const double cz = std::cos(a.z()), sz = std::sin(a.z());
  Mat3 e;
  e << cz * cy, -sz, 0.0,  //
      sz * cy, cz, 0.0,    //
      -sy, 0.0, 1.0;
  return e;
}

Mat3 euler_rate_matrix_derivative(const Vec3& a, const Vec3& rates) {
  const double cy = std::cos(a.y()), sy = std::sin(a.y());
  const double cz = std::cos(a.z()), sz = std::sin(a.z());
  const double dy = rates.y(), dz = rates.z();
  Mat3 d;
  d << -sz * dz * cy - cz * sy * dy, -cz * dz, 0.0,  //
      cz * dz * cy - sz * sy * dy, -sz * dz, 0.0,    //
      -cy * dy, 0.0, 0.0;
  return d;
}

}  // namespace cablecell::compute
