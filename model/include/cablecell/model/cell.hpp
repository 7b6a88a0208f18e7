// SPDX-License-Identifier: GPL-3.0-or-later
// The description of one working cell of a reconfigurable suspended cable robot.
// Plain data, SI units, z up, angles in radians (the file format stores degrees).
// No Qt, no VTK: everything above this layer reads and edits these structs.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cablecell::model {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

inline constexpr int kFormatVersion = 1;
inline constexpr double kGravity = 9.81;  // m/s², the paper's g

// ---------------------------------------------------------------- building and obstacles

// An axis-aligned box turned by `rotation` (Rz·Ry·Rx Euler angles, radians) about its centre.
struct BoxShape {
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Ones();  // full edge lengths
  Vec3 rotation = Vec3::Zero();
  bool operator==(const BoxShape&) const = default;
};

// A vertical-axis cylinder by default; `rotation` turns its axis (initially +z) about `center`.
struct CylinderShape {
  Vec3 center = Vec3::Zero();  // centre of the cylinder (mid-height)
  double radius = 0.5;
  double height = 1.0;
  Vec3 rotation = Vec3::Zero();
  bool operator==(const CylinderShape&) const = default;
};

// A triangle mesh read from an STL or OBJ file. `path` is as written in the cell file;
// relative paths resolve against the cell file's folder. Placement: world = R·(scale·v) + t.
struct MeshShape {
  std::string path;
  Vec3 translation = Vec3::Zero();
  Vec3 rotation = Vec3::Zero();
  double scale = 1.0;
  bool operator==(const MeshShape&) const = default;
};

using Shape = std::variant<BoxShape, CylinderShape, MeshShape>;

struct Obstacle {
  std::string id;
  std::string name;
  Shape shape;
  bool operator==(const Obstacle&) const = default;
};

// The building's free volume: the box [min_corner, min_corner + size]; the floor is z = min_corner.z.
struct Building {
  Vec3 min_corner = Vec3(-11.0, -8.0, -0.1);
  Vec3 size = Vec3(22.0, 14.0, 6.4);
  std::vector<Obstacle> obstacles;
  bool operator==(const Building&) const = default;
  [[nodiscard]] Vec3 max_corner() const { return min_corner + size; }
};

// ---------------------------------------------------------------- cranes, bases, exit points

// An overhead bridge crane. Its bridge is the segment from `bridge_origin + p·rail_direction`
// along `bridge_direction` for `bridge_length`, where p is the crane's position on its rails:
// `rail_position` when fixed, or set by a reconfiguration parameter that drives this crane.
struct Crane {
  std::string id;
  std::string name;
  Vec3 bridge_origin = Vec3::Zero();      // world position of the bridge's start at p = 0
  Vec3 bridge_direction = Vec3::UnitX();  // unit, along the bridge
  Vec3 rail_direction = Vec3::UnitY();    // unit, the direction the bridge travels; ⟂ bridge
  double bridge_length = 22.0;
  double rail_position = 0.0;  // p when no parameter drives the crane
  double rail_min = 0.0;       // end stops of p
  double rail_max = 0.0;
  bool operator==(const Crane&) const = default;
};

// A cable exit point carried by a mobile base. The offset is in the bridge frame:
// (along the bridge, along the rail, up), from the base's reference point.
struct ExitPoint {
  std::string id;
  Vec3 offset = Vec3::Zero();
  bool operator==(const ExitPoint&) const = default;
};

// A mobile base riding on a crane's bridge. Its reference point sits at bridge coordinate s
// (distance from the bridge start): `position` when fixed, or set by a parameter.
struct MobileBase {
  std::string id;
  std::string name;
  std::string crane;        // id of the crane it rides on
  double position = 0.0;    // s when no parameter drives the base
  double travel_min = 0.0;  // end stops of s on the bridge
  double travel_max = 0.0;
  std::vector<ExitPoint> exit_points;
  bool operator==(const MobileBase&) const = default;
};

// ---------------------------------------------------------------- reconfiguration parameters

// A parameter moves its targets linearly: coordinate = origin + direction·r, where the
// coordinate is a base's s along its bridge or a crane's p along its rails. With origin at the
// end stop and direction pointing inwards, r is the inward travel from the stop (paper's r_k).
struct Drive {
  enum class Target { Base, Crane };
  Target target = Target::Base;
  std::string id;  // base or crane id
  double origin = 0.0;
  double direction = 1.0;  // +1 or -1
  bool operator==(const Drive&) const = default;
};

struct Parameter {
  std::string id;  // "r1", ...
  std::string name;
  double lower = 0.0;  // limits of r (m)
  double upper = 0.0;
  double initial = 0.0;        // the value shown when the cell is opened
  std::string coupling_group;  // parameters in one group move together in the bound heuristic
  std::vector<Drive> drives;
  bool operator==(const Parameter&) const = default;
};

// ---------------------------------------------------------------- platform and cables

struct Anchor {
  std::string id;
  Vec3 position = Vec3::Zero();  // in the platform frame
  bool operator==(const Anchor&) const = default;
};

struct Platform {
  std::string id = "platform";
  std::string name;
  double mass = 1.0;                   // kg
  Vec3 center_of_mass = Vec3::Zero();  // O_pC in the platform frame (the paper's d before R)
  Mat3 inertia = Mat3::Identity();     // about the centre of mass, platform frame (kg m²)
  std::vector<Anchor> anchors;
  std::variant<BoxShape, MeshShape> shape = BoxShape{};  // collision shape, platform frame
  bool operator==(const Platform&) const = default;
};

