// SPDX-License-Identifier: GPL-3.0-or-later
// load(save(c)) == c, bit for bit, including angles stored in degrees.
#include "cablecell/model/cell_io.hpp"
#include "cablecell/model/units.hpp"
#include "cablecell/model/validation.hpp"
#include "paper_cell.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>

namespace cablecell::model {
namespace {

std::string listing(const Problems& problems) {
  std::string s;
  for (const auto& p : problems) s += "\n  " + p.to_string();
  return s;
}

Cell reload(const Cell& c, const std::filesystem::path& base_dir = {}) {
  const auto loaded = cell_from_json_text(cell_to_json_text(c), base_dir);
  EXPECT_TRUE(loaded.ok()) << listing(loaded.problems);
  return loaded.value.value_or(Cell{});
}

// A cell that uses every field: obstacles of every shape, a mesh platform, odd angles and
// numbers that have no short decimal form. Angles are born in degrees, as every editor and
// file makes them.
Cell rich_cell(const std::filesystem::path& mesh_dir) {
  const auto deg = radians_from_degrees;
  Cell c = testing::paper_cell(true);
  c.description = "Every field set, with \"quotes\", a\\backslash and ünïcödé";
  c.building.obstacles.push_back(
      Obstacle{"column", "Column", CylinderShape{Vec3(3, 2, 3), 0.35, 6.4, Vec3(deg(5.7), 0, 0)}});
  c.building.obstacles.push_back(Obstacle{
      "press", "Press", BoxShape{Vec3(-6.5, 4.25, 1), Vec3(1.5, 2.0 / 3.0, 2), Vec3(0, 0, deg(17.25))}});
  c.building.obstacles.push_back(
      Obstacle{"robot", "",
               MeshShape{"tetra.stl", Vec3(8, -6, 0), Vec3(deg(11.5), deg(-22.9), deg(100.0 / 3.0)), 0.001}});
  c.platform.shape =
      MeshShape{(mesh_dir / "tetra.stl").string(), Vec3(0, 0, 0.1), Vec3(deg(25.7), 0, 0), 2.0};
  c.platform.center_of_mass = Vec3(0.01, -0.02, 1.0 / 3.0);
  c.platform.inertia << 1333.4, 1.5, -0.25, 1.5, 1200.125, 0.1, -0.25, 0.1, 999.9;
  c.performance.theta_x = {deg(5.73), deg(5.73), 1};
  c.performance.theta_z = {deg(-60), deg(70.73552962644482), 5};
  c.performance.angular_velocity = Vec3(0.01, 0, -0.02);
  c.performance.external_wrench << 10, -20, 30, 1.5, -2.5, 0.125;
  c.trajectories[0].blend = true;
  c.trajectories[0].max_acceleration << 0.5, 0.6, 0.7, 0.1, 0.2, 0.3;
  c.trajectories[0].via_points.push_back(
      (ViaPoint() << 1, 2, 1, deg(17.19), deg(-2.86), deg(166.16)).finished());
  c.analysis.cable_model = CableModel::Catenary;
  c.analysis.energy_mode = EnergyMode::Regenerative;
  c.analysis.bound_tolerance = 1e-4;
  c.analysis.cable_clearance = 0.02;
  c.analysis.obstacle_clearance = 0.05;
  c.analysis.online_iterations = 5;
  c.analysis.offline_max_evaluations = 123;
  c.analysis.certification_samples = 0;
  c.cranes[0].rail_direction = Vec3(0, 0.6, 0.8);
  c.cranes[0].rail_max = 1.0;
  c.parameters[4].upper = 1.0;
  return c;
}

class RoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("cablecell-roundtrip-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "tetra.stl")
        << "solid t\n"
           "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
           "endloop\nendfacet\n"
           "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 0 1\nvertex 0 1 0\n"
           "endloop\nendfacet\nendsolid t\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(RoundTrip, PaperCellsAreExact) {
  for (bool movable : {false, true}) {
    const Cell c = testing::paper_cell(movable);
    EXPECT_EQ(reload(c), c);
  }
}

TEST_F(RoundTrip, EveryFieldIsExactThroughAFile) {
  const Cell c = rich_cell(dir_);
  ASSERT_TRUE(validate(c, dir_).empty()) << listing(validate(c, dir_));
  const auto file = dir_ / "rich.json";
  std::string error;
  ASSERT_TRUE(save_cell(c, file, &error)) << error;
  const auto loaded = load_cell(file);
  ASSERT_TRUE(loaded.ok()) << listing(loaded.problems);
  EXPECT_EQ(*loaded.value, c);
  EXPECT_EQ(loaded.value->building.obstacles, c.building.obstacles);
  EXPECT_EQ(loaded.value->platform.shape, c.platform.shape);
  EXPECT_EQ(loaded.value->performance.theta_z, c.performance.theta_z);
  EXPECT_EQ(loaded.value->trajectories, c.trajectories);
  // Saving again gives the same text: the format is stable.
  EXPECT_EQ(cell_to_json_text(*loaded.value), cell_to_json_text(c));
}

TEST_F(RoundTrip, RadiansWithoutAnExactDegreeImageSettleAfterOneSave) {
  // 0.3 rad has no double d with d·π/180 == 0.3: it comes back within one ulp, and from then
  // on every save/load is exact.
  Cell c = testing::paper_cell(false);
  c.platform.shape = BoxShape{Vec3(0, 0, 1), Vec3(2, 2, 2), Vec3(0.3, -std::numbers::pi / 7, 1.0 / 3.0)};
  c.trajectories[0].via_points[1][5] = 0.3;
  const Cell once = reload(c);
  const auto& rotation = std::get<BoxShape>(once.platform.shape).rotation;
  const auto& original = std::get<BoxShape>(c.platform.shape).rotation;
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(rotation[i] - original[i]),
              std::abs(std::nextafter(original[i], 2 * original[i]) - original[i]));
  }
  EXPECT_NEAR(once.trajectories[0].via_points[1][5], 0.3, 1e-16);
  EXPECT_EQ(reload(once), once);
}

