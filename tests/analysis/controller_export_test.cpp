// SPDX-License-Identifier: GPL-3.0-or-later
// The controller package of the paper cell: config.json read back reproduces the configuration,
// setpoints.csv has one row per sample whose numbers are the analysis's, the ROS 2 YAML matches
// it, and the folder is written as a whole or not at all.
#include "cablecell/analysis/controller_export.hpp"
#include "cablecell/compute/cable_models.hpp"
#include "cablecell/compute/progress.hpp"
#include "paper_cell.hpp"
#include "text_file.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

namespace cablecell::analysis {
namespace {

using namespace compute;

namespace fs = std::filesystem;
using cablecell::testing::read_text_file;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string line;
  while (std::getline(s, line)) out.push_back(line);
  return out;
}

class ControllerExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = new model::Cell(cablecell::testing::paper_cell());
    NullProgress progress;
    report_ = new TrajectoryStudy(study_trajectory(*cell_, {}, "", analysis_options(*cell_), progress));
  }
  static void TearDownTestSuite() {
    delete report_;
    delete cell_;
  }
  void SetUp() override {
    ASSERT_TRUE(report_->complete()) << report_->message;
    dir_ = fs::temp_directory_path() / ("cablecell-export-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static ControllerPackage package(Strategy strategy, bool ros2 = false) {
    ControllerPackageOptions options;
    options.strategy = strategy;
    options.ros2 = ros2;
    options.source = "paper cell fixture";
    options.generator = "cablecell test";
    PackageResult made = make_controller_package(*cell_, *report_, options);
    EXPECT_TRUE(made.ok()) << made.refusal;
    return made.ok() ? std::move(*made.package) : ControllerPackage{};
  }

  static model::Cell* cell_;
  static TrajectoryStudy* report_;
  fs::path dir_;
};
model::Cell* ControllerExport::cell_ = nullptr;
TrajectoryStudy* ControllerExport::report_ = nullptr;

TEST_F(ControllerExport, ConfigReadBackReproducesTheConfiguration) {
  const ControllerPackage p = package(Strategy::Online);
  ASSERT_TRUE(write_controller_package(p, dir_ / "package"));
  const auto read_back = read_controller_config(dir_ / "package" / "config.json");
  ASSERT_TRUE(read_back.ok()) << (read_back.problems.empty() ? "" : read_back.problems.front().to_string());
  const ControllerConfig& c = *read_back.value;
  const CellGeometry geometry(*cell_);
  EXPECT_EQ(c.version, kControllerConfigVersion);
  EXPECT_EQ(c.cell_id, cell_->id);
  EXPECT_EQ(c.trajectory_id, "paper-trajectory");
  EXPECT_EQ(c.mode, "online");
  EXPECT_EQ(c.parameter_ids, geometry.parameter_ids());
  EXPECT_EQ(c.samples, report_->trajectory.samples.size());
  EXPECT_DOUBLE_EQ(c.sample_time, 0.01);
  EXPECT_DOUBLE_EQ(c.platform_mass, 2000.0);
  const auto p_count = static_cast<std::size_t>(geometry.parameter_count());
  ASSERT_EQ(c.r.size(), p_count);
  for (std::size_t k = 0; k < p_count; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    EXPECT_DOUBLE_EQ(c.r[k], report_->offline.r_opt[i]);  // online starts at r_opt
    EXPECT_DOUBLE_EQ(c.r_min[k], report_->bounds.lower[i]);
    EXPECT_DOUBLE_EQ(c.r_max[k], report_->bounds.upper[i]);
    EXPECT_DOUBLE_EQ(c.r_opt[k], report_->offline.r_opt[i]);
  }
  ASSERT_EQ(c.cables.size(), 8U);
  ASSERT_EQ(c.exit_points.size(), 8U);
  // The exit points at the stated r, and the affine model they ride on, at r and at r_min.
  const ParameterVector r0 = report_->offline.r_opt;
  const CablePoints a0 = geometry.exit_points(r0);
  const CablePoints a_min = geometry.exit_points(report_->bounds.lower);
  for (std::size_t i = 0; i < 8; ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    EXPECT_TRUE(c.exit_points[i].position.isApprox(a0.col(col), 1e-14)) << i;
    EXPECT_LT((c.exit_point_at(i, c.r) - a0.col(col)).norm(), 1e-12) << i;
    EXPECT_LT((c.exit_point_at(i, c.r_min) - a_min.col(col)).norm(), 1e-12) << i;
    EXPECT_EQ(c.cables[i].id, cell_->cables[i].id);
    EXPECT_EQ(c.cables[i].anchor, cell_->cables[i].anchor);
    EXPECT_EQ(c.cables[i].anchor_position, cell_->platform.anchors[i].position);
    EXPECT_DOUBLE_EQ(c.cables[i].tension_min, 100.0);
    EXPECT_DOUBLE_EQ(c.cables[i].tension_max, 31000.0);
    EXPECT_DOUBLE_EQ(c.cables[i].young_modulus, 150e9);
    EXPECT_DOUBLE_EQ(c.cables[i].weight_per_length, 3.3955);
  }
}

