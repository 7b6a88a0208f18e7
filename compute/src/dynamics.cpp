// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/dynamics.hpp"

namespace cablecell::compute {

Vec6 required_wrench(const PlatformInertia& platform, const Mat3& rotation, const Motion& motion,
                     double gravity) {
  const double m = platform.mass;
  const Vec3 d = rotation * platform.center_of_mass;
  const Vec3& a = motion.acceleration;
  const Vec3& w = motion.angular_velocity;
  const Vec3& alpha = motion.angular_acceleration;
  const Mat3 inertia_p = rotation * platform.inertia * rotation.transpose() +
                         m * (d.dot(d) * Mat3::Identity() - d * d.transpose());
  const Vec3 force = m * (a + alpha.cross(d) + w.cross(w.cross(d)));
  const Vec3 moment = m * d.cross(a) + inertia_p * alpha + w.cross(inertia_p * w);
  const Vec3 weight(0.0, 0.0, m * gravity);  // the paper's m_p G, G = (0 0 g)
  Vec6 f;
  f.head<3>() = force + weight - motion.external_wrench.head<3>();
  f.tail<3>() = moment + d.cross(weight) - motion.external_wrench.tail<3>();
  return f;
}

}  // namespace cablecell::compute
