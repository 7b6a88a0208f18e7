// SPDX-License-Identifier: GPL-3.0-or-later
// The most cables and reconfiguration parameters a cell may have: validation refuses more, and
// the compute library sizes its fixed-capacity vectors by them (compute/types.hpp).
#pragma once

#include <cstddef>

namespace cablecell::model {

inline constexpr int kMaxCellCables = 16;
inline constexpr int kMaxCellParameters = 16;

// Limits every cell must respect besides the counts. They catch typos (a length in mm, a mass in
// g) before they reach an optimiser; the field table (field_table.hpp) gives them to the editor.
// A performance set's size: its cases (poses x motions), poses (position and orientation
// samples) and motions (acceleration samples, one vector of them per check). What a check costs
// per pose and per case on one core, for the estimate a refusal gives.
inline constexpr double kMaxPerformanceCases = 5e7;
inline constexpr double kMaxPerformancePoses = 1e6;
inline constexpr double kMaxPerformanceMotions = 1e6;
inline constexpr double kCheckSecondsPerPose = 2e-6;
inline constexpr double kCheckSecondsPerCase = 40e-9;
inline constexpr double kMaxLength = 1e4;        // m, any length or coordinate
inline constexpr double kMaxMass = 1e7;          // kg
inline constexpr double kMaxAngleDegrees = 1e5;  // any angle: a trajectory may turn many times
// A trajectory's times (time to maximum velocity, sample time) and the least move between two
// via points that is not zero: below a drive's resolution, a move would be planned in no time.
inline constexpr double kMinTrajectoryTime = 1e-6;  // s
inline constexpr double kMaxTrajectoryTime = 1e6;   // s
inline constexpr double kMinTrajectoryMove = 1e-9;  // m
inline constexpr double kMinTrajectoryTurn = 1e-9;  // rad
// The least non-zero move of via-point coordinate `i` (0-2 in m, 3-5 in rad).
inline constexpr double least_trajectory_move(int i) {
  return i < 3 ? kMinTrajectoryMove : kMinTrajectoryTurn;
}
inline constexpr std::size_t kMaxIdLength = 64;
// Magnitudes far beyond any crane hall, small enough that every product the analysis forms
// (mass times acceleration, inertia times ω², tension sums) stays finite.
inline constexpr double kMaxTension = 1e9;          // N
inline constexpr double kMaxYoungModulus = 1e13;    // Pa (steel: 2e11)
inline constexpr double kMaxCableArea = 1.0;        // m²
inline constexpr double kMaxWeightPerLength = 1e6;  // N/m
inline constexpr double kMaxInertia = 1e10;         // kg m², any entry
inline constexpr double kMaxAcceleration = 1e3;     // m/s² and rad/s²
inline constexpr double kMaxAngularVelocity = 1e2;  // rad/s
inline constexpr double kMaxForce = 1e9;            // N, external force
inline constexpr double kMaxMoment = 1e10;          // N m, external moment
// The bound search walks each parameter's range in steps and then bisects to the tolerance:
// steps below these are finer than any drive positions, and a range of more than
// kMaxBoundSteps steps would take hours of feasibility checks.
inline constexpr double kMinBoundStep = 1e-4;       // m
inline constexpr double kMinBoundTolerance = 1e-7;  // m
inline constexpr double kMinOnlineStep = 1e-6;      // m per sample
inline constexpr double kMaxBoundSteps = 1e4;
// Each certification sample is one check of the whole performance set (about 1 ms on the paper
// cell), made again at every step of the box's bisection.
inline constexpr int kMaxCertificationSamples = 10000;

}  // namespace cablecell::model
