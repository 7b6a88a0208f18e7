// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/compute/rotation.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <array>
#include <numbers>

namespace cablecell::compute {
namespace {

const std::array<Vec3, 5> kAngles = {Vec3(0, 0, 0), Vec3(0.3, -0.2, 1.1), Vec3(-1.0, 0.7, -2.5),
                                     Vec3(0, -0.0873, 1.2217), Vec3(2.9, 1.4, 0.4)};

Mat3 reference_rotation(const Vec3& a) {
  return (Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(a.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

// ω from Ṙ Rᵀ = [ω]×, Ṙ by central differences along θ(t) = θ + t θ̇.
Vec3 angular_velocity_by_differences(const Vec3& angles, const Vec3& rates) {
  const double h = 1e-6;
  const Mat3 r_dot = (rotation_matrix(angles + h * rates) - rotation_matrix(angles - h * rates)) / (2 * h);
  const Mat3 skew = r_dot * rotation_matrix(angles).transpose();
  return Vec3(skew(2, 1) - skew(1, 2), skew(0, 2) - skew(2, 0), skew(1, 0) - skew(0, 1)) / 2;
}

TEST(Rotation, IsRzRyRx) {
  for (const Vec3& a : kAngles) {
    EXPECT_LT((rotation_matrix(a) - reference_rotation(a)).norm(), 1e-14) << a.transpose();
  }
  // A quarter turn about z takes x to y.
  const Vec3 x = rotation_matrix(Vec3(0, 0, std::numbers::pi / 2)) * Vec3::UnitX();
  EXPECT_NEAR(x.y(), 1.0, 1e-15);
  EXPECT_NEAR(x.x(), 0.0, 1e-15);
}

TEST(Rotation, EulerRateMatrixGivesTheWorldAngularVelocity) {
  const std::array<Vec3, 3> rates = {Vec3(1, 0, 0), Vec3(0.2, -0.5, 0.9), Vec3(-0.7, 0.3, -0.1)};
  for (const Vec3& a : kAngles) {
    for (const Vec3& r : rates) {
      const Vec3 omega = euler_rate_matrix(a) * r;
      EXPECT_LT((omega - angular_velocity_by_differences(a, r)).norm(), 1e-8) << a.transpose();
    }
  }
  // Only θ̇z: ω = θ̇z e_z whatever the angles.
  EXPECT_LT((euler_rate_matrix(kAngles[2]) * Vec3(0, 0, 2) - Vec3(0, 0, 2)).norm(), 1e-15);
}

TEST(Rotation, EulerRateMatrixDerivativeMatchesDifferences) {
  const std::array<Vec3, 3> rates = {Vec3(0.4, 0.3, -0.8), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const double h = 1e-6;
  for (const Vec3& a : kAngles) {
    for (const Vec3& r : rates) {
      const Mat3 expected = (euler_rate_matrix(a + h * r) - euler_rate_matrix(a - h * r)) / (2 * h);
      EXPECT_LT((euler_rate_matrix_derivative(a, r) - expected).norm(), 1e-8) << a.transpose();
    }
  }
}

TEST(Rotation, AngularAccelerationFromEulerRates) {
  // α = E θ̈ + Ė θ̇ against the second difference of ω(t) along a smooth θ(t).
  const Vec3 a0(0.2, -0.4, 0.6), rate(0.5, -0.3, 0.8), accel(0.1, 0.2, -0.3);
  auto theta = [&](double t) { return Vec3(a0 + t * rate + 0.5 * t * t * accel); };
  auto theta_dot = [&](double t) { return Vec3(rate + t * accel); };
  auto omega = [&](double t) { return Vec3(euler_rate_matrix(theta(t)) * theta_dot(t)); };
  const double h = 1e-5;
  const Vec3 expected = (omega(h) - omega(-h)) / (2 * h);
  const Vec3 alpha = euler_rate_matrix(a0) * accel + euler_rate_matrix_derivative(a0, rate) * rate;
  EXPECT_LT((alpha - expected).norm(), 1e-8);
}

}  // namespace
}  // namespace cablecell::compute
