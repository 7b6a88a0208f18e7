// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/wrench_matrix.hpp"

namespace cablecell::compute {

WrenchMatrix wrench_matrix(const CableChords& chords) {
  const auto m = chords.directions.cols();
  WrenchMatrix w(6, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Vec3 u = chords.directions.col(i);
    const Vec3 b = chords.relative_anchors.col(i);
    w.block<3, 1>(0, i) = u;
    w.block<3, 1>(3, i) = b.cross(u);
  }
  return w;
}

}  // namespace cablecell::compute