// Found by tests/fuzz/controller_config_fuzzer.cpp: a version past int's range wrapped round to a
// supported one, and the sample count was converted to an integer whatever it was (undefined
// behaviour beyond std::size_t's range, a fraction or a sign dropped silently).
TEST_F(ControllerExport, ConfigReadBackRefusesAVersionOrSampleCountItCannotHold) {
  const nlohmann::json config = package(Strategy::FixedAtROpt).config;
  ASSERT_TRUE(controller_config_from_json(config).ok());
  auto problem_at = [](const nlohmann::json& j) {
    const auto read = controller_config_from_json(j);
    EXPECT_FALSE(read.value.has_value());
    return read.problems.empty() ? std::string("(none)") : read.problems.front().pointer;
  };
  for (const nlohmann::json& version :
       {nlohmann::json(4294967297LL), nlohmann::json(18446744073709551615ULL)}) {
    nlohmann::json j = config;
    j["version"] = version;
    EXPECT_EQ(problem_at(j), "/version") << version;
  }
  for (const double samples : {1e300, 4181.5, -1.0}) {
    nlohmann::json j = config;
    j["trajectory"]["samples"] = samples;
    EXPECT_EQ(problem_at(j), "/trajectory/samples") << samples;
  }
  // A NUL after the config: the parser would stop there and read the config as whole.
  const fs::path file = dir_ / "config.json";
  std::ofstream(file, std::ios::binary) << config.dump() << std::string(1, '\0') << "more";
  const auto read = read_controller_config(file);
  EXPECT_FALSE(read.value.has_value());
  ASSERT_EQ(read.problems.size(), 1U);
  EXPECT_EQ(read.problems[0].message,
            "not valid JSON: a NUL byte at byte " + std::to_string(config.dump().size()));
}

// The exit points ride on an affine model with one derivative column per parameter: a config
// whose columns do not match its parameters is refused, and a wrong-length r is never truncated.
TEST_F(ControllerExport, ExitPointModelHasOneColumnPerParameter) {
  const nlohmann::json config = package(Strategy::FixedAtROpt).config;
  const auto good = controller_config_from_json(config);
  ASSERT_TRUE(good.ok());
  const ControllerConfig& c = *good.value;
  ASSERT_EQ(c.r.size(), 4U);
  std::vector<double> shorter(c.r.begin(), c.r.end() - 1);
  std::vector<double> longer = c.r;
  longer.push_back(1.0);
  EXPECT_THROW((void)c.exit_point_at(0, shorter), std::invalid_argument);
  EXPECT_THROW((void)c.exit_point_at(0, longer), std::invalid_argument);
  EXPECT_NO_THROW((void)c.exit_point_at(0, c.r));

  nlohmann::json j = config;
  j["configuration"]["exit_points"][3]["derivative"].erase(1);
  const auto read = controller_config_from_json(j);
  EXPECT_FALSE(read.value.has_value());
  ASSERT_EQ(read.problems.size(), 1U);
  EXPECT_EQ(read.problems[0].pointer, "/configuration/exit_points/3/derivative");
  EXPECT_EQ(read.problems[0].message, "must have one column per parameter (4)");
}

TEST_F(ControllerExport, UnitsAndFramesAreStated) {
  const ControllerPackage p = package(Strategy::FixedAtROpt);
  const nlohmann::json& j = p.config;
  EXPECT_EQ(j["format"], kControllerConfigFormat);
  EXPECT_EQ(j["units"]["length"], "m");
  EXPECT_EQ(j["units"]["angle"], "rad");
  EXPECT_EQ(j["units"]["force"], "N");
  EXPECT_EQ(j["units"]["time"], "s");
  for (const char* frame : {"world", "platform", "orientation"}) {
    ASSERT_TRUE(j["frames"].contains(frame)) << frame;
    EXPECT_FALSE(j["frames"][frame].get<std::string>().empty()) << frame;
  }
  EXPECT_EQ(j["cable_model"]["lengths_and_end_tensions"], "catenary");
  const auto header = split(lines(p.setpoints_csv).front());
  for (const auto& column : header) {
    const bool unit = column.ends_with(" [s]") || column.ends_with(" [m]") || column.ends_with(" [rad]") ||
                      column.ends_with(" [N]") || column.ends_with(" [J]");
    EXPECT_TRUE(unit) << "column without a unit: " << column;
  }
}