struct CableType {
  std::string id;
  std::string name;
  double young_modulus = 150e9;       // E, Pa
  double area = 4.3937e-5;            // A0, m²
  double weight_per_length = 3.3955;  // w, N/m
  double diameter = 0.0075;           // m
  double tension_min = 100.0;         // N, checked at the platform end
  double tension_max = 31000.0;       // N, checked at the exit point (winch) end
  bool operator==(const CableType&) const = default;
};

struct Cable {
  std::string id;
  std::string exit_point;  // exit point id
  std::string anchor;      // anchor id
  std::string type;        // cable type id
  bool operator==(const Cable&) const = default;
};

// ---------------------------------------------------------------- performance and trajectories

// A closed interval sampled at `samples` evenly spaced values (1 sample: min == max).
struct Range {
  double min = 0.0;
  double max = 0.0;
  int samples = 1;
  bool operator==(const Range&) const = default;
  [[nodiscard]] double value(int k) const {
    return samples <= 1 ? min : min + (max - min) * static_cast<double>(k) / (samples - 1);
  }
};

// The required performance: every combination of the discretised values must be feasible.
struct PerformanceSet {
  Range x, y, z;                         // platform position (m)
  Range theta_x, theta_y, theta_z;       // orientation (rad), R = Rz·Ry·Rx
  Range acc_x, acc_y, acc_z;             // linear acceleration (m/s²)
  Range alpha_x, alpha_y, alpha_z;       // angular acceleration (rad/s²)
  Vec3 angular_velocity = Vec3::Zero();  // rad/s, the same for every case
  Vec6 external_wrench = Vec6::Zero();   // (F, M) applied to the platform at O_p, world frame
  bool operator==(const PerformanceSet&) const = default;
};

// One via point: (x, y, z) in m and (θx, θy, θz) in rad.
using ViaPoint = Vec6;

struct Trajectory {
  std::string id;
  std::string name;
  std::vector<ViaPoint> via_points;
  Vec6 max_acceleration = Vec6::Constant(0.7);  // per coordinate: m/s² then rad/s²
  double time_to_max_velocity = 0.5;            // s; v_max = a_max · this (paper's t_vmax)
  double smoothing_time = 0.1;                  // s; ramp of the acceleration steps (0: none)
  double sample_time = 0.01;                    // s
  bool blend = false;                           // false: stop at every via point
  bool operator==(const Trajectory&) const = default;
};

enum class CableModel { Straight, Hefty, Catenary };
enum class EnergyMode { Absolute, Motoring, Regenerative };
// What the offline optimum minimises at each boundary pose before the global criterion combines
// the poses (paper eq. 11-12): the sum of the cable tensions (the paper's index), or the
// compliance in the platform's softest direction, 1 / λ_min of the scaled stiffness.
enum class OfflineCriterion { Tensions, Compliance };

struct AnalysisSettings {
  CableModel cable_model = CableModel::Hefty;
  double bound_step = 0.1;         // dr of the bound search (m)
  double bound_tolerance = 0.001;  // bisection tolerance on the bounds (m)
  double online_step = 0.005;      // Δr per sample (m)
  int online_iterations = 3;       // optimiser iterations per online sample
  int offline_max_evaluations = 2000;
  double cable_clearance = 0.0;     // extra distance between cables beyond their radii (m)
  double obstacle_clearance = 0.0;  // extra distance to obstacles and the platform (m)
  int certification_samples = 64;   // random interior points checked when certifying B_r
  EnergyMode energy_mode = EnergyMode::Absolute;
  OfflineCriterion offline_criterion = OfflineCriterion::Tensions;
  bool operator==(const AnalysisSettings&) const = default;
};

// ---------------------------------------------------------------- the cell

struct Cell {
  std::string id = "cell";
  std::string name;
  std::string description;
  Building building;
  std::vector<Crane> cranes;
  std::vector<MobileBase> bases;
  std::vector<Parameter> parameters;
  Platform platform;
  std::vector<CableType> cable_types;
  std::vector<Cable> cables;
  PerformanceSet performance;
  std::vector<Trajectory> trajectories;
  AnalysisSettings analysis;
  bool operator==(const Cell&) const = default;

  // Look-ups by id; nullptr when absent.
  [[nodiscard]] const Crane* find_crane(std::string_view key) const;
  [[nodiscard]] const MobileBase* find_base(std::string_view key) const;
  [[nodiscard]] const Parameter* find_parameter(std::string_view key) const;
  [[nodiscard]] const Anchor* find_anchor(std::string_view key) const;
  [[nodiscard]] const CableType* find_cable_type(std::string_view key) const;
  [[nodiscard]] const Trajectory* find_trajectory(std::string_view key) const;
  // The base carrying an exit point, and the exit point; {nullptr, nullptr} when absent.
  [[nodiscard]] std::pair<const MobileBase*, const ExitPoint*> find_exit_point(std::string_view key) const;

  [[nodiscard]] std::size_t performance_case_count() const;
  [[nodiscard]] std::vector<double> initial_parameters() const;
};

}  // namespace cablecell::model