TEST_F(RoundTrip, AnglesAreDegreesInTheFile) {
  const auto j = cell_to_json(testing::paper_cell(false));
  EXPECT_EQ(j["performance"]["theta_z"]["max"].get<double>(), 70.0);
  EXPECT_EQ(j["performance"]["theta_y"]["min"].get<double>(), -5.0);
  EXPECT_EQ(j["trajectories"][0]["via_points"][1][5].get<double>(), 30.0);
  // Angular accelerations stay SI (rad/s²).
  EXPECT_EQ(j["trajectories"][0]["max_acceleration"][5].get<double>(), 0.7);
  EXPECT_EQ(j["performance"]["alpha_z"]["max"].get<double>(), 0.7);
  EXPECT_EQ(j["format"], "cablecell");
  EXPECT_EQ(j["version"], 1);
}

TEST(Units, DegreesFromFilesRoundTripExactly) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> degrees(-720.0, 720.0);
  for (int i = 0; i < 20000; ++i) {
    const double typed = degrees(random);
    const double r = radians_from_degrees(typed);
    ASSERT_EQ(radians_from_degrees(degrees_from_radians(r)), r) << typed;
  }
  // Typical typed values come back as typed, not as 69.99999999999999.
  for (double typed : {70.0, -5.0, 30.0, 0.1, 45.0, 90.0, 180.0, -0.5, 1e-3}) {
    EXPECT_EQ(degrees_from_radians(radians_from_degrees(typed)), typed);
  }
}

TEST(Units, TheLargestFiniteAnglesStayFinite) {
  // degrees · π overflows beyond 5.7e307 degrees; the conversion must not make inf of them.
  for (const double typed : {1e308, -1e308, std::numeric_limits<double>::max()}) {
    const double r = radians_from_degrees(typed);
    EXPECT_TRUE(std::isfinite(r)) << typed;
    EXPECT_NEAR(r / (typed * (std::numbers::pi / 180.0)), 1.0, 1e-15) << typed;
    EXPECT_TRUE(std::isfinite(degrees_from_radians(r))) << typed;
    EXPECT_NEAR(degrees_from_radians(r) / typed, 1.0, 1e-15) << typed;
  }
  EXPECT_TRUE(std::isinf(radians_from_degrees(std::numeric_limits<double>::infinity())));
}

TEST(Units, ArbitraryRadiansComeBackWithinOneUlp) {
  // Degrees are ~57x coarser in ulps, so some radian values have no exact degree image; the
  // nearest comes back within one ulp (and most are exact).
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> radians(-7.0, 7.0);
  int exact = 0;
  constexpr int kCount = 20000;
  for (int i = 0; i < kCount; ++i) {
    const double r = radians(random);
    const double back = radians_from_degrees(degrees_from_radians(r));
    ASSERT_LE(std::abs(back - r), std::abs(std::nextafter(r, 2 * r) - r)) << r;
    exact += back == r ? 1 : 0;
  }
  EXPECT_GT(exact, kCount / 2);
}

}  // namespace
}  // namespace cablecell::model
