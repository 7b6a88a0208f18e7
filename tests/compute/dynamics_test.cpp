// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/dynamics.hpp"

#include "cablecell/compute/rotation.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace cablecell::compute {
namespace {

constexpr double kG = 9.81;

PlatformInertia box(double mass, const Vec3& com = Vec3::Zero()) {
  PlatformInertia p;
  p.mass = mass;
  p.center_of_mass = com;
  p.inertia = Vec3(100, 200, 300).asDiagonal();
  return p;
}

void expect_wrench(const Vec6& actual, const Vec6& expected, double tol = 1e-9) {
  EXPECT_LT((actual - expected).norm(), tol * std::max(1.0, expected.norm()))
      << "actual   " << actual.transpose() << "\nexpected " << expected.transpose();
}

TEST(Dynamics, HangingAtRestCarriesTheWeight) {
  const Vec6 f = required_wrench(box(2000), Mat3::Identity(), Motion{});
  expect_wrench(f, (Vec6() << 0, 0, 2000 * kG, 0, 0, 0).finished());
}

TEST(Dynamics, PureVerticalAcceleration) {
  Motion motion;
  motion.acceleration = Vec3(0, 0, 0.7);
  const Mat3 rot = rotation_matrix(Vec3(0.1, -0.2, 0.9));  // d = 0: orientation does not matter
  const Vec6 f = required_wrench(box(2000), rot, motion);
  expect_wrench(f, (Vec6() << 0, 0, 2000 * (kG + 0.7), 0, 0, 0).finished());
  motion.acceleration = Vec3(0.3, -0.4, -0.7);
  expect_wrench(required_wrench(box(2000), rot, motion),
                (Vec6() << 600, -800, 2000 * (kG - 0.7), 0, 0, 0).finished());
}

TEST(Dynamics, SpinAboutAPrincipalAxis) {
  const PlatformInertia p = box(500);
  Motion motion;
  motion.angular_velocity = Vec3(0, 3.0, 0);  // principal axis: ω × I ω = 0
  Vec6 f = required_wrench(p, Mat3::Identity(), motion);
  expect_wrench(f, (Vec6() << 0, 0, 500 * kG, 0, 0, 0).finished());
  motion.angular_acceleration = Vec3(0.5, 0, -0.2);
  f = required_wrench(p, Mat3::Identity(), motion);
  // ω × (I ω) = (0,3,0) × (0,600,0) = 0 still, so the moment is I α.
  expect_wrench(f, (Vec6() << 0, 0, 500 * kG, 100 * 0.5, 0, 300 * -0.2).finished());
  // Off a principal axis the gyroscopic moment appears: ω = (1, 1, 0).
  motion = Motion{};
  motion.angular_velocity = Vec3(1, 1, 0);
  f = required_wrench(p, Mat3::Identity(), motion);
  const Vec3 gyro = Vec3(1, 1, 0).cross(Vec3(100, 200, 0));  // = (0, 0, 100)
  expect_wrench(f, (Vec6() << 0, 0, 500 * kG, gyro.x(), gyro.y(), gyro.z()).finished());
  EXPECT_NEAR(gyro.z(), 100, 1e-12);
}

TEST(Dynamics, OffsetCentreOfMass) {
  const Vec3 d(0.2, -0.1, 0.5);
  const PlatformInertia p = box(1000, d);
  // At rest: the weight's moment about O_p, d × m g e_z.
  Vec6 f = required_wrench(p, Mat3::Identity(), Motion{});
  const Vec3 moment = d.cross(Vec3(0, 0, 1000 * kG));
  expect_wrench(f, (Vec6() << 0, 0, 1000 * kG, moment.x(), moment.y(), moment.z()).finished());
  EXPECT_NEAR(moment.x(), 1000 * kG * -0.1, 1e-9);
  EXPECT_NEAR(moment.y(), -1000 * kG * 0.2, 1e-9);

  // Angular acceleration about z: the centre of mass accelerates by α × d.
  Motion motion;
  motion.angular_acceleration = Vec3(0, 0, 2.0);
  f = required_wrench(p, Mat3::Identity(), motion);
  const Vec3 tangential = Vec3(0, 0, 2.0).cross(d);  // (0.2, 0.4, 0)
  EXPECT_NEAR(f[0], 1000 * tangential.x(), 1e-9);
  EXPECT_NEAR(f[1], 1000 * tangential.y(), 1e-9);
  // Moment about O_p: (I_c + m (dᵀd 1 - d dᵀ)) α + d × m g e_z (parallel axis theorem).
  const Mat3 ip = p.inertia + 1000 * (d.dot(d) * Mat3::Identity() - d * d.transpose());
  const Vec3 expected_moment = ip * Vec3(0, 0, 2.0) + d.cross(Vec3(0, 0, 1000 * kG));
  EXPECT_LT((f.tail<3>() - expected_moment).norm(), 1e-9);
  EXPECT_NEAR(ip(2, 2), 300 + 1000 * (0.04 + 0.01), 1e-9);

  // Spinning at ω about z: centripetal m ω × (ω × d) pulls towards the axis.
  motion = Motion{};
  motion.angular_velocity = Vec3(0, 0, 3.0);
  f = required_wrench(p, Mat3::Identity(), motion);
  EXPECT_NEAR(f[0], -1000 * 9 * 0.2, 1e-9);
  EXPECT_NEAR(f[1], -1000 * 9 * -0.1, 1e-9);
  EXPECT_NEAR(f[2], 1000 * kG, 1e-9);
}

TEST(Dynamics, RotatedInertiaAndOffset) {
  // A quarter turn about z maps the platform's x axis to y: d and I_c turn with it.
  const Vec3 d_platform(0.3, 0, 0);
  const PlatformInertia p = box(800, d_platform);
  const Mat3 rot = rotation_matrix(Vec3(0, 0, std::numbers::pi / 2));
  Motion motion;
  motion.angular_acceleration = Vec3(1.0, 0, 0);
  motion.acceleration = Vec3(0.5, 0, 0);
  const Vec6 f = required_wrench(p, rot, motion);
  const Vec3 d = rot * d_platform;  // (0, 0.3, 0)
  EXPECT_NEAR(d.y(), 0.3, 1e-15);
  const Mat3 ic = rot * p.inertia * rot.transpose();  // diag(200, 100, 300)
  EXPECT_NEAR(ic(0, 0), 200, 1e-12);
  const Mat3 ip = ic + 800 * (d.dot(d) * Mat3::Identity() - d * d.transpose());
  const Vec3 force =
      800 * (motion.acceleration + motion.angular_acceleration.cross(d)) + Vec3(0, 0, 800 * kG);
  const Vec3 moment =
      800 * d.cross(motion.acceleration) + ip * motion.angular_acceleration + d.cross(Vec3(0, 0, 800 * kG));
  expect_wrench(f, (Vec6() << force, moment).finished());
  // Spot values: α × d = (1,0,0) × (0,0.3,0) = (0,0,0.3) lifts the centre of mass.
  EXPECT_NEAR(f[2], 800 * (kG + 0.3), 1e-9);
  EXPECT_NEAR(f[3], (200 + 800 * 0.09) * 1.0 + 0.3 * 800 * kG, 1e-9);  // I_p,xx α_x + d_y m g
}

TEST(Dynamics, ExternalWrenchAndGravity) {
  Motion motion;
  motion.external_wrench << 10, 20, 30, 1, 2, 3;
  const Vec6 f = required_wrench(box(100), Mat3::Identity(), motion, 9.0);
  expect_wrench(f, (Vec6() << -10, -20, 900 - 30, -1, -2, -3).finished());
}

}  // namespace
}  // namespace cablecell::compute
