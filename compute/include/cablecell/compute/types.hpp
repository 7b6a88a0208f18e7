// SPDX-License-Identifier: GPL-3.0-or-later
// Fixed-capacity Eigen types for the hot paths: a cell has at most kMaxCables cables, so these
// live on the stack and the tension distribution allocates nothing.
#pragma once

#include "cablecell/model/limits.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products everywhere

namespace cablecell::compute {

inline constexpr int kMaxCables = model::kMaxCellCables;
inline constexpr int kMaxParameters = model::kMaxCellParameters;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// One value per cable.
using CableVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCables, 1>;
// One column per cable (exit points, anchors in the world).
using CablePoints = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxCables>;
// The wrench matrix W, 6 x m (paper eq. 1).
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxCables>;
// Reconfiguration parameters r1..rp.
using ParameterVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParameters, 1>;

// A platform pose: position of O_p in the world and Euler angles (θx, θy, θz), R = Rz·Ry·Rx.
struct Pose {
  Vec3 position = Vec3::Zero();
  Vec3 angles = Vec3::Zero();  // rad
};

// The motion state that, with the pose, sets the required wrench.
struct Motion {
  Vec3 acceleration = Vec3::Zero();          // of O_p, m/s²
  Vec3 angular_velocity = Vec3::Zero();      // rad/s, world frame
  Vec3 angular_acceleration = Vec3::Zero();  // rad/s², world frame
  Vec6 external_wrench = Vec6::Zero();       // applied to the platform at O_p, world frame
};

}  // namespace cablecell::compute
