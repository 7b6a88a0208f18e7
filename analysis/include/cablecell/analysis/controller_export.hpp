// SPDX-License-Identifier: GPL-3.0-or-later
// A controller package (docs/export-format.md): what a winch and base controller needs to play a
// computed trajectory, written atomically into one folder:
//   config.json     the configuration: exit points (world frame, and how they move with r),
//                   anchors (platform frame), cable types and limits, the bounds and r_opt;
//   setpoints.csv   one row per sample: t, pose, r, exit points, and per cable the chord length,
//                   the unstrained length to command, the sag and the tensions at both ends;
//   trajectory.yaml optional: a ROS 2 trajectory_msgs/JointTrajectory (cable lengths and
//                   parameter positions as joints).
// Tensions come from the trajectory study (tension distribution with its cable model); the
// lengths and end tensions are the elastic catenary's for those tensions (cable_models.hpp),
// so sag and stretch are in the length a winch is told to pay out.
#pragma once

#include "cablecell/analysis/strategy.hpp"
#include "cablecell/analysis/trajectory_study.hpp"
#include "cablecell/compute/progress.hpp"
#include "cablecell/model/cell.hpp"
#include "cablecell/model/diagnostics.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cablecell::analysis {

inline constexpr int kControllerConfigVersion = 1;
inline constexpr const char* kControllerConfigFormat = "cablecell-controller-config";

struct ControllerPackageOptions {
  Strategy strategy = Strategy::Online;  // the case played; config.json "mode" names it
  bool ros2 = false;                     // also write trajectory.yaml
  std::string source;                    // where the cell came from (file path, example name), for the record
  std::string generator;                 // "cablecell 0.1.0"
};

struct ControllerPackage {
  nlohmann::json config;
  std::string setpoints_csv;
  std::string ros2_yaml;  // empty unless options.ros2
  std::size_t rows = 0;   // setpoint rows (= trajectory samples)
};

struct PackageResult {
  std::optional<ControllerPackage> package;
  std::string refusal;  // why no package: an incomplete or infeasible study, another cell, ...
  [[nodiscard]] bool ok() const { return package.has_value(); }
};

// Refuses (with the reason) a study that is not complete, a case with an infeasible sample, a
// study computed for a cell with other parameters or cables, and a sample whose catenary has
// no taut solution (the setpoint would be meaningless).
PackageResult make_controller_package(const model::Cell& cell, const TrajectoryStudy& study,
                                      const ControllerPackageOptions& options);

// Writes the package into `directory` as a whole (model::write_folder_atomically): a killed
// process leaves either the old package or the new one. An existing `directory` must be empty or
// hold a previous package and nothing else (config.json says so and every file is one a package
// has); anything else is refused untouched, so that no user file is lost. Returns false with
// `error` naming the folder or file and the reason.
bool write_controller_package(const ControllerPackage& package, const std::filesystem::path& directory,
                              std::string* error = nullptr);
// The same refusals, checked before any analysis runs.
bool check_controller_package_folder(const std::filesystem::path& directory, std::string* error = nullptr);

// The export job: the package of `options.strategy` made from the study and written into
// `directory`. Refused (nothing written) for what make_controller_package refuses; WriteFailed
// with write_controller_package's error.
struct ExportResult {
  enum class Status { Written, Refused, WriteFailed };
  Status status = Status::Refused;
  std::string message;             // the refusal or the write error; empty when Written
  std::size_t rows = 0;            // setpoint rows written
  double energy = 0;               // the played case's total energy (J), as config.json states it
  std::vector<std::string> files;  // the file names written
  [[nodiscard]] bool ok() const { return status == Status::Written; }
};
ExportResult export_controller_package(const model::Cell& cell, const TrajectoryStudy& study,
                                       const ControllerPackageOptions& options,
                                       const std::filesystem::path& directory,
                                       compute::ProgressSink& progress);

// What config.json states, read back (for controllers written in C++, and for tests).
struct ExportedExitPoint {
  std::string cable;
  std::string id;
  compute::Vec3 position = compute::Vec3::Zero();  // world frame, at the configuration's r
  compute::Vec3 at_zero = compute::Vec3::Zero();   // world frame, at r = 0
  std::vector<compute::Vec3> derivative;           // dA/dr_k per parameter (exit points are affine in r)
};
struct ExportedCable {
  std::string id, exit_point, anchor, type;
  compute::Vec3 anchor_position = compute::Vec3::Zero();  // platform frame
  double tension_min = 0, tension_max = 0;
  double young_modulus = 0, area = 0, weight_per_length = 0, diameter = 0;
};
struct ControllerConfig {
  int version = 0;
  std::string cell_id, trajectory_id, mode;
  std::vector<std::string> parameter_ids;
  std::vector<double> r, r_min, r_max, r_opt;  // r: the configuration at the first sample
  std::vector<ExportedExitPoint> exit_points;  // one per cable, in cable order
  std::vector<ExportedCable> cables;
  double platform_mass = 0;
  std::size_t samples = 0;
  double sample_time = 0;
  // Throws std::invalid_argument when r does not have one value per parameter.
  [[nodiscard]] compute::Vec3 exit_point_at(std::size_t cable, const std::vector<double>& r) const;
};
// Problems name the JSON pointer: a wrong format or a newer version, a missing or mistyped field.
model::Loaded<ControllerConfig> read_controller_config(const std::filesystem::path& file);
model::Loaded<ControllerConfig> controller_config_from_json(const nlohmann::json& j);

}  // namespace cablecell::analysis