TEST_F(ControllerExport, SetpointsMatchTheComputedResult) {
  const ControllerPackage p = package(Strategy::Online);
  const auto rows = lines(p.setpoints_csv);
  const auto& samples = report_->trajectory.samples;
  const auto& online = report_->online.energy.samples;
  ASSERT_EQ(rows.size(), samples.size() + 1);  // header + one row per sample
  EXPECT_EQ(p.rows, samples.size());
  const auto header = split(rows.front());
  const int m = 8, params = 4;
  ASSERT_EQ(header.size(), static_cast<std::size_t>(7 + params + 3 * m + 5 * m + 1));
  EXPECT_EQ(header[0], "t [s]");
  EXPECT_EQ(header[4], "theta_x [rad]");
  EXPECT_EQ(header[7], "r1 [m]");
  EXPECT_EQ(header[11], "cable-1.exit_x [m]");
  const std::size_t cable_block = 7 + params + 3 * m;
  EXPECT_EQ(header[cable_block], "cable-1.chord_length [m]");
  EXPECT_EQ(header[cable_block + 1], "cable-1.unstrained_length [m]");
  EXPECT_EQ(header[cable_block + 3], "cable-1.tension_exit [N]");
  EXPECT_EQ(header[cable_block + 4], "cable-1.tension_platform [N]");

  const CellGeometry geometry(*cell_);
  for (const std::size_t s : {std::size_t{0}, std::size_t{1}, samples.size() / 3, samples.size() - 1}) {
    const auto row = split(rows[s + 1]);
    ASSERT_EQ(row.size(), header.size()) << "row " << s;
    auto value = [&](std::size_t k) { return std::stod(row[k]); };
    EXPECT_NEAR(value(0), samples[s].time, 1e-9);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(value(1 + static_cast<std::size_t>(j)), samples[s].pose[j], 1e-9);
    for (int k = 0; k < params; ++k)
      EXPECT_NEAR(value(7 + static_cast<std::size_t>(k)), online[s].r[k], 1e-9);
    // Lengths and tensions: the analysis's chord, the catenary of its tensions (recomputed here).
    const CableChords chords = cable_chords(geometry, online[s].r, samples[s].platform_pose());
    const CableState state = cable_state(geometry, chords, online[s].tension, CableModel::Catenary);
    for (int i = 0; i < m; ++i) {
      const std::size_t at = cable_block + 5 * static_cast<std::size_t>(i);
      EXPECT_NEAR(value(at), online[s].length[i], 1e-8 * online[s].length[i])
          << "sample " << s << " cable " << i;
      EXPECT_NEAR(value(at + 1), state.unstrained_length[i], 1e-8 * state.unstrained_length[i]);
      EXPECT_NEAR(value(at + 3), state.tension_exit[i], 1e-6 * state.tension_exit[i]);
      EXPECT_NEAR(value(at + 4), state.tension_platform[i], 1e-6 * state.tension_platform[i]);
      // Steel under a few kN: the unstrained length is shorter than the chord by the stretch
      // (~τ/EA, under 0.5 %), the sag adds far less.
      EXPECT_LT(value(at + 1), value(at));
      EXPECT_GT(value(at + 1), 0.995 * value(at));
      // The winch end carries the cable's weight on top of the platform end's tension.
      EXPECT_GT(value(at + 3), value(at + 4));
    }
  }
}

TEST_F(ControllerExport, FixedCasesKeepTheirConfiguration) {
  const ControllerPackage p = package(Strategy::FixedAtRMin);
  const auto rows = lines(p.setpoints_csv);
  for (const std::size_t s : {std::size_t{1}, rows.size() - 1}) {
    const auto row = split(rows[s]);
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_NEAR(std::stod(row[7 + k]), report_->bounds.lower[static_cast<Eigen::Index>(k)], 1e-9);
  }
  EXPECT_EQ(p.config["mode"], "rmin");
  EXPECT_DOUBLE_EQ(p.config["energy"]["total"].get<double>(), report_->at_r_min.total);
}

TEST_F(ControllerExport, Ros2TrajectoryHasOnePointPerSample) {
  const ControllerPackage p = package(Strategy::Online, true);
  const auto yaml = lines(p.ros2_yaml);
  std::size_t joints = 0, points = 0;
  bool in_names = false;
  std::vector<std::string> times;
  for (const auto& line : yaml) {
    if (line == "joint_names:")
      in_names = true;
    else if (line == "points:")
      in_names = false;
    else if (in_names && line.starts_with("  - "))
      ++joints;
    if (line.starts_with("  - positions: [")) ++points;
    if (line.starts_with("    time_from_start: ")) times.push_back(line);
  }
  EXPECT_EQ(joints, 8U + 4U);
  EXPECT_EQ(points, report_->trajectory.samples.size());
  ASSERT_EQ(times.size(), points);
  EXPECT_EQ(times[0], "    time_from_start: {sec: 0, nanosec: 0}");
  EXPECT_EQ(times[150], "    time_from_start: {sec: 1, nanosec: 500000000}");
  // The first joint of the first point is cable 1's unstrained length from the CSV.
  const auto csv_row = split(lines(p.setpoints_csv)[1]);
  const std::size_t cable_block = 7 + 4 + 24;
  std::string first_point;
  for (const auto& line : yaml) {
    if (line.starts_with("  - positions: [")) {
      first_point = line;
      break;
    }
  }
  EXPECT_EQ(first_point.substr(16, csv_row[cable_block + 1].size()), csv_row[cable_block + 1]);
}

TEST_F(ControllerExport, RefusesAnIncompleteAnalysisOrAnotherCell) {
  TrajectoryStudy infeasible = *report_;
  infeasible.status = StudyStatus::Infeasible;
  infeasible.message = "r_min: sample 8 is infeasible";
  PackageResult made = make_controller_package(*cell_, infeasible, {});
  EXPECT_FALSE(made.ok());
  EXPECT_NE(made.refusal.find("not complete (infeasible): r_min: sample 8"), std::string::npos)
      << made.refusal;

  model::Cell other = *cell_;
  other.cables[0].id = "winch-a";
  made = make_controller_package(other, *report_, {});
  EXPECT_FALSE(made.ok());
  EXPECT_NE(made.refusal.find("another cell"), std::string::npos) << made.refusal;
}

TEST_F(ControllerExport, FolderIsReplacedWholeAndUserFilesAreNeverOverwritten) {
  const fs::path target = dir_ / "package";
  ASSERT_TRUE(write_controller_package(package(Strategy::Online, true), target));
  EXPECT_TRUE(fs::exists(target / "trajectory.yaml"));
  // A second export without ROS 2 replaces the whole folder: no stale YAML is left behind.
  ASSERT_TRUE(write_controller_package(package(Strategy::FixedAtROpt), target));
  EXPECT_FALSE(fs::exists(target / "trajectory.yaml"));
  EXPECT_NE(read_text_file(target / "config.json").find("\"mode\": \"offline\""), std::string::npos);
  // No staging folders remain beside it.
  for (const auto& entry : fs::directory_iterator(dir_)) EXPECT_EQ(entry.path().filename(), "package");

  const fs::path user = dir_ / "notes";
  fs::create_directories(user);
  std::ofstream(user / "thesis.tex") << "do not lose me";
  std::string error;
  EXPECT_FALSE(write_controller_package(package(Strategy::Online), user, &error));
  EXPECT_NE(error.find("is not part of a Cablecell controller package"), std::string::npos) << error;
  EXPECT_EQ(read_text_file(user / "thesis.tex"), "do not lose me");
  EXPECT_FALSE(fs::exists(user / "config.json"));

  std::ofstream(dir_ / "file") << "x";
  EXPECT_FALSE(write_controller_package(package(Strategy::Online), dir_ / "file", &error));
  EXPECT_NE(error.find("it is a file"), std::string::npos) << error;
  EXPECT_FALSE(write_controller_package(package(Strategy::Online), dir_ / "missing" / "package", &error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
}

TEST_F(ControllerExport, KilledExportLeavesTheOldPackageOrTheNewOne) {
  const fs::path target = dir_ / "package";
  const ControllerPackage online = package(Strategy::Online);
  const ControllerPackage offline = package(Strategy::FixedAtROpt);
  ASSERT_TRUE(write_controller_package(online, target));
  const std::size_t expected_lines = online.rows + 1;
  for (int round = 0; round < 12; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int k = 0;; ++k) write_controller_package(k % 2 == 0 ? offline : online, target);
    }
    ::usleep(static_cast<useconds_t>(3000 + 7919 * round % 40000));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    const auto config = read_controller_config(target / "config.json");
    ASSERT_TRUE(config.ok()) << "round " << round;
    EXPECT_EQ(lines(read_text_file(target / "setpoints.csv")).size(), expected_lines) << "round " << round;
  }
}

}  // namespace
}  // namespace cablecell::analysis
